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

}  // namespace

void violation(const char* what, const char* detail) {
    std::fprintf(stderr, "invariant violated: %s %s\n", what, detail);
    std::abort();
}

const char* MechanismSnapshot::first_difference(const MechanismSnapshot& other) const {
    if (has_json && other.has_json && saved_json != other.saved_json) return "its saved JSON";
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

MechanismSnapshot take_snapshot(kj_mechanism_id mechanism, bool with_json) {
    MechanismSnapshot s;
    if (with_json) {
        size_t needed = 0;
        if (kj_mechanism_save_json(mechanism, nullptr, 0, &needed) != KJ_ERROR_CAPACITY || needed == 0) {
            violation("kj_mechanism_save_json did not report its size on a live mechanism");
        }
        s.saved_json.resize(needed);
        check(kj_mechanism_save_json(mechanism, s.saved_json.data(), needed, &needed), "kj_mechanism_save_json");
        s.has_json = true;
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
