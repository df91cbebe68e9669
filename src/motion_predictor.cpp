#include "motion_predictor.hpp"

#include <algorithm>
#include <cmath>

namespace kj {

namespace {

// The secant is trusted only for a drive motion that continues the last one (nearly parallel,
// similar size); anything else, such as a reversal or a jump, starts from the last pose.
constexpr double kMinCosine = 0.9;
constexpr double kMaxRatio = 2.0;

}  // namespace

void MotionPredictor::resize(size_t body_count, size_t joint_count) {
    last_poses_.resize(body_count);
    earlier_poses_.resize(body_count);
    last_values_.assign(joint_count, 0.0);
    earlier_values_.assign(joint_count, 0.0);
    closed_solves_ = 0;
}

bool MotionPredictor::history_matches(const Mechanism& m) const {
    if (closed_solves_ < 2 || m.rows_version() != rows_version_ || !m.targets().empty()) return false;
    // Anything that moved the bodies since the last solve (a pose set by the caller) voids the history.
    for (size_t b = 0; b < last_poses_.size(); ++b) {
        const Pose& pose = m.bodies()[b].pose;
        if (pose.position != last_poses_[b].position || pose.rotation.coeffs() != last_poses_[b].rotation.coeffs()) return false;
    }
    for (const Joint& joint : m.joints()) {
        if (joint.state.limit_active) return false;  // the active set may change: no extrapolation across it
    }
    return true;
}

bool MotionPredictor::predict(Mechanism& m) const {
    if (!history_matches(m)) return false;
    double now_sq = 0.0, last_sq = 0.0, dot = 0.0;
    const auto& joints = m.joints();
    for (size_t j = 0; j < joints.size(); ++j) {
        if (!joints[j].state.driven) continue;
        const double now = joints[j].state.drive_target - last_values_[j];
        const double last = last_values_[j] - earlier_values_[j];
        now_sq += now * now;
        last_sq += last * last;
        dot += now * last;
    }
    if (now_sq == 0.0 || last_sq == 0.0 || dot < kMinCosine * std::sqrt(now_sq * last_sq)) return false;
    const double ratio = dot / last_sq;
    if (ratio > kMaxRatio) return false;
    auto& bodies = m.mutable_bodies();
    for (size_t b = 0; b < bodies.size(); ++b) {
        if (bodies[b].fixed) continue;
        Pose& pose = bodies[b].pose;
        pose.position += ratio * (last_poses_[b].position - earlier_poses_[b].position);
        const Quat turn = last_poses_[b].rotation * earlier_poses_[b].rotation.conjugate();
        pose.rotation = (quat_exp(ratio * quat_log(turn)) * pose.rotation).normalized();
    }
    return true;
}

void MotionPredictor::record(const Mechanism& m, bool converged) {
    if (!converged || (closed_solves_ > 0 && m.rows_version() != rows_version_)) closed_solves_ = 0;
    if (!converged) return;
    std::swap(last_poses_, earlier_poses_);
    std::swap(last_values_, earlier_values_);
    for (size_t b = 0; b < last_poses_.size(); ++b) last_poses_[b] = m.bodies()[b].pose;
    for (size_t j = 0; j < last_values_.size(); ++j) last_values_[j] = m.joints()[j].state.value;
    rows_version_ = m.rows_version();
    closed_solves_ = std::min(closed_solves_ + 1, 2);
}

}  // namespace kj
