#include "motion_predictor.hpp"

#include "../joints/joint_type.hpp"

#include <algorithm>
#include <cmath>

namespace kj {

namespace {

// The history is trusted only for drive motions that continue one another (nearly parallel, similar
// size); anything else, such as a reversal or a jump, starts from the last pose.
constexpr double kMinCosine = 0.9;
constexpr double kMaxRatio = 2.0;

constexpr int kDepth = MotionHistory::kDepth;

// The closed solve `age` solves back (0: the last one).
const MotionHistory::Closed& back(const MotionHistory& h, int age) { return h.closed[(h.newest + kDepth - age) % kDepth]; }

struct DriveMotion {
    double dot = 0.0, a_sq = 0.0, b_sq = 0.0;
    bool continues() const { return a_sq > 0.0 && b_sq > 0.0 && dot >= kMinCosine * std::sqrt(a_sq * b_sq); }
    // Within kMaxRatio of each other in length. Two closed solves much closer together than the last
    // step (the drive slowing to turn back) make the Lagrange weights through them large and opposite:
    // the extrapolation then magnifies the tiny difference of two poses, curvature and all, into a
    // start far from this branch (a 0.1 deg step before a 1.1 deg one gave weights of -56 and +50).
    bool similar_size() const { return a_sq <= kMaxRatio * kMaxRatio * b_sq && b_sq <= kMaxRatio * kMaxRatio * a_sq; }
};

}  // namespace

void MotionPredictor::reset(const Model& model, State& state) {
    const size_t inputs = std::max<size_t>(state.joint_states().size(), 6);  // a drive per slot at most
    MotionHistory& h = state.mutable_history();
    for (MotionHistory::Closed& c : h.closed) {
        c.poses.assign(model.bodies().size(), Pose{});
        c.inputs.reserve(inputs);
    }
    now_.reserve(inputs);
    h.count = 0;
}

void MotionPredictor::motion_coordinates(const State& state, bool requested, std::vector<double>& out) {
    out.clear();  // keeps the capacity: no allocation once sized
    if (state.targets().empty()) {
        for (const JointState& joint_state : state.joint_states()) {
            if (joint_state.driven) out.push_back(requested ? joint_state.drive_target : joint_state.value);
        }
    } else {
        for (const Target& t : state.targets()) {
            for (int k = 0; k < 3; ++k) out.push_back(t.world_point[k]);
        }
    }
}

bool MotionPredictor::history_matches(const Model& model, const State& state) {
    const MotionHistory& h = state.history();
    if (h.count < 2 || kj::rows_version(model, state) != h.rows_version || h.tracking != !state.targets().empty()) return false;
    // Anything that moved the bodies since the last solve (a pose set by the caller) voids the history.
    const std::vector<Pose>& last = back(h, 0).poses;
    for (size_t b = 0; b < last.size(); ++b) {
        const Pose& pose = state.poses()[b];
        if (pose.position != last[b].position || pose.rotation.coeffs() != last[b].rotation.coeffs()) return false;
    }
    for (const JointState& joint_state : state.joint_states()) {
        if (joint_state.limit_active) return false;  // the active set may change: no extrapolation across it
    }
    return true;
}

bool MotionPredictor::predict(const Model& model, State& state) const {
    if (!history_matches(model, state)) return false;
    const MotionHistory& h = state.history();
    motion_coordinates(state, true, now_);
    for (int age = 0; age < h.count; ++age) {
        if (back(h, age).inputs.size() != now_.size()) return false;
    }
    // Each closed solve's place along the last motion d = v0 - v1: t = <v - v0, d> / |d|^2, so the
    // last solve sits at 0, the one before at -1, and this solve's inputs at u.
    const std::vector<double>& v0 = back(h, 0).inputs;
    const std::vector<double>& v1 = back(h, 1).inputs;
    DriveMotion now_vs_last;
    for (size_t i = 0; i < v0.size(); ++i) {
        const double d = v0[i] - v1[i], now = now_[i] - v0[i];
        now_vs_last.dot += now * d;
        now_vs_last.a_sq += now * now;
        now_vs_last.b_sq += d * d;
    }
    if (!now_vs_last.continues()) return false;
    const double u = now_vs_last.dot / now_vs_last.b_sq;
    if (u > kMaxRatio) return false;
    // Older solves count while their steps continue the last one (direction and size).
    std::array<double, kDepth> node{0.0, -1.0};
    int used = 2;
    // A tracked solve anchors the joints the targets leave free on their predicted values, so the
    // higher orders' larger weights would let those drift: it stops at the quadratic.
    const int depth = std::min(h.count, h.tracking ? 3 : kDepth);
    for (int age = 2; age < depth; ++age) {
        const std::vector<double>& older = back(h, age).inputs;
        const std::vector<double>& newer = back(h, age - 1).inputs;
        DriveMotion step;
        double along = 0.0;
        for (size_t i = 0; i < v0.size(); ++i) {
            const double d = v0[i] - v1[i], s = newer[i] - older[i];
            step.dot += s * d;
            step.a_sq += s * s;
            step.b_sq += d * d;
            along += (older[i] - v0[i]) * d;
        }
        if (!step.continues() || !step.similar_size()) break;
        node[age] = along / now_vs_last.b_sq;  // about -age
        used = age + 1;
    }
    // Lagrange weights of the closed poses at u.
    std::array<double, kDepth> weight{};
    for (int k = 0; k < used; ++k) {
        weight[k] = 1.0;
        for (int l = 0; l < used; ++l) {
            if (l != k) weight[k] *= (u - node[l]) / (node[k] - node[l]);
        }
    }
    // A body's quaternion traces a smooth curve in R^4 (each taken on the last one's side), so its
    // components extrapolate as accurately as the positions do; normalising puts it back on the sphere.
    const auto& bodies = model.bodies();
    std::vector<Pose>& poses = state.mutable_poses();
    for (size_t b = 0; b < bodies.size(); ++b) {
        if (bodies[b].fixed) continue;
        const Pose& p0 = back(h, 0).poses[b];
        Vec3 position = weight[0] * p0.position;
        Eigen::Vector4d rotation = weight[0] * p0.rotation.coeffs();
        for (int age = 1; age < used; ++age) {
            const Pose& p = back(h, age).poses[b];
            position += weight[age] * p.position;
            const double side = p.rotation.coeffs().dot(p0.rotation.coeffs()) < 0.0 ? -1.0 : 1.0;
            rotation += (side * weight[age]) * p.rotation.coeffs();
        }
        poses[b].position = position;
        // A body turning so fast that the extrapolation nearly cancels keeps its last orientation.
        poses[b].rotation = rotation.squaredNorm() > 0.25 ? Quat(rotation.normalized()) : p0.rotation;
    }
    // Inverse mode holds the active joints at their values: they must be the predicted ones. (A forward
    // solve only uses them as the reference for revolute turns, which the last values serve as well.)
    if (h.tracking) {
        for (size_t s = 0; s < model.coordinate_slots().size(); ++s) {
            if (model.coordinate_slots()[s].drivable) state.mutable_joint_states()[s].value = slot_value(model, state, static_cast<int>(s));
        }
    }
    return true;
}

void MotionPredictor::record(const Model& model, State& state, bool met) {
    const bool tracking = !state.targets().empty();
    MotionHistory& h = state.mutable_history();
    if (!met || (h.count > 0 && (kj::rows_version(model, state) != h.rows_version || tracking != h.tracking))) h.count = 0;
    if (!met) return;
    h.newest = (h.newest + 1) % kDepth;
    MotionHistory::Closed& slot = h.closed[h.newest];
    for (size_t b = 0; b < slot.poses.size(); ++b) slot.poses[b] = state.poses()[b];
    motion_coordinates(state, false, slot.inputs);
    h.rows_version = kj::rows_version(model, state);
    h.tracking = tracking;
    h.count = std::min(h.count + 1, kDepth);
}

}  // namespace kj
