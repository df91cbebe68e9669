#include "joint_values.hpp"

#include "../joints/joint_type.hpp"

#include <algorithm>

namespace kj {

int joint_coordinates(const Model& model, const State& state, int joint, double out[kMaxJointCoordinates]) {
    model.require_joint(joint);
    const Joint& j = model.joints()[joint];
    const JointTypeOps& ops = joint_type_ops(j.spec.type);
    const int count = ops.coordinates(j.geometry, state.frame(j.spec.body_a), state.frame(j.spec.body_b), out);
    if (ops.drivable()) {
        for (int c = 0; c < ops.scalar_coordinates; ++c) out[c] = slot_value(model, state, model.coordinate_slot(joint, c));
    }
    return count;
}

double joint_value(const Model& model, const State& state, int joint) {
    model.require_joint(joint);
    const Joint& j = model.joints()[joint];
    double c[kMaxJointCoordinates] = {};
    const JointTypeOps& ops = joint_type_ops(j.spec.type);
    ops.coordinates(j.geometry, state.frame(j.spec.body_a), state.frame(j.spec.body_b), c);
    const double raw = ops.primary_value(c);
    return ops.drivable() ? continuous_value(model.coordinate_slots()[joint], state.joint_states()[joint].value, raw) : raw;
}

double slot_value(const Model& model, const State& state, int slot) {
    const CoordinateSlot& s = model.coordinate_slots()[slot];
    const Joint& j = model.joints()[s.joint];
    double c[kMaxJointCoordinates] = {};
    joint_type_ops(j.spec.type).coordinates(j.geometry, state.frame(j.spec.body_a), state.frame(j.spec.body_b), c);
    return continuous_value(s, state.joint_states()[slot].value, c[s.coordinate]);
}

double length_scale(const Model& model, const State& state) {
    if (model.settings().length_scale_mm > 0.0) return model.settings().length_scale_mm;
    Eigen::AlignedBox3d box;
    for (const Joint& j : model.joints()) {
        const Frame a = state.frame(j.spec.body_a);
        const Frame b = state.frame(j.spec.body_b);
        box.extend(a.position + a.rotation * j.geometry.anchor_a);
        box.extend(b.position + b.rotation * j.geometry.anchor_b);
    }
    const double half_diagonal = box.isEmpty() ? 0.0 : 0.5 * box.diagonal().norm();
    return std::max(1.0, half_diagonal);
}

}  // namespace kj
