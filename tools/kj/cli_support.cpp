#include "cli_support.hpp"

#include "limits_diagnosis.hpp"
#include "suggest.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <unistd.h>

namespace kjcli {

const char* joint_type_name(int32_t type) {
    const char* name = "unknown";
    kj_joint_type_name(type, &name);
    return name;
}

const char* value_unit_name(int32_t type) {
    kj_joint_type_info info;
    info.struct_size = sizeof info;
    check(kj_joint_type_get_info(type, &info), "joint type");
    return info.value_unit == KJ_UNIT_MM ? "mm" : "deg";
}

std::string name_of(kj_mechanism_id m, int32_t index, bool joint) {
    char buffer[256];
    size_t needed = 0;
    const kj_status s =
        joint ? kj_joint_get_name(m, index, buffer, sizeof buffer, &needed) : kj_body_get_name(m, index, buffer, sizeof buffer, &needed);
    std::string name = s == KJ_OK ? buffer : "";
    return name.empty() ? (joint ? "joint_" : "body_") + std::to_string(index) : name;
}

// JSON string literal for a name (names are UTF-8; only quotes, backslashes and controls need escapes).
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\u%04x", c);
            out += hex;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

int32_t joint_named(kj_mechanism_id m, const std::string& name) {
    int32_t joint = -1;
    if (kj_mechanism_find_joint(m, name.c_str(), &joint) == KJ_OK) return joint;
    const std::vector<std::string> names = joint_names(m);
    throw Failure(kUsage, "no joint is named '" + name + "'" + did_you_mean(name, names) + " (the joints: " + listed(names) + ")");
}

namespace {

// A joint's scalar coordinates as NAME.COORDINATE, for the sentences that list them.
std::string coordinate_choices(kj_mechanism_id m, int32_t joint, const std::string& joint_name) {
    int32_t count = 0;
    check(kj_joint_scalar_coordinate_count(m, joint, &count), "coordinates");
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    check(kj_mechanism_get_joint_def(m, joint, &def), "joint");
    std::string out;
    for (int32_t c = 0; c < count; ++c) {
        const char* coordinate = "";
        check(kj_joint_coordinate_name(def.type, c, &coordinate), "coordinate name");
        out += (c == 0 ? "" : c + 1 == count ? " or " : ", ") + joint_name + "." + coordinate;
    }
    return out;
}

}  // namespace

DriveTarget drive_target_named(kj_mechanism_id m, const std::string& name) {
    DriveTarget target{name};
    int32_t found = -1;
    const size_t dot = name.rfind('.');
    if (kj_mechanism_find_joint(m, name.c_str(), &found) == KJ_OK || dot == std::string::npos) {
        target.joint = joint_named(m, name);
        int32_t count = 0;
        check(kj_joint_scalar_coordinate_count(m, target.joint, &count), "coordinates");
        if (count > 1)
            throw Failure(kUsage, "joint '" + name + "' has several coordinates; name one: " + coordinate_choices(m, target.joint, name));
        return target;
    }
    const std::string joint_name = name.substr(0, dot), coordinate = name.substr(dot + 1);
    target.joint = joint_named(m, joint_name);
    int32_t count = 0;
    check(kj_joint_scalar_coordinate_count(m, target.joint, &count), "coordinates");
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    check(kj_mechanism_get_joint_def(m, target.joint, &def), "joint");
    for (int32_t c = 0; c < count && count > 1; ++c) {
        const char* known = "";
        check(kj_joint_coordinate_name(def.type, c, &known), "coordinate name");
        if (coordinate == known) {
            target.coordinate = c;
            return target;
        }
    }
    if (count <= 1) throw Failure(kUsage, "joint '" + joint_name + "' has one coordinate: name it alone, '" + joint_name + "'");
    throw Failure(kUsage,
                  "joint '" + joint_name + "' has no coordinate '" + coordinate + "': " + coordinate_choices(m, target.joint, joint_name));
}

void set_drive(kj_mechanism_id m, const DriveTarget& target, double value, const std::string& what) {
    if (target.coordinate < 0)
        check(kj_joint_set_drive(m, target.joint, value), what);
    else
        check(kj_joint_set_coordinate_drive(m, target.joint, target.coordinate, value), what);
}

bool drive_clamped(kj_mechanism_id m, const DriveTarget& target, double* clamped_to) {
    if (target.coordinate < 0) {
        kj_joint_state state{};
        check(kj_joint_get_state(m, target.joint, &state), "joint state");
        *clamped_to = state.drive_target;
        return state.drive_clamped != 0;
    }
    kj_coordinate_state state{};
    state.struct_size = sizeof state;
    check(kj_joint_get_coordinate_state(m, target.joint, target.coordinate, &state), "coordinate state");
    *clamped_to = state.drive_target;
    return state.drive_clamped != 0;
}

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

double number(const std::string& text, const std::string& what) {
    size_t used = 0;
    double value = NAN;
    try {
        value = std::stod(text, &used);
    } catch (...) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(value)) throw Failure(kUsage, what + ": '" + text + "' is not a number");
    return value;
}

