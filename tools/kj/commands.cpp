#include "commands.hpp"

#include "mechanism_file.hpp"
#include "suggest.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace kjcli {

namespace {

const char* joint_type_name(int32_t type) {
    const char* name = "unknown";
    kj_joint_type_name(type, &name);
    return name;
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

std::vector<std::string> joint_names(kj_mechanism_id m);

int32_t joint_named(kj_mechanism_id m, const std::string& name) {
    int32_t joint = -1;
    if (kj_mechanism_find_joint(m, name.c_str(), &joint) == KJ_OK) return joint;
    const std::vector<std::string> names = joint_names(m);
    throw Failure(kUsage, "no joint is named '" + name + "'" + did_you_mean(name, names) + " (the joints: " + listed(names) + ")");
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
    char text[512];
    std::snprintf(text, sizeof text,
                  "{\"converged\": %s, \"termination\": \"%s\", \"residual_mm\": %.6e, \"iterations\": %d, \"factorizations\": %d, "
                  "\"substeps\": %d, \"active_limits\": %d, \"clamped_drives\": %d, \"solve_time_ms\": %.6f}",
                  r.converged ? "true" : "false", kj_termination_string(r.termination), r.residual_mm, r.iterations, r.factorizations,
                  r.substeps, r.active_limit_count, r.clamped_drive_count, r.solve_time_ms);
    return text;
}

void apply_tolerance(kj_mechanism_id m, const StartOptions& start) {
    if (start.tolerance_mm <= 0.0) return;
    kj_solver_settings settings;
    check(kj_mechanism_get_solver_settings(m, &settings), "settings");
    settings.tolerance_mm = start.tolerance_mm;
    check(kj_mechanism_set_solver_settings(m, &settings), "--tolerance");
}

void assemble(kj_mechanism_id m) {
    kj_assembly_report a;
    check(kj_mechanism_assemble(m, &a), "assemble");
    std::fprintf(stderr, "kj: assembly %s: %d of %d groups closed, %d starts, loop error %.3e mm\n",
                 a.closed ? "closed the loops" : "incomplete", a.group_count - a.open_group_count, a.group_count, a.starts, a.residual_mm);
}

// Unmet drives on a closed chain: when there are more than the mechanism can take, validation names them.
void say_conflicting_drives(kj_mechanism_id m) {
    kj_validation_report r;
    check(kj_mechanism_validate(m, &r), "validate");
    for (int32_t i = 0; i < r.message_count; ++i) {
        kj_message msg;
        check(kj_mechanism_get_message(m, i, &msg), "message");
        if (msg.code == KJ_MESSAGE_CONFLICTING_DRIVES) std::fprintf(stderr, "kj: %s\n", msg.text);
    }
}

// The first solve. A file whose pose does not close (an imported tree with open loop joints) cannot
// be solved from where it is: then it is assembled, its branch chosen by the limits, and solved again.
kj_solve_report first_solve(kj_mechanism_id m, const StartOptions& start) {
    kj_solve_report report;
    if (start.assemble) {
        assemble(m);
        check(kj_mechanism_solve(m, &report), "solve");
        return report;
    }
    check(kj_mechanism_solve(m, &report), "solve");
    // Assembly closes a chain; it cannot meet drives that a closed chain cannot meet.
    if (report.converged || report.termination != KJ_TERMINATION_FAILED) {
        if (!report.converged) say_conflicting_drives(m);
        return report;
    }
    std::fprintf(stderr, "kj: the first solve did not close the chain from the file's pose (residual %.3e mm); assembling\n",
                 report.residual_mm);
    assemble(m);
    check(kj_mechanism_solve(m, &report), "solve");
    return report;
}

}  // namespace

int info(const std::string& path, const std::string& keyframe) {
    LoadedMechanism loaded(path, keyframe);
    if (!loaded.notes().empty()) std::fprintf(stderr, "%s", loaded.notes().c_str());
    const kj_mechanism_id m = loaded.id();
    const int32_t bodies = count_of(m, false), joints = count_of(m, true);
    std::printf("%s: %d bodies, %d joints\n\nbodies\n", path.c_str(), bodies, joints);
    for (int32_t b = 0; b < bodies; ++b) {
        kj_body_def def;
        kj_body_def_init(&def, sizeof def);
        check(kj_mechanism_get_body_def(m, b, &def), "body");
        std::printf("  %3d  %-24s %-6s at (%g, %g, %g) mm\n", b, name_of(m, b, false).c_str(), def.fixed ? "fixed" : "",
                    def.pose.position.x, def.pose.position.y, def.pose.position.z);
    }
    std::printf("\njoints\n");
    const auto body = [&](int32_t index) { return index == KJ_WORLD ? std::string("world") : name_of(m, index, false); };
    for (int32_t j = 0; j < joints; ++j) {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        check(kj_mechanism_get_joint_def(m, j, &def), "joint");
        kj_joint_state state{};
        check(kj_joint_get_state(m, j, &state), "joint state");
        const char* unit = def.type == KJ_JOINT_PRISMATIC ? "mm" : "deg";
        std::string details = std::to_string(state.coordinate_count) + (state.coordinate_count == 1 ? " coordinate" : " coordinates");
        char text[160];
        if (def.use_limits) {
            std::snprintf(text, sizeof text, ", limits %g .. %g %s", def.lower_limit, def.upper_limit, unit);
            details += text;
        }
        if (state.driven) {
            std::snprintf(text, sizeof text, ", driven at %g %s", state.drive_request, unit);
            details += text;
        }
        std::printf("  %3d  %-24s %-10s %s -> %s: %s\n", j, name_of(m, j, true).c_str(), joint_type_name(def.type),
                    body(def.body_a).c_str(), body(def.body_b).c_str(), details.c_str());
    }
    return kOk;
}

int validate(const std::string& path, const std::string& keyframe, bool json) {
    LoadedMechanism loaded(path, keyframe);
    if (!loaded.notes().empty()) std::fprintf(stderr, "%s", loaded.notes().c_str());
    const kj_mechanism_id m = loaded.id();
    kj_validation_report r;
    check(kj_mechanism_validate(m, &r), "validate");
    std::vector<kj_message> messages(r.message_count);
    for (int32_t i = 0; i < r.message_count; ++i) check(kj_mechanism_get_message(m, i, &messages[i]), "message");
    if (json) {
        std::printf(
            "{\"file\": %s, \"bodies\": %d, \"moving_bodies\": %d, \"joints\": %d, \"drives\": %d, \"loops\": %d, "
            "\"grubler_dof\": %d, \"mobility\": %d, \"redundant_constraints\": %d, \"undriven_dof\": %d, \"errors\": %d, "
            "\"warnings\": %d, \"messages\": [",
            quoted(path).c_str(), r.body_count, r.moving_body_count, r.joint_count, r.drive_count, r.loop_count, r.grubler_dof, r.mobility,
            r.redundant_constraints, r.undriven_dof, r.error_count, r.warning_count);
        for (size_t i = 0; i < messages.size(); ++i) {
            const kj_message& msg = messages[i];
            std::printf("%s{\"severity\": \"%s\", \"code\": %d, \"body\": %d, \"joint\": %d, \"text\": %s}", i ? ", " : "",
                        msg.severity == KJ_SEVERITY_ERROR     ? "error"
                        : msg.severity == KJ_SEVERITY_WARNING ? "warning"
                                                              : "info",
                        msg.code, msg.body, msg.joint, quoted(msg.text).c_str());
        }
        std::printf("]}\n");
    } else {
        std::printf("%s\n", path.c_str());
        std::printf("  %-24s %6d (moving %d)\n", "bodies", r.body_count, r.moving_body_count);
        std::printf("  %-24s %6d\n  %-24s %6d\n  %-24s %6d\n", "joints", r.joint_count, "drives", r.drive_count, "independent loops",
                    r.loop_count);
        std::printf("  %-24s %6d\n  %-24s %6d\n  %-24s %6d\n  %-24s %6d\n", "Grubler-Kutzbach DOF", r.grubler_dof, "true mobility",
                    r.mobility, "redundant constraints", r.redundant_constraints, "undriven DOF", r.undriven_dof);
        for (const kj_message& msg : messages) {
            std::printf("  %-8s %s\n",
                        msg.severity == KJ_SEVERITY_ERROR     ? "error"
                        : msg.severity == KJ_SEVERITY_WARNING ? "warning"
                                                              : "info",
                        msg.text);
        }
    }
    return r.error_count > 0 ? kBadFile : kOk;
}

int solve(const std::string& path, const std::string& keyframe, const std::vector<std::string>& drives, const StartOptions& start,
          bool json) {
    LoadedMechanism loaded(path, keyframe);
    const kj_mechanism_id m = loaded.id();
    apply_tolerance(m, start);
    for (const std::string& d : drives) {
        const size_t eq = d.find('=');
        if (eq == std::string::npos) throw Failure(kUsage, "--drive " + d + ": expected NAME=VALUE");
        check(kj_joint_set_drive(m, joint_named(m, d.substr(0, eq)), number(d.substr(eq + 1), "--drive " + d)), "--drive " + d);
    }
    const kj_solve_report report = first_solve(m, start);
    const int32_t bodies = count_of(m, false), joints = count_of(m, true);
    if (json)
        std::printf("{\"report\": %s, \"bodies\": [", report_json(report).c_str());
    else
        std::printf("%-20s %14s %14s %14s   %s\n", "body", "x mm", "y mm", "z mm", "rotation (x y z w)");
    for (int32_t b = 0; b < bodies; ++b) {
        kj_pose p;
        check(kj_body_get_pose(m, b, &p), "pose");
        if (json) {
            std::printf("%s{\"name\": %s, \"position\": [%.17g, %.17g, %.17g], \"rotation\": [%.17g, %.17g, %.17g, %.17g]}", b ? ", " : "",
                        quoted(name_of(m, b, false)).c_str(), p.position.x, p.position.y, p.position.z, p.rotation.x, p.rotation.y,
                        p.rotation.z, p.rotation.w);
        } else {
            std::printf("%-20s %14.6f %14.6f %14.6f   %.9f %.9f %.9f %.9f\n", name_of(m, b, false).c_str(), p.position.x, p.position.y,
                        p.position.z, p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w);
        }
    }
    if (json)
        std::printf("], \"joints\": [");
    else
        std::printf("\n%-20s %-10s %16s  %s\n", "joint", "type", "value", "");
    for (int32_t j = 0; j < joints; ++j) {
        kj_joint_state s;
        check(kj_joint_get_state(m, j, &s), "joint state");
        if (json) {
            std::printf("%s{\"name\": %s, \"type\": \"%s\", \"value\": %.17g, \"driven\": %s", j ? ", " : "",
                        quoted(name_of(m, j, true)).c_str(), joint_type_name(s.type), s.value, s.driven ? "true" : "false");
            if (s.driven && s.drive_clamped)
                std::printf(", \"drive_request\": %.17g, \"clamped_to\": %.17g", s.drive_request, s.drive_target);
            std::printf("}");
        } else {
            std::printf("%-20s %-10s %16.9f  %s%s\n", name_of(m, j, true).c_str(), joint_type_name(s.type), s.value,
                        s.driven ? (s.drive_clamped ? clamp_note(s).c_str() : "driven") : "", s.limit_active ? "at limit" : "");
        }
    }
    if (json) {
        std::printf("]}\n");
    } else {
        std::printf("\n%s: residual %.3e mm, %d iterations, %d factorizations, %d sub-steps, %.3f ms\n",
                    kj_termination_string(report.termination), report.residual_mm, report.iterations, report.factorizations,
                    report.substeps, report.solve_time_ms);
    }
    return report.converged ? kOk : kNotConverged;
}

int sweep(const std::string& path, const std::string& keyframe, const std::string& drive, const StartOptions& start,
          const std::string& format) {
    LoadedMechanism loaded(path, keyframe);
    const kj_mechanism_id m = loaded.id();
    apply_tolerance(m, start);
    const size_t eq = drive.find('=');
    const size_t c1 = drive.find(':', eq), c2 = c1 == std::string::npos ? c1 : drive.find(':', c1 + 1);
    if (eq == std::string::npos || c2 == std::string::npos) throw Failure(kUsage, "--drive " + drive + ": expected NAME=FROM:TO:STEP");
    const int32_t joint = joint_named(m, drive.substr(0, eq));
    const double from = number(drive.substr(eq + 1, c1 - eq - 1), "FROM"), to = number(drive.substr(c1 + 1, c2 - c1 - 1), "TO");
    const double step = std::abs(number(drive.substr(c2 + 1), "STEP"));
    if (step == 0.0) throw Failure(kUsage, "--drive " + drive + ": STEP must not be 0");
    const long steps = static_cast<long>(std::floor(std::abs(to - from) / step + 1e-9)) + 1;
    if (steps > 100000000) throw Failure(kUsage, "--drive " + drive + ": more than 1e8 steps");
    const double direction = to >= from ? 1.0 : -1.0;
    const int32_t joints = count_of(m, true);
    const bool progress = isatty(STDERR_FILENO) && steps > 200;

    if (format == "csv") {
        std::printf("step,drive,clamped_to,converged,residual_mm,iterations");
        for (int32_t j = 0; j < joints; ++j) std::printf(",%s", name_of(m, j, true).c_str());
        std::printf("\n");
    } else if (format == "table") {
        std::printf("%8s %14s %12s %14s %6s\n", "step", "drive", "result", "residual_mm", "iters");
    }
    std::vector<double> values(joints);
    long unconverged = 0, clamped_steps = 0;
    for (long k = 0; k < steps; ++k) {
        const double value = from + direction * step * static_cast<double>(k);
        check(kj_joint_set_drive(m, joint, value), "drive");
        kj_solve_report r;
        if (k == 0)
            r = first_solve(m, start);
        else
            check(kj_mechanism_solve(m, &r), "solve");
        unconverged += r.converged ? 0 : 1;
        kj_joint_state driven{};
        check(kj_joint_get_state(m, joint, &driven), "joint state");
        const bool clamped = driven.drive_clamped != 0;
        clamped_steps += clamped ? 1 : 0;
        int32_t n = 0;
        check(kj_mechanism_get_joint_values(m, values.data(), joints, &n), "joint values");
        if (format == "csv") {
            std::printf("%ld,%.17g,", k, value);
            if (clamped) std::printf("%.17g", driven.drive_target);
            std::printf(",%d,%.6e,%d", r.converged, r.residual_mm, r.iterations);
            for (double v : values) std::printf(",%.17g", v);
            std::printf("\n");
        } else if (format == "json") {
            std::printf("{\"step\": %ld, \"drive\": %.17g, ", k, value);
            if (clamped) std::printf("\"clamped_to\": %.17g, ", driven.drive_target);
            std::printf("\"report\": %s, \"joint_values\": [", report_json(r).c_str());
            for (int32_t j = 0; j < joints; ++j) std::printf("%s%.17g", j ? ", " : "", values[j]);
            std::printf("]}\n");
        } else {
            std::printf("%8ld %14.6f %12s %14.3e %6d%s\n", k, value, kj_termination_string(r.termination), r.residual_mm, r.iterations,
                        clamped ? ("  clamped to " + number_text(driven.drive_target)).c_str() : "");
        }
        if (progress && (k % 50 == 0 || k + 1 == steps)) {
            const int width = 40, done = static_cast<int>(width * (k + 1) / steps);
            std::fprintf(stderr, "\r[%s%s] %ld/%ld", std::string(done, '#').c_str(), std::string(width - done, ' ').c_str(), k + 1, steps);
            if (k + 1 == steps) std::fprintf(stderr, "\n");
        }
    }
    if (unconverged > 0) std::fprintf(stderr, "kj: %ld of %ld steps did not converge\n", unconverged, steps);
    if (clamped_steps > 0) {
        std::fprintf(stderr, "kj: in %ld of %ld steps the drive lay beyond the joint's limits and was clamped to them\n", clamped_steps,
                     steps);
    }
    return unconverged > 0 ? kNotConverged : kOk;
}

int convert(const std::string& in, const std::string& out, bool lossy) {
    const size_t dot = out.find_last_of('.');
    const std::string extension = dot == std::string::npos ? "" : out.substr(dot);
    if (extension != ".json") {
        throw Failure(kUsage, "convert writes kinematic-joints JSON only: OUT must end in .json" +
                                  (extension.empty() ? std::string() : ", not " + extension));
    }
    LoadedMechanism loaded(in);
    if (!loaded.notes().empty()) {
        std::fprintf(stderr, "%s: the importer could not carry everything:\n%s", in.c_str(), loaded.notes().c_str());
        if (!lossy) throw Failure(kBadFile, "nothing written: the JSON would drop the above; --lossy writes it anyway");
        std::fprintf(stderr, "kj: %s written without it (--lossy)\n", out.c_str());
    }
    size_t needed = 0;
    kj_mechanism_save_json(loaded.id(), nullptr, 0, &needed);
    std::string text(needed, '\0');
    check(kj_mechanism_save_json(loaded.id(), text.data(), text.size(), &needed), "save");
    text.resize(needed - 1);
    std::ofstream file(out, std::ios::binary);
    if (!(file << text << '\n')) throw Failure(kUsage, out + ": cannot be written");
    return kOk;
}

}  // namespace kjcli
