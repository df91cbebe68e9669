#include "placement.hpp"

#include "../joints/joint_type.hpp"

namespace kj {

int coordinate_twists(const Model& model, const State& state, const TreeEdge& edge, CoordinateTwist out[kMaxJointCoordinates]) {
    const Joint& joint = model.joints()[edge.joint];
    const JointGeometry& g = joint.geometry;
    const Frame a = state.frame(joint.spec.body_a);
    const Frame b = state.frame(joint.spec.body_b);
    const double sign = edge.child_is_b ? 1.0 : -1.0;
    const Vec3 anchor_a = a.position + a.rotation * g.anchor_a;
    const Vec3 anchor_b = b.position + b.rotation * g.anchor_b;
    // A's anchor as the child moves: B's when the child is A (they coincide where the joint holds them).
    const Vec3 pivot = edge.child_is_b ? anchor_a : anchor_b;
    MotionAxis axes[kMaxJointCoordinates];
    const int count = joint_type_ops(joint.spec.type).motion_axes(g, a, b, axes);
    for (int k = 0; k < count; ++k)
        out[k] = CoordinateTwist{axes[k].rotation, axes[k].axis, axes[k].about_anchor_b ? anchor_b : pivot, axes[k].pitch, sign};
    return count;
}

void snap_child(const Model& model, State& state, const TreeEdge& edge) {
    const Joint& joint = model.joints()[edge.joint];
    const JointTypeOps& ops = joint_type_ops(joint.spec.type);
    const JointGeometry& g = joint.geometry;
    Pose& child = state.mutable_poses()[edge.child];
    child.rotation =
        ops.aligned_rotation(g, state.frame(joint.spec.body_a), state.frame(joint.spec.body_b), edge.child_is_b, child.rotation);
    const Frame a = state.frame(joint.spec.body_a);
    const Frame b = state.frame(joint.spec.body_b);
    Vec3 gap = (b.position + b.rotation * g.anchor_b) - (a.position + a.rotation * g.anchor_a);
    if (ops.kept_gap) {
        gap -= ops.kept_gap(g, a, b, gap);
    } else {
        MotionAxis axes[kMaxJointCoordinates];
        const int count = ops.motion_axes(g, a, b, axes);
        for (int k = 0; k < count; ++k) {
            if (!axes[k].rotation) gap -= gap.dot(axes[k].axis) * axes[k].axis;  // a slide is a coordinate, kept
        }
    }
    child.position += edge.child_is_b ? Vec3(-gap) : gap;
}

void move_child(const Model& model, State& state, const TreeEdge& edge, const double* delta) {
    CoordinateTwist twists[kMaxJointCoordinates];
    const int count = coordinate_twists(model, state, edge, twists);
    const bool rotation_vector = joint_type_ops(model.joints()[edge.joint].spec.type).rotation_vector_coordinates;
    apply_motion(motion_of_coordinates(twists, count, delta, rotation_vector), state.mutable_poses()[edge.child]);
}

void place_child_at(const Model& model, State& state, const TreeEdge& edge, double value) {
    snap_child(model, state, edge);
    // The value's coordinate moves; the joint's others stay as the snap left them.
    double delta[kMaxJointCoordinates] = {};
    delta[joint_type_ops(model.joints()[edge.joint].spec.type).value_coordinate] = value - joint_value(model, state, edge.joint);
    move_child(model, state, edge, delta);
    state.mutable_joint_states()[edge.joint].value = value;
}

}  // namespace kj
