#include "mechanism.hpp"

#include "../joints/joint_type.hpp"
#include "error.hpp"
#include "input_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kj {

namespace {

// The numbers only some types read: a screw's lead, a distance joint's length.
void check_type_parameters(const JointSpec& spec, const Frame& a, const Frame& b) {
    if (spec.type == JointType::Screw) {
        require_value(spec.lead, "lead");
        if (spec.lead == 0.0)
            fail(ErrorCode::InvalidArgument, "a screw joint needs a lead (mm per turn) other than 0; a revolute joint is one with none");
        if (std::abs(spec.lead) < kMinScrewLeadMm)
            fail(ErrorCode::InvalidArgument,
                 "lead = " + std::to_string(spec.lead) + " mm per turn is finer than the 1e-06 mm per turn accepted");
    }
    if (spec.type == JointType::Distance) {
        require_value(spec.distance, "distance");
        if (spec.distance < 0.0) fail(ErrorCode::InvalidArgument, "distance = " + std::to_string(spec.distance) + " mm is negative");
        const Vec3 separation = (b.position + b.rotation * spec.anchor_b) - (a.position + a.rotation * spec.anchor_a);
        if (spec.distance == 0.0 && !(separation.norm() > 0.0))
            fail(
                ErrorCode::InvalidArgument,
                "a distance joint's anchors coincide in the assembled pose and no distance is given: give the rod's length (distance, mm)");
    }
}

CoordinateSlot make_slot(int joint, const JointTypeOps& ops, int coordinate) {
    CoordinateSlot slot;
    slot.joint = joint;
    slot.coordinate = coordinate;
    slot.drivable = ops.drivable();
    slot.quantity = ops.coordinate[coordinate].quantity;
    slot.wraps = slot.drivable && slot.quantity == Quantity::Angle;
    return slot;
}

// "joint 'lift'", or "joint 3" for one without a name.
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

int Mechanism::add_body(const std::string& name, const Pose& pose, bool fixed) {
    ++state_epoch_;
    if (bodies_.size() >= static_cast<size_t>(kMaxBodies)) {
        fail(ErrorCode::InvalidState, "the mechanism has " + std::to_string(kMaxBodies) + " bodies, the most one mechanism may have");
    }
    require_name(name, "the body's name");
    require_finite(pose.position, "body pose position");
    const Quat rotation = checked_rotation(pose.rotation, "body pose rotation");
    if (!name.empty() && find_body(name) != kNotFound) fail(ErrorCode::DuplicateName, "a body named '" + name + "' already exists");
    bodies_.push_back(Body{name, fixed, pose});
    state_.poses.push_back(Pose{pose.position, rotation});
    if (!name.empty()) body_names_.emplace(name, static_cast<int>(bodies_.size()) - 1);
    ++topology_version_;
    return static_cast<int>(bodies_.size()) - 1;
}

void Mechanism::require_body(int body, const char* what) const {
    if (body < 0 || body >= static_cast<int>(bodies_.size())) {
        fail(ErrorCode::OutOfRange, std::string(what) + " = " + std::to_string(body) + " is not a body of this mechanism (" +
                                        std::to_string(bodies_.size()) + " bodies)");
    }
}

void Mechanism::check_body_reference(int body, const char* what) const {
    if (body != kGround && (body < 0 || body >= static_cast<int>(bodies_.size()))) {
        fail(ErrorCode::OutOfRange, std::string(what) + " = " + std::to_string(body) + " is not a body of this mechanism (" +
                                        std::to_string(bodies_.size()) + " bodies; -1 is the world)");
    }
}

int Mechanism::add_joint(const JointSpec& spec) {
    ++state_epoch_;
    const int type = static_cast<int>(spec.type);
    if (type < 0 || type >= kJointTypeCount) {
        fail(ErrorCode::InvalidArgument, "joint type " + std::to_string(type) + " is not a known joint type");
    }
    if (joints_.size() >= static_cast<size_t>(kMaxJoints)) {
        fail(ErrorCode::InvalidState, "the mechanism has " + std::to_string(kMaxJoints) + " joints, the most one mechanism may have");
    }
    require_name(spec.name, "the joint's name");
    check_body_reference(spec.body_a, "body_a");
    check_body_reference(spec.body_b, "body_b");
    if (spec.body_a == spec.body_b) fail(ErrorCode::InvalidArgument, "a joint must connect two different bodies (body_a == body_b)");
    require_finite(spec.anchor_a, "anchor_a");
    require_finite(spec.anchor_b, "anchor_b");
    const JointTypeOps& ops = joint_type_ops(spec.type);
    // The geometry is frozen from unit axes; the spec keeps what the caller gave.
    JointSpec unit_spec = spec;
    if (ops.uses_axis_a) unit_spec.axis_a = checked_direction(spec.axis_a, "axis_a");
    if (ops.axis_b_role) {
        unit_spec.axis_b = checked_direction(spec.axis_b, ops.axis_b_role);
    } else if (!all_finite(spec.axis_b)) {
        fail(ErrorCode::InvalidArgument, "axis_b has a non-finite component");
    } else if (spec.axis_b != Vec3::Zero()) {
        unit_spec.axis_b = checked_direction(spec.axis_b, "axis_b");
    }
    require_value(spec.value_at_assembly, "value_at_assembly");
    check_type_parameters(spec, frame(spec.body_a), frame(spec.body_b));
    require_limits(spec.lower_limit, spec.upper_limit);
    if (spec.use_limits && !ops.drivable()) {
        fail(ErrorCode::InvalidArgument, "limits apply to " + joint_type_names(true) + " joints, not " + ops.name);
    }
    if (spec.use_limits && ops.scalar_coordinates > 1) {
        fail(ErrorCode::InvalidArgument,
             std::string("a ") + ops.name +
                 " joint's limits are set per coordinate (kj_joint_set_coordinate_limits), not in its definition");
    }
    if (!spec.name.empty() && find_joint(spec.name) != kNotFound)
        fail(ErrorCode::DuplicateName, "a joint named '" + spec.name + "' already exists");

    Joint joint;
    joint.spec = spec;
    ops.freeze(unit_spec, frame(spec.body_a), frame(spec.body_b), joint.geometry);
    const double unit = value_unit(spec.type);
    joint.geometry.value_at_assembly = spec.value_at_assembly / unit;
    const int index = static_cast<int>(joints_.size());
    // The value's slot goes in at the joint's index, before the other coordinates' slots, which move up one.
    CoordinateSlot value_slot = make_slot(index, ops, ops.value_coordinate);
    value_slot.offset = joint.geometry.value_at_assembly;
    value_slot.use_limits = spec.use_limits;
    value_slot.lower_as_given = spec.lower_limit;
    value_slot.upper_as_given = spec.upper_limit;
    value_slot.lower = spec.lower_limit / unit;
    value_slot.upper = spec.upper_limit / unit;
    slots_.insert(slots_.begin() + index, value_slot);
    JointState state;
    state.value = joint.geometry.value_at_assembly;
    state_.joints.insert(state_.joints.begin() + index, state);
    joint.first_other_slot = static_cast<int>(slots_.size()) - (index + 1);
    joint.value_wraps = ops.value_wraps();
    joint.value_is_angle = ops.value_quantity() == Quantity::Angle;
    for (int c = 0; c < ops.scalar_coordinates; ++c) {
        if (c == ops.value_coordinate) continue;
        slots_.push_back(make_slot(index, ops, c));
        state_.joints.push_back(JointState{});
        ++joint.other_slot_count;
    }
    joints_.push_back(joint);
    joint_coupling_counts_.push_back(0);
    if (!spec.name.empty()) joint_names_.emplace(spec.name, index);
    ++topology_version_;
    ++rows_version_;
    return index;
}

int Mechanism::find_body(const std::string& name) const {
    const auto it = body_names_.find(name);
    return it == body_names_.end() ? kNotFound : it->second;
}

int Mechanism::find_joint(const std::string& name) const {
    const auto it = joint_names_.find(name);
    return it == joint_names_.end() ? kNotFound : it->second;
}

void Mechanism::require_joint(int joint) const {
    if (joint < 0 || joint >= static_cast<int>(joints_.size())) {
        fail(ErrorCode::OutOfRange,
             "joint = " + std::to_string(joint) + " is not a joint of this mechanism (" + std::to_string(joints_.size()) + " joints)");
    }
}

int Mechanism::coordinate_slot(int joint, int coordinate) const {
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

int Mechanism::value_slot(int joint, const char* per_coordinate_call) const {
    require_joint(joint);
    const Joint& j = joints_[joint];
    const JointTypeOps& ops = joint_type_ops(j.spec.type);
    if (ops.scalar_coordinates > 1) {
        fail(ErrorCode::InvalidState, joint_label(j, joint) + " is " + ops.name + ", with coordinates " + coordinate_names(ops) +
                                          "; give the coordinate (" + per_coordinate_call + ")");
    }
    return joint;
}

void Mechanism::check_drive(int slot, double value) const {
    const Joint& j = joints_[slots_[slot].joint];
    require_value(value, "the drive value");
    if (!slots_[slot].drivable) {
        fail(ErrorCode::InvalidState, joint_label(j, slots_[slot].joint) + " is " + joint_type_ops(j.spec.type).name + "; only " +
                                          joint_type_names(true) + " joints take a drive");
    }
}

void Mechanism::set_drive(int slot, double value) {
    ++state_epoch_;
    check_drive(slot, value);
    JointState& state = state_.joints[slot];
    if (!state.driven) ++rows_version_;
    state.driven = true;
    state.limit_active = false;
    state.drive_request = value / caller_unit(slots_[slot].quantity);
    state.drive_request_as_given = value;
}

void Mechanism::clear_drive(int slot) {
    ++state_epoch_;
    JointState& state = state_.joints[slot];
    if (state.driven) ++rows_version_;
    state.driven = false;
    state.drive_clamped = false;
}

void Mechanism::set_limits(int slot, bool enabled, double lower, double upper) {
    ++state_epoch_;
    CoordinateSlot& s = slots_[slot];
    Joint& j = joints_[s.joint];
    require_limits(lower, upper);  // kept even when not in use, so checked even then
    if (enabled && !s.drivable)
        fail(ErrorCode::InvalidState,
             std::string("limits apply to ") + joint_type_names(true) + " joints, not " + joint_type_ops(j.spec.type).name);
    if (slot == s.joint) {  // the value's: the definition reads them back
        j.spec.use_limits = enabled;
        j.spec.lower_limit = lower;
        j.spec.upper_limit = upper;
    }
    const double unit = caller_unit(s.quantity);
    s.use_limits = enabled;
    s.lower_as_given = lower;
    s.upper_as_given = upper;
    s.lower = lower / unit;
    s.upper = upper / unit;
    state_.joints[slot].limit_active = false;
    ++rows_version_;
}

void Mechanism::set_body_pose(int body, const Pose& pose) {
    ++state_epoch_;
    require_body(body, "body");
    require_finite(pose.position, "pose position");
    const Pose target{pose.position, checked_rotation(pose.rotation, "pose rotation")};
    std::vector<Pose>& poses = state_.poses;
    if (bodies_[body].fixed) {
        // Moving the fixed frame carries every moving body with it, so the warm start stays assembled.
        const Pose from = poses[body];
        const Quat delta_rotation = target.rotation * from.rotation.conjugate();
        for (size_t other = 0; other < bodies_.size(); ++other) {
            if (bodies_[other].fixed) continue;
            poses[other].position = target.position + delta_rotation * (poses[other].position - from.position);
            poses[other].rotation = (delta_rotation * poses[other].rotation).normalized();
        }
    }
    poses[body] = target;
    for (size_t slot = 0; slot < slots_.size(); ++slot) {
        if (slots_[slot].drivable) state_.joints[slot].value = slot_value(static_cast<int>(slot));
    }
}

void Mechanism::set_body_fixed(int body, bool fixed) {
    ++state_epoch_;
    require_body(body, "body");
    if (bodies_[body].fixed == fixed) return;
    // A target's rows live on a moving body's block: a pinned body would have none to write.
    if (fixed && std::any_of(state_.targets.begin(), state_.targets.end(), [&](const Target& t) { return t.body == body; })) {
        fail(ErrorCode::InvalidState,
             "body '" + bodies_[body].name + "' (" + std::to_string(body) + ") has a target; clear the target before fixing the body");
    }
    bodies_[body].fixed = fixed;
    ++topology_version_;  // the moving bodies, and so the pattern, change
    ++rows_version_;
}

void Mechanism::set_settings(const SolverSettings& s) {
    ++state_epoch_;
    // The ranges bound one solve's work (docs/c-api.md): at most 7 x max_substeps sub-step attempts
    // (each accepted one with at most six halvings before it), each of a bounded number of phases of
    // at most max_iterations iterations.
    if (s.max_iterations < 1 || s.max_iterations > kMaxIterationsSetting)
        fail(ErrorCode::InvalidArgument, "max_iterations must be in 1 .. 1000");
    if (!std::isfinite(s.damping) || s.damping < 0.0 || s.damping > 1e6)
        fail(ErrorCode::InvalidArgument, "damping must be finite, in 0 .. 1e6");
    if (!std::isfinite(s.tolerance_mm) || s.tolerance_mm <= 0.0 || s.tolerance_mm > 1e3) {
        fail(ErrorCode::InvalidArgument, "tolerance_mm must be in (0, 1000] mm");
    }
    if (!std::isfinite(s.length_scale_mm) || s.length_scale_mm < 0.0 || s.length_scale_mm > kMaxMagnitude) {
        fail(ErrorCode::InvalidArgument, "length_scale_mm must be in 0 .. 1e+09 (0 = automatic)");
    }
    if (!(s.max_drive_step_deg >= kMinDriveStepDeg && s.max_drive_step_deg <= 360.0)) {
        fail(ErrorCode::InvalidArgument, "max_drive_step_deg must be in 0.001 .. 360");
    }
    if (!(s.max_drive_step_mm == 0.0 || (s.max_drive_step_mm >= kMinDriveStepMm && s.max_drive_step_mm <= kMaxMagnitude))) {
        fail(ErrorCode::InvalidArgument, "max_drive_step_mm must be 0 (automatic) or in 0.001 .. 1e+09");
    }
    if (s.max_substeps < 1 || s.max_substeps > kMaxSubstepsSetting) fail(ErrorCode::InvalidArgument, "max_substeps must be in 1 .. 10000");
    // The workspace caches the backend and the length scale: rebuild it only when they change.
    const int backend = static_cast<int>(s.linear_backend);
    if (backend < 0 || backend >= kLinearBackendCount) {
        fail(ErrorCode::InvalidArgument, "linear_backend = " + std::to_string(backend) + " is not a KJ_LINEAR_BACKEND_* value (0 .. 2)");
    }
    const bool workspace_changed = s.linear_backend != settings_.linear_backend || s.length_scale_mm != settings_.length_scale_mm;
    settings_ = s;
    if (workspace_changed) ++topology_version_;
    ++rows_version_;
}

int Mechanism::joint_coordinates(int joint, double out[kMaxJointCoordinates]) const {
    require_joint(joint);
    const Joint& j = joints_[joint];
    const int count = joint_type_ops(j.spec.type).coordinates(j.geometry, frame(j.spec.body_a), frame(j.spec.body_b), out);
    const JointTypeOps& ops = joint_type_ops(j.spec.type);
    if (ops.drivable()) {
        for (int c = 0; c < ops.scalar_coordinates; ++c) out[c] = slot_value(coordinate_slot(joint, c));
    }
    return count;
}

double Mechanism::joint_value(int joint) const {
    require_joint(joint);
    const Joint& j = joints_[joint];
    double c[kMaxJointCoordinates] = {};
    const JointTypeOps& ops = joint_type_ops(j.spec.type);
    ops.coordinates(j.geometry, frame(j.spec.body_a), frame(j.spec.body_b), c);
    const double raw = ops.primary_value(c);
    return ops.drivable() ? continuous_value(slots_[joint], state_.joints[joint].value, raw) : raw;
}

double Mechanism::slot_value(int slot) const {
    const CoordinateSlot& s = slots_[slot];
    const Joint& j = joints_[s.joint];
    double c[kMaxJointCoordinates] = {};
    joint_type_ops(j.spec.type).coordinates(j.geometry, frame(j.spec.body_a), frame(j.spec.body_b), c);
    return continuous_value(s, state_.joints[slot].value, c[s.coordinate]);
}

void Mechanism::restore_state(const State& saved) {
    ++state_epoch_;
    if (saved.poses.size() != bodies_.size() || saved.joints.size() != slots_.size()) {
        fail(ErrorCode::InvalidState, "a saved state of another topology (" + std::to_string(saved.poses.size()) + " bodies, " +
                                          std::to_string(saved.joints.size()) + " joints) cannot be restored");
    }
    const auto same_rows = [](const Target& a, const Target& b) {
        return a.body == b.body && a.has_orientation == b.has_orientation && a.local_point == b.local_point;
    };
    const bool targets_changed = saved.targets.size() != state_.targets.size() ||
                                 !std::equal(saved.targets.begin(), saved.targets.end(), state_.targets.begin(), same_rows);
    bool drives_changed = false;
    for (size_t slot = 0; slot < slots_.size(); ++slot)
        drives_changed = drives_changed || saved.joints[slot].driven != state_.joints[slot].driven;
    state_ = saved;
    if (targets_changed) ++targets_version_;
    if (drives_changed) ++rows_version_;
}

double Mechanism::length_scale() const {
    if (settings_.length_scale_mm > 0.0) return settings_.length_scale_mm;
    Eigen::AlignedBox3d box;
    for (const Joint& j : joints_) {
        box.extend(frame(j.spec.body_a).position + frame(j.spec.body_a).rotation * j.geometry.anchor_a);
        box.extend(frame(j.spec.body_b).position + frame(j.spec.body_b).rotation * j.geometry.anchor_b);
    }
    const double half_diagonal = box.isEmpty() ? 0.0 : 0.5 * box.diagonal().norm();
    return std::max(1.0, half_diagonal);
}

void Mechanism::check_target(const Target& t) const {
    require_body(t.body, "link");
    if (bodies_[t.body].fixed)
        fail(ErrorCode::InvalidArgument, "link '" + bodies_[t.body].name + "' is fixed; a target needs a moving body");
    require_finite(t.local_point, "local_point");
    require_finite(t.world_point, "world_target");
    if (t.has_orientation) checked_rotation(t.world_rotation, "target rotation");
}

void Mechanism::set_target(const Target& target) {
    ++state_epoch_;
    check_target(target);
    Target t = target;
    if (t.has_orientation) t.world_rotation.normalize();
    for (Target& existing : state_.targets) {
        if (existing.body == t.body) {
            // A moved goal keeps the rows (like a new drive target); other changes make new ones.
            const bool same_rows = existing.has_orientation == t.has_orientation && existing.local_point == t.local_point;
            existing = t;
            if (!same_rows) ++targets_version_;
            return;
        }
    }
    state_.targets.push_back(t);
    ++targets_version_;
}

void Mechanism::clear_target(int body) {
    ++state_epoch_;
    require_body(body, "link");
    const auto before = state_.targets.size();
    state_.targets.erase(std::remove_if(state_.targets.begin(), state_.targets.end(), [&](const Target& t) { return t.body == body; }),
                         state_.targets.end());
    if (state_.targets.size() != before) ++targets_version_;
}

void Mechanism::swap_targets(std::vector<Target>& targets) {
    ++state_epoch_;
    state_.targets.swap(targets);
    ++targets_version_;
}

}  // namespace kj
