#include "commands.hpp"

#include "cli_support.hpp"
#include "mechanism_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace kjcli {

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
        const char* unit = value_unit_name(def.type);
        std::string details = std::to_string(state.coordinate_count) + (state.coordinate_count == 1 ? " coordinate" : " coordinates");
        char text[160];
        if (def.use_limits) {
            std::snprintf(text, sizeof text, ", limits %g .. %g %s", def.lower_limit, def.upper_limit, unit);
            details += text;
        }
        int32_t scalar = 0;
        check(kj_joint_scalar_coordinate_count(m, j, &scalar), "coordinates");
        if (state.driven && scalar == 1) {
            std::snprintf(text, sizeof text, ", driven at %g %s", state.drive_request, unit);
            details += text;
        }
        for (int32_t c = 0; c < scalar && scalar > 1; ++c) {  // cylindrical, planar: each coordinate's own
            kj_coordinate_state coordinate{};
            coordinate.struct_size = sizeof coordinate;
            check(kj_joint_get_coordinate_state(m, j, c, &coordinate), "coordinate state");
            const char* coordinate_name = "";
            check(kj_joint_coordinate_name(def.type, c, &coordinate_name), "coordinate name");
            const char* coordinate_unit = coordinate.is_angle ? "deg" : "mm";
            if (coordinate.use_limits) {
                std::snprintf(text, sizeof text, ", %s limits %g .. %g %s", coordinate_name, coordinate.lower_limit, coordinate.upper_limit,
                              coordinate_unit);
                details += text;
            }
            if (coordinate.driven) {
                std::snprintf(text, sizeof text, ", %s driven at %g %s", coordinate_name, coordinate.drive_request, coordinate_unit);
                details += text;
            }
        }
        if (def.type == KJ_JOINT_SCREW) {
            std::snprintf(text, sizeof text, ", lead %g mm per turn", def.lead);
            details += text;
        }
        std::printf("  %3d  %-24s %-10s %s -> %s: %s\n", j, name_of(m, j, true).c_str(), joint_type_name(def.type),
                    body(def.body_a).c_str(), body(def.body_b).c_str(), details.c_str());
    }
    int32_t couplings = 0;
    check(kj_mechanism_coupling_count(m, &couplings), "couplings");
    if (couplings > 0) std::printf("\ncouplings\n");
    for (int32_t c = 0; c < couplings; ++c) {
        kj_coupling_def def;
        kj_coupling_def_init(&def, sizeof def);
        check(kj_mechanism_get_coupling_def(m, c, &def), "coupling");
        const char* type = "";
        check(kj_coupling_type_name(def.type, &type), "coupling type");
        const std::string a = name_of(m, def.joint_a, true), b = name_of(m, def.joint_b, true);
        if (def.type == KJ_COUPLING_RACK_AND_PINION)
            std::printf("  %3d  %-24s %-15s %s = %g mm per turn of %s + %g\n", c, def.name, type, b.c_str(), def.ratio, a.c_str(),
                        def.offset);
        else
            std::printf("  %3d  %-24s %-15s %s = %g x %s + %g\n", c, def.name, type, b.c_str(), def.ratio, a.c_str(), def.offset);
    }
    return kOk;
}

int validate(const std::string& path, const std::string& keyframe, bool json) {
    LoadedMechanism loaded(path, keyframe);
    if (!loaded.notes().empty()) std::fprintf(stderr, "%s", loaded.notes().c_str());
    const kj_mechanism_id m = loaded.id();
    const kj_validation_report r = validated(m);
    std::vector<kj_message> messages(r.message_count);
    std::vector<std::string> texts;
    for (int32_t i = 0; i < r.message_count; ++i) {
        check(kj_mechanism_get_message(m, i, &messages[i]), "message");
        texts.push_back(message_text(m, i));
    }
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
                        msg.code, msg.body, msg.joint, quoted(texts[i]).c_str());
        }
        std::printf("]}\n");
    } else {
        std::printf("%s\n", path.c_str());
        std::printf("  %-24s %6d (moving %d)\n", "bodies", r.body_count, r.moving_body_count);
        std::printf("  %-24s %6d\n  %-24s %6d\n  %-24s %6d\n", "joints", r.joint_count, "drives", r.drive_count, "independent loops",
                    r.loop_count);
        std::printf("  %-24s %6d\n  %-24s %6d\n  %-24s %6d\n  %-24s %6d\n", "Grubler-Kutzbach DOF", r.grubler_dof, "true mobility",
                    r.mobility, "redundant constraints", r.redundant_constraints, "undriven DOF", r.undriven_dof);
        for (size_t i = 0; i < messages.size(); ++i) {
            std::printf("  %-8s %s\n",
                        messages[i].severity == KJ_SEVERITY_ERROR     ? "error"
                        : messages[i].severity == KJ_SEVERITY_WARNING ? "warning"
                                                                      : "info",
                        texts[i].c_str());
        }
    }
    return r.error_count > 0 ? kBadFile : kOk;
}

int solve(const std::string& path, const std::string& keyframe, const std::vector<std::string>& drives,
          const std::vector<std::string>& undrive, const StartOptions& start, bool json) {
    LoadedMechanism loaded(path, keyframe);
    const kj_mechanism_id m = loaded.id();
    apply_tolerance(m, start);
    clear_drives(m, undrive);
    for (const std::string& d : drives) {
        const size_t eq = d.find('=');
        if (eq == std::string::npos) throw Failure(kUsage, "--drive " + d + ": expected NAME=VALUE");
        set_drive(m, drive_target_named(m, d.substr(0, eq)), number(d.substr(eq + 1), "--drive " + d), "--drive " + d);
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
        std::printf("\n%s: %s; %d iterations, %d factorizations, %d sub-steps, %.3f ms\n", kj_termination_string(report.termination),
                    residuals_text(report).c_str(), report.iterations, report.factorizations, report.substeps, report.solve_time_ms);
    }
    return report.converged ? kOk : kNotConverged;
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
