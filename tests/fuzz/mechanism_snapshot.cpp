#include "mechanism_snapshot.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace kj_fuzz {

namespace {

template <typename T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <typename T>
bool same_bytes(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool finite(const kj_pose& p) {
    const double values[] = {p.position.x, p.position.y, p.position.z, p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w};
    for (double v : values) {
        if (!std::isfinite(v)) return false;
    }
    return true;
}

void check(kj_status status, const char* call) {
    if (status != KJ_OK) violation("a read of a live mechanism failed", call);
}

template <typename T>
void append_bytes(std::string& out, const T& value) {
    out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// A definition struct's bytes without its name pointer (which points into the mechanism), then the name.
template <typename Def>
void append_definition(std::string& out, Def def) {
    const std::string name = def.name ? def.name : "";
    def.name = nullptr;
    append_bytes(out, def);
    out += name;
    out += '\0';
}

std::string definition_of(kj_mechanism_id mechanism) {
    std::string out;
    int32_t bodies = 0, joints = 0, couplings = 0;
    check(kj_mechanism_body_count(mechanism, &bodies), "kj_mechanism_body_count");
    check(kj_mechanism_joint_count(mechanism, &joints), "kj_mechanism_joint_count");
    check(kj_mechanism_coupling_count(mechanism, &couplings), "kj_mechanism_coupling_count");
    for (int32_t b = 0; b < bodies; ++b) {
        kj_body_def def;
        kj_body_def_init(&def, sizeof def);
        check(kj_mechanism_get_body_def(mechanism, b, &def), "kj_mechanism_get_body_def");
        append_definition(out, def);
    }
    for (int32_t j = 0; j < joints; ++j) {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        check(kj_mechanism_get_joint_def(mechanism, j, &def), "kj_mechanism_get_joint_def");
        append_definition(out, def);
        int32_t scalars = 0;
        check(kj_joint_scalar_coordinate_count(mechanism, j, &scalars), "kj_joint_scalar_coordinate_count");
        for (int32_t k = 0; k < scalars; ++k) {
            kj_coordinate_state state;
            std::memset(&state, 0, sizeof state);
            state.struct_size = sizeof state;
            check(kj_joint_get_coordinate_state(mechanism, j, k, &state), "kj_joint_get_coordinate_state");
            append_bytes(out, state);
        }
    }
    for (int32_t c = 0; c < couplings; ++c) {
        kj_coupling_def def;
        kj_coupling_def_init(&def, sizeof def);
        check(kj_mechanism_get_coupling_def(mechanism, c, &def), "kj_mechanism_get_coupling_def");
        append_definition(out, def);
    }
    size_t needed = 0;
    if (kj_mechanism_save_state(mechanism, nullptr, 0, &needed) != KJ_ERROR_CAPACITY || needed == 0)
        violation("kj_mechanism_save_state did not report its size on a live mechanism");
    const size_t start = out.size();
    out.resize(start + needed);
    check(kj_mechanism_save_state(mechanism, out.data() + start, needed, &needed), "kj_mechanism_save_state");
    return out;
}

}  // namespace

void violation(const char* what, const char* detail) {
    std::fprintf(stderr, "invariant violated: %s %s\n", what, detail);
    std::abort();
}

const char* MechanismSnapshot::first_difference(const MechanismSnapshot& other) const {
    if (has_definition && other.has_definition && definition != other.definition) return "its definition or saved state";
    if (const char* what = first_state_difference(other)) return what;
    if (!same_bytes(settings, other.settings)) return "its solver settings";
    return nullptr;
}

const char* MechanismSnapshot::first_state_difference(const MechanismSnapshot& other) const {
    if (!same_bytes(poses, other.poses)) return "its body poses";
    if (!same_bytes(joint_values, other.joint_values)) return "its joint values";
    if (!same_bytes(joint_states, other.joint_states)) return "its joint states";
    if (!same_bytes(active_joints, other.active_joints)) return "its active joints";
    if (!same_bytes(report, other.report)) return "its solve report";
    return nullptr;
}

bool MechanismSnapshot::operator==(const MechanismSnapshot& other) const { return first_difference(other) == nullptr; }

bool MechanismSnapshot::all_finite() const {
    for (const kj_pose& p : poses) {
        if (!finite(p)) return false;
    }
    for (double v : joint_values) {
        if (!std::isfinite(v)) return false;
    }
    for (const kj_joint_state& s : joint_states) {
        if (!std::isfinite(s.value) || !std::isfinite(s.drive_target) || !std::isfinite(s.drive_request)) return false;
    }
    const double report_values[] = {report.residual_mm, report.structural_residual_mm, report.drive_residual_mm, report.singularity_measure,
                                    report.target_distance_mm};
    for (double v : report_values) {
        if (!std::isfinite(v)) return false;
    }
    return true;
}

MechanismSnapshot take_snapshot(kj_mechanism_id mechanism, bool with_definition) {
    MechanismSnapshot s;
    if (with_definition) {
        s.definition = definition_of(mechanism);
        s.has_definition = true;
    }

    int32_t bodies = 0, joints = 0, count = 0;
    check(kj_mechanism_body_count(mechanism, &bodies), "kj_mechanism_body_count");
    check(kj_mechanism_joint_count(mechanism, &joints), "kj_mechanism_joint_count");
    s.poses.resize(static_cast<size_t>(bodies));
    check(kj_mechanism_get_body_poses(mechanism, s.poses.data(), bodies, &count), "kj_mechanism_get_body_poses");
    s.joint_values.resize(static_cast<size_t>(joints));
    check(kj_mechanism_get_joint_values(mechanism, s.joint_values.data(), joints, &count), "kj_mechanism_get_joint_values");
    s.joint_states.resize(static_cast<size_t>(joints));
    for (int32_t j = 0; j < joints; ++j) {
        std::memset(&s.joint_states[j], 0, sizeof(kj_joint_state));
        check(kj_joint_get_state(mechanism, j, &s.joint_states[j]), "kj_joint_get_state");
    }
    check(kj_mechanism_active_joint_count(mechanism, &count), "kj_mechanism_active_joint_count");
    s.active_joints.resize(static_cast<size_t>(count));
    check(kj_mechanism_get_active_joints(mechanism, s.active_joints.data(), count, &count), "kj_mechanism_get_active_joints");
    check(kj_mechanism_get_solve_report(mechanism, &s.report), "kj_mechanism_get_solve_report");
    s.report.solve_time_ms = 0.0;  // the only value that may differ between identical states
    kj_solver_settings_init(&s.settings, sizeof s.settings);
    check(kj_mechanism_get_solver_settings(mechanism, &s.settings), "kj_mechanism_get_solver_settings");
    return s;
}

}  // namespace kj_fuzz
