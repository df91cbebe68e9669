#include "model.hpp"

#include "../joints/joint_type.hpp"
#include "error.hpp"
#include "input_checks.hpp"

namespace kj {

namespace {

std::string joint_label(const Joint& joint, int index) {
    return joint.spec.name.empty() ? "joint " + std::to_string(index) : "joint '" + joint.spec.name + "'";
}

std::string coordinate_names(const JointTypeOps& ops) {
    std::string names;
    for (int c = 0; c < ops.scalar_coordinates; ++c)
        names += (c == 0 ? "" : c + 1 == ops.scalar_coordinates ? " and " : ", ") + std::to_string(c) + " (" + ops.coordinate[c].name + ")";
    return names;
}

}  // namespace

void Model::require_body(int body, const char* what) const {
    if (body < 0 || body >= static_cast<int>(bodies_.size())) {
        fail(ErrorCode::OutOfRange, std::string(what) + " = " + std::to_string(body) + " is not a body of this mechanism (" +
                                        std::to_string(bodies_.size()) + " bodies)");
    }
}

void Model::check_body_reference(int body, const char* what) const {
    if (body != kGround && (body < 0 || body >= static_cast<int>(bodies_.size()))) {
        fail(ErrorCode::OutOfRange, std::string(what) + " = " + std::to_string(body) + " is not a body of this mechanism (" +
                                        std::to_string(bodies_.size()) + " bodies; -1 is the world)");
    }
}

int Model::find_body(const std::string& name) const {
    const auto it = body_names_.find(name);
    return it == body_names_.end() ? kNotFound : it->second;
}

int Model::find_joint(const std::string& name) const {
    const auto it = joint_names_.find(name);
    return it == joint_names_.end() ? kNotFound : it->second;
}

void Model::require_joint(int joint) const {
    if (joint < 0 || joint >= static_cast<int>(joints_.size())) {
        fail(ErrorCode::OutOfRange,
             "joint = " + std::to_string(joint) + " is not a joint of this mechanism (" + std::to_string(joints_.size()) + " joints)");
    }
}

int Model::coordinate_slot(int joint, int coordinate) const {
    require_joint(joint);
    const Joint& j = joints_[joint];
    const JointTypeOps& ops = joint_type_ops(j.spec.type);
    if (!ops.drivable()) {
        fail(ErrorCode::InvalidState, joint_label(j, joint) + " is " + ops.name + "; only " + joint_type_names(true) +
                                          " joints have coordinates that take drives and limits");
    }
    if (coordinate < 0 || coordinate >= ops.scalar_coordinates) {
        fail(ErrorCode::OutOfRange, "coordinate = " + std::to_string(coordinate) + " is not one of " + ops.name + " " +
                                        joint_label(j, joint) + "'s coordinates: " + coordinate_names(ops));
    }
    if (coordinate == ops.value_coordinate) return joint;
    const int other = coordinate < ops.value_coordinate ? coordinate : coordinate - 1;
    return static_cast<int>(joints_.size()) + j.first_other_slot + other;
}

int Model::value_slot(int joint, const char* per_coordinate_call) const {
    require_joint(joint);
    const Joint& j = joints_[joint];
    const JointTypeOps& ops = joint_type_ops(j.spec.type);
    if (ops.scalar_coordinates > 1) {
        fail(ErrorCode::InvalidState, joint_label(j, joint) + " is " + ops.name + ", with coordinates " + coordinate_names(ops) +
                                          "; give the coordinate (" + per_coordinate_call + ")");
    }
    return joint;
}

void Model::check_drive(int slot, double value) const {
    const Joint& j = joints_[slots_[slot].joint];
    require_value(value, "the drive value");
    if (!slots_[slot].drivable) {
        fail(ErrorCode::InvalidState, joint_label(j, slots_[slot].joint) + " is " + joint_type_ops(j.spec.type).name + "; only " +
                                          joint_type_names(true) + " joints take a drive");
    }
}

void Model::check_target(const Target& t) const {
    require_body(t.body, "link");
    if (bodies_[t.body].fixed)
        fail(ErrorCode::InvalidArgument, "link '" + bodies_[t.body].name + "' is fixed; a target needs a moving body");
    require_finite(t.local_point, "local_point");
    require_finite(t.world_point, "world_target");
    if (t.has_orientation) checked_rotation(t.world_rotation, "target rotation");
}

}  // namespace kj