int32_t count_of(kj_mechanism_id m, bool joints) {
    int32_t n = 0;
    check(joints ? kj_mechanism_joint_count(m, &n) : kj_mechanism_body_count(m, &n), "count");
    return n;
}

// A drive beyond the limits is never shown as met: "driven, clamped to 75 (asked 90)".
std::string clamp_note(const kj_joint_state& s) {
    char text[128];
    std::snprintf(text, sizeof text, "driven, clamped to %g (asked %g)", s.drive_target, s.drive_request);
    return text;
}

std::vector<std::string> joint_names(kj_mechanism_id m) {
    std::vector<std::string> names;
    for (int32_t j = 0; j < count_of(m, true); ++j) names.push_back(name_of(m, j, true));
    return names;
}

std::string report_json(const kj_solve_report& r) {
    char text[768];
    std::snprintf(text, sizeof text,
                  "{\"converged\": %s, \"termination\": \"%s\", \"joint_error_mm\": %.6e, \"joint_error_deg\": %.6e, "
                  "\"drive_error_mm\": %.6e, \"drive_error_deg\": %.6e, \"residual_mm\": %.6e, \"iterations\": %d, "
                  "\"factorizations\": %d, \"substeps\": %d, \"active_limits\": %d, \"clamped_drives\": %d, \"solve_time_ms\": %.6f, "
                  "\"constraint_singularity\": %.6e}",
                  r.converged ? "true" : "false", kj_termination_string(r.termination), r.structural_position_mm, r.structural_angle_deg,
                  r.drive_position_mm, r.drive_angle_deg, r.residual_mm, r.iterations, r.factorizations, r.substeps, r.active_limit_count,
                  r.clamped_drive_count, r.solve_time_ms, r.constraint_singularity);
    return text;
}

std::string residuals_text(const kj_solve_report& r) {
    char text[256];
    std::snprintf(text, sizeof text, "largest errors: joints %.3g mm, %.3g deg; drives %.3g mm, %.3g deg", r.structural_position_mm,
                  r.structural_angle_deg, r.drive_position_mm, r.drive_angle_deg);
    return text;
}

std::string message_text(kj_mechanism_id m, int32_t index) {
    size_t needed = 0;
    kj_mechanism_get_message_text(m, index, nullptr, 0, &needed);
    std::string text(needed, '\0');
    check(kj_mechanism_get_message_text(m, index, text.data(), text.size(), &needed), "message");
    text.resize(needed - 1);
    return text;
}

void clear_drives(kj_mechanism_id m, const std::vector<std::string>& names) {
    for (const std::string& name : names) {
        const DriveTarget target = drive_target_named(m, name);
        if (target.coordinate < 0)
            check(kj_joint_clear_drive(m, target.joint), "--undrive " + name);
        else
            check(kj_joint_clear_coordinate_drive(m, target.joint, target.coordinate), "--undrive " + name);
    }
}

kj_solve_report solve(kj_mechanism_id m) {
    kj_solve_report report{};
    report.struct_size = sizeof report;
    check(kj_mechanism_solve(m, &report), "solve");
    return report;
}

