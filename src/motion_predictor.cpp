#include "motion_predictor.hpp"

#include <algorithm>
#include <cmath>

namespace kj {

namespace {

// The history is trusted only for drive motions that continue one another (nearly parallel, similar
// size); anything else, such as a reversal or a jump, starts from the last pose.
constexpr double kMinCosine = 0.9;
constexpr double kMaxRatio = 2.0;

struct DriveMotion {
    double dot = 0.0, a_sq = 0.0, b_sq = 0.0;
    bool continues() const { return a_sq > 0.0 && b_sq > 0.0 && dot >= kMinCosine * std::sqrt(a_sq * b_sq); }
};

}  // namespace

void MotionPredictor::resize(size_t body_count, size_t joint_count) {
    for (Closed& c : history_) {
        c.poses.assign(body_count, Pose{});
        c.values.assign(joint_count, 0.0);
    }
    count_ = 0;
}

bool MotionPredictor::history_matches(const Mechanism& m) const {
    if (count_ < 2 || m.rows_version() != rows_version_ || !m.targets().empty()) return false;
    // Anything that moved the bodies since the last solve (a pose set by the caller) voids the history.
    const std::vector<Pose>& last = back(0).poses;
    for (size_t b = 0; b < last.size(); ++b) {
        const Pose& pose = m.bodies()[b].pose;
        if (pose.position != last[b].position || pose.rotation.coeffs() != last[b].rotation.coeffs()) return false;
    }
    for (const Joint& joint : m.joints()) {
        if (joint.state.limit_active) return false;  // the active set may change: no extrapolation across it
    }
    return true;
}

bool MotionPredictor::predict(Mechanism& m) const {
    if (!history_matches(m)) return false;
    // Each closed solve's place along the last drive motion d = v0 - v1: u = <v - v0, d> / |d|^2,
    // so the last solve sits at 0, the one before at -1, and the target at u_target.
    const auto& joints = m.joints();
    const std::vector<double>& v0 = back(0).values;
    const std::vector<double>& v1 = back(1).values;
    DriveMotion now_vs_last, last_vs_before;
    double u_before = 0.0;
    for (size_t j = 0; j < joints.size(); ++j) {
        if (!joints[j].state.driven) continue;
        const double d = v0[j] - v1[j], now = joints[j].state.drive_target - v0[j];
        now_vs_last.dot += now * d;
        now_vs_last.a_sq += now * now;
        now_vs_last.b_sq += d * d;
        if (count_ == 3) {
            const double before = v1[j] - back(2).values[j];
            last_vs_before.dot += before * d;
            last_vs_before.a_sq += before * before;
            last_vs_before.b_sq += d * d;
            u_before += (back(2).values[j] - v0[j]) * d;
        }
    }
    if (!now_vs_last.continues()) return false;
    const double u = now_vs_last.dot / now_vs_last.b_sq;
    if (u > kMaxRatio) return false;
    // Lagrange weights of the closed poses at u: quadratic through three, else the secant through two.
    double w0 = 1.0 + u, w1 = -u, w2 = 0.0;
    if (count_ == 3 && last_vs_before.continues()) {
        const double ub = u_before / now_vs_last.b_sq;  // about -2
        w0 = (u + 1.0) * (u - ub) / ((0.0 + 1.0) * (0.0 - ub));
        w1 = u * (u - ub) / ((-1.0) * (-1.0 - ub));
        w2 = u * (u + 1.0) / (ub * (ub + 1.0));
    }
    auto& bodies = m.mutable_bodies();
    for (size_t b = 0; b < bodies.size(); ++b) {
        if (bodies[b].fixed) continue;
        const Pose& p0 = back(0).poses[b];
        const Pose& p1 = back(1).poses[b];
        Vec3 position = w0 * p0.position + w1 * p1.position;
        Vec3 turn = w1 * quat_log(p1.rotation * p0.rotation.conjugate());  // rotation vectors relative to the last pose
        if (w2 != 0.0) {
            const Pose& p2 = back(2).poses[b];
            position += w2 * p2.position;
            turn += w2 * quat_log(p2.rotation * p0.rotation.conjugate());
        }
        bodies[b].pose.position = position;
        bodies[b].pose.rotation = (quat_exp(turn) * p0.rotation).normalized();
    }
    return true;
}

void MotionPredictor::record(const Mechanism& m, bool converged) {
    if (!converged || (count_ > 0 && m.rows_version() != rows_version_)) count_ = 0;
    if (!converged) return;
    newest_ = (newest_ + 1) % 3;
    Closed& slot = history_[newest_];
    for (size_t b = 0; b < slot.poses.size(); ++b) slot.poses[b] = m.bodies()[b].pose;
    for (size_t j = 0; j < slot.values.size(); ++j) slot.values[j] = m.joints()[j].state.value;
    rows_version_ = m.rows_version();
    count_ = std::min(count_ + 1, 3);
}

}  // namespace kj
