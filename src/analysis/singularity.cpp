#include "singularity.hpp"

#include "../motion/motion_rows.hpp"
#include "../motion/velocity.hpp"
#include "../solve/constraint_singularity.hpp"
#include "../solve/solver.hpp"
#include "../solve/solver_workspace.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace kj {

namespace {

void keep_largest(std::vector<Participant>& list, double share) {
    double largest = 0.0;
    for (const Participant& p : list) largest = std::max(largest, p.share);
    for (Participant& p : list) p.share = largest > 0.0 ? p.share / largest : 0.0;
    list.erase(std::remove_if(list.begin(), list.end(), [&](const Participant& p) { return p.share < share; }), list.end());
    std::stable_sort(list.begin(), list.end(), [](const Participant& a, const Participant& b) { return a.share > b.share; });
}

}  // namespace

void constraint_participants(const Model& model, const SolverWorkspace& ws, double share, std::vector<Participant>& joints,
                             std::vector<Participant>& bodies) {
    const Eigen::VectorXd& x = ws.singular_direction;
    joints.clear();
    bodies.clear();
    for (size_t j = 0; j < model.joints().size(); ++j) {
        const Joint& joint = model.joints()[j];
        // B's motion relative to A's at B's anchor: [linear mm, L angular].
        const Vec6 a = block_rates(x, ws.joint_block_a[j]), b = block_rates(x, ws.joint_block_b[j]);
        const Vec3 anchor = joint.spec.body_b == kGround
                                ? Vec3(joint.geometry.anchor_b)
                                : Vec3(ws.linearization.frames[joint.spec.body_b].position +
                                       ws.linearization.frames[joint.spec.body_b].rotation * joint.geometry.anchor_b);
        const auto point_velocity = [&](const Vec6& t, int body) {
            const Vec3 origin = body == kGround ? Vec3::Zero() : ws.linearization.frames[body].position;
            return Vec3(t.head<3>() + (t.tail<3>() / ws.length_scale).cross(anchor - origin));
        };
        const Vec3 linear = point_velocity(b, joint.spec.body_b) - point_velocity(a, joint.spec.body_a);
        const Vec3 angular = b.tail<3>() - a.tail<3>();
        joints.push_back(Participant{static_cast<int>(j), std::sqrt(linear.squaredNorm() + angular.squaredNorm())});
    }
    for (size_t block = 0; block < ws.moving_bodies.size(); ++block)
        bodies.push_back(Participant{ws.moving_bodies[block], x.segment<6>(6 * static_cast<Eigen::Index>(block)).norm()});
    keep_largest(joints, share);
    keep_largest(bodies, share);
}

InverseSingularity inverse_singularity(const Model& model, State& state, Workspaces& workspaces, int body, const Vec3& local_point,
                                       bool with_orientation, double share) {
    InverseSingularity out;
    const size_t columns = active_count(state);
    if (columns == 0) return out;
    const int rows = with_orientation ? 6 : 3;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(6, static_cast<Eigen::Index>(columns));
    drive_jacobian(model, state, workspaces, body, nullptr, jacobian.data(), static_cast<size_t>(jacobian.size()));
    const double length_scale = workspaces.forward(model, state).length_scale;
    // The twist's origin velocity moved to the point; angular rows per L rad/s; columns per core unit,
    // a turn's per L rad/s.
    const Vec3 arm = state.poses()[body].rotation * local_point;
    Eigen::MatrixXd scaled(rows, static_cast<Eigen::Index>(columns));
    size_t column = 0;
    const auto& joint_states = state.joint_states();
    for (size_t s = 0; s < joint_states.size(); ++s) {
        if (!joint_states[s].driven) continue;
        const auto c = static_cast<Eigen::Index>(column++);
        const bool turn = model.coordinate_slots()[s].quantity == Quantity::Angle;
        const double per_core_unit = caller_unit(model.coordinate_slots()[s].quantity) / (turn ? length_scale : 1.0);
        const Vec3 angular = jacobian.block<3, 1>(3, c) / kDegPerRad;  // rad/s per unit rate
        const Vec3 linear = jacobian.block<3, 1>(0, c) + angular.cross(arm);
        scaled.block<3, 1>(0, c) = linear * per_core_unit;
        if (with_orientation) scaled.block<3, 1>(3, c) = angular * length_scale * per_core_unit;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeFullV);
    const Eigen::Index k = std::min<Eigen::Index>(rows, static_cast<Eigen::Index>(columns)) - 1;
    out.measure = svd.singularValues()(k);
    const Eigen::VectorXd lost = svd.matrixV().col(k);
    for (Eigen::Index c = 0; c < lost.size(); ++c) out.drives.push_back(Participant{static_cast<int>(c), std::abs(lost(c))});
    keep_largest(out.drives, share);
    return out;
}

SingularityQuery query_singularity(const Model& model, State& state, Workspaces& workspaces, int body, const Vec3& local_point,
                                   bool with_orientation) {
    model.require_body(body, "body");
    SolverWorkspace& ws = prepare_motion(model, state, workspaces);
    SingularityQuery out;
    if (!ws.moving_bodies.empty()) {
        bool made = false;
        current_linearization(model, state, workspaces, &made);
        out.factorized = made;
        out.constraint_measure = estimate_constraint_singularity(model, ws, kQuerySingularityIterations);
        constraint_participants(model, ws, kParticipantShare, out.constraint_joints, out.constraint_bodies);
    }
    out.inverse = inverse_singularity(model, state, workspaces, body, local_point, with_orientation, kParticipantShare);
    return out;
}

}  // namespace kj