void apply_tolerance(kj_mechanism_id m, const StartOptions& start) {
    if (start.tolerance_mm <= 0.0) return;
    kj_solver_settings settings;
    check(kj_mechanism_get_solver_settings(m, &settings), "settings");
    settings.tolerance_mm = start.tolerance_mm;
    check(kj_mechanism_set_solver_settings(m, &settings), "--tolerance");
}

namespace {

void assemble(kj_mechanism_id m) {
    const std::vector<JointOutsideLimits> outside = joints_outside_limits(m);
    kj_assembly_report a;
    a.struct_size = sizeof a;
    check(kj_mechanism_assemble(m, &a), "assemble");
    const bool near_miss = !a.closed && a.open_group_count == 0;  // every group closed, the tolerance not met
    kj_solver_settings settings;
    check(kj_mechanism_get_solver_settings(m, &settings), "settings");
    // An open group left where it was: its loops may well close there, only not inside the limits.
    const bool limits_unmet = a.open_group_count > 0 && a.residual_mm <= settings.tolerance_mm && !outside.empty();
    std::fprintf(stderr, "kj: assembly %s: %d of %d groups closed, %d starts, loop error %.3e mm%s\n",
                 a.closed    ? "closed the loops"
                 : near_miss ? "closed every group, but not within the tolerance"
                             : "incomplete",
                 a.group_count - a.open_group_count, a.group_count, a.starts, a.residual_mm,
                 limits_unmet ? " (the loops close where they are, with joints outside their limits)" : "");
    if (near_miss && a.residual_mm > settings.tolerance_mm && a.residual_mm < 1e-3) {
        // The geometry itself closes no tighter: rounded constants in the file (a 12-digit pi) leave this much.
        std::fprintf(stderr,
                     "kj: the file's loops close only to %.1e mm, above the tolerance of %.0e mm: its numbers are likely rounded "
                     "(a 12-digit pi leaves about this much); --tolerance %.0e accepts it\n",
                     a.residual_mm, settings.tolerance_mm, std::pow(10.0, std::ceil(std::log10(a.residual_mm))));
    }
    if (a.open_group_count > 0) explain_limits_assembly_cannot_meet(m, outside);
}

// Unmet drives on a closed chain: when there are more than the mechanism can take, validation names them.
void say_conflicting_drives(kj_mechanism_id m) {
    const kj_validation_report r = validated(m);
    for (int32_t i = 0; i < r.message_count; ++i) {
        kj_message msg;
        check(kj_mechanism_get_message(m, i, &msg), "message");
        if (msg.code == KJ_MESSAGE_CONFLICTING_DRIVES) std::fprintf(stderr, "kj: %s\n", message_text(m, i).c_str());
    }
}

}  // namespace

// The first solve. A file whose pose does not close (an imported tree with open loop joints) cannot
// be solved from where it is: then it is assembled, its branch chosen by the limits, and solved again.
kj_solve_report first_solve(kj_mechanism_id m, const StartOptions& start) {
    if (start.assemble) {
        if (isatty(STDERR_FILENO)) std::fprintf(stderr, "kj: assembling ...\n");  // seconds on a large file
        assemble(m);
        return solve(m);
    }
    const kj_solve_report report = solve(m);
    // Assembly closes a chain; it cannot meet drives that a closed chain cannot meet.
    if (report.converged || report.termination != KJ_TERMINATION_FAILED) {
        if (!report.converged) say_conflicting_drives(m);
        return report;
    }
    const size_t outside = joints_outside_limits(m).size();
    if (outside > 0) {
        std::fprintf(stderr, "kj: the first solve could not hold the file's pose: %zu joints start outside their limits; assembling\n",
                     outside);
    } else {
        std::fprintf(stderr,
                     "kj: the first solve did not close the chain from the file's pose (joints off by %.3g mm and %.3g deg); assembling\n",
                     report.structural_position_mm, report.structural_angle_deg);
    }
    assemble(m);
    return solve(m);
}

}  // namespace kjcli
