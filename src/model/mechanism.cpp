#include "mechanism.hpp"

#include "../joints/joint_type.hpp"
#include "error.hpp"
#include "input_checks.hpp"
#include "joint_values.hpp"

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

}  // namespace

int Mechanism::add_body(const std::string& name, const Pose& pose, bool fixed) {
    const TouchOnChange touch(state_);
    if (model_.bodies_.size() >= static_cast<size_t>(kMaxBodies)) {
        fail(ErrorCode::InvalidState, "the mechanism has " + std::to_string(kMaxBodies) + " bodies, the most one mechanism may have");
    }
    require_name(name, "the body's name");
    require_finite(pose.position, "body pose position");
    const Quat rotation = checked_rotation(pose.rotation, "body pose rotation");
    if (!name.empty() && model_.find_body(name) != kNotFound) fail(ErrorCode::DuplicateName, "a body named '" + name + "' already exists");
    model_.bodies_.push_back(Body{name, fixed, pose});
    state_.add_body(Pose{pose.position, rotation});
    if (!name.empty()) model_.body_names_.emplace(name, static_cast<int>(model_.bodies_.size()) - 1);
    ++model_.topology_version_;
    ++model_.rows_version_;  // new unknowns: the history of the rows before is none a later solve uses
    return static_cast<int>(model_.bodies_.size()) - 1;
}

int Mechanism::add_joint(const JointSpec& spec) {
    const TouchOnChange touch(state_);
    const int type = static_cast<int>(spec.type);
    if (type < 0 || type >= kJointTypeCount) {
        fail(ErrorCode::InvalidArgument, "joint type " + std::to_string(type) + " is not a known joint type");
    }
    if (model_.joints_.size() >= static_cast<size_t>(kMaxJoints)) {
        fail(ErrorCode::InvalidState, "the mechanism has " + std::to_string(kMaxJoints) + " joints, the most one mechanism may have");
    }
    require_name(spec.name, "the joint's name");
    model_.check_body_reference(spec.body_a, "body_a");
    model_.check_body_reference(spec.body_b, "body_b");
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
    check_type_parameters(spec, state_.frame(spec.body_a), state_.frame(spec.body_b));
    require_limits(spec.lower_limit, spec.upper_limit);
    if (spec.use_limits && !ops.drivable()) {
        fail(ErrorCode::InvalidArgument, "limits apply to " + joint_type_names(true) + " joints, not " + ops.name);
    }
    if (spec.use_limits && ops.scalar_coordinates > 1) {
        fail(ErrorCode::InvalidArgument,
             std::string("a ") + ops.name +
                 " joint's limits are set per coordinate (kj_joint_set_coordinate_limits), not in its definition");
    }
    if (!spec.name.empty() && model_.find_joint(spec.name) != kNotFound)
        fail(ErrorCode::DuplicateName, "a joint named '" + spec.name + "' already exists");

    Joint joint;
    joint.spec = spec;
    ops.freeze(unit_spec, state_.frame(spec.body_a), state_.frame(spec.body_b), joint.geometry);
    const double unit = value_unit(spec.type);
    joint.geometry.value_at_assembly = spec.value_at_assembly / unit;
    const int index = static_cast<int>(model_.joints_.size());
    // The value's slot goes in at the joint's index, before the other coordinates' slots, which move up one.
    CoordinateSlot value_slot = make_slot(index, ops, ops.value_coordinate);
    value_slot.offset = joint.geometry.value_at_assembly;
    value_slot.use_limits = spec.use_limits;
    value_slot.lower_as_given = spec.lower_limit;
    value_slot.upper_as_given = spec.upper_limit;
    value_slot.lower = spec.lower_limit / unit;
    value_slot.upper = spec.upper_limit / unit;
    model_.slots_.insert(model_.slots_.begin() + index, value_slot);
    JointState state;
    state.value = joint.geometry.value_at_assembly;
    state_.insert_slot(static_cast<size_t>(index), state);
    joint.first_other_slot = static_cast<int>(model_.slots_.size()) - (index + 1);
    joint.value_wraps = ops.value_wraps();
    joint.value_is_angle = ops.value_quantity() == Quantity::Angle;
    for (int c = 0; c < ops.scalar_coordinates; ++c) {
        if (c == ops.value_coordinate) continue;
        model_.slots_.push_back(make_slot(index, ops, c));
        state_.insert_slot(model_.slots_.size() - 1, JointState{});
        ++joint.other_slot_count;
    }
    model_.joints_.push_back(joint);
    model_.joint_coupling_counts_.push_back(0);
    if (!spec.name.empty()) model_.joint_names_.emplace(spec.name, index);
    ++model_.topology_version_;
    ++model_.rows_version_;
    return index;
}

void Mechanism::set_drive(int slot, double value) {
    model_.check_drive(slot, value);
    if (!state_.joint_states()[slot].driven) state_.note_drives_changed();
    JointState& state = state_.mutable_joint_states()[slot];
    state.driven = true;
    state.limit_active = false;
    state.drive_request = value / caller_unit(model_.slots_[slot].quantity);
    state.drive_request_as_given = value;
}

void Mechanism::clear_drive(int slot) {
    if (state_.joint_states()[slot].driven) state_.note_drives_changed();
    JointState& state = state_.mutable_joint_states()[slot];
    state.driven = false;
    state.drive_clamped = false;
}

void Mechanism::set_limits(int slot, bool enabled, double lower, double upper) {
    const TouchOnChange touch(state_);
    CoordinateSlot& s = model_.slots_[slot];
    Joint& j = model_.joints_[s.joint];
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
    state_.mutable_joint_states()[slot].limit_active = false;
    ++model_.rows_version_;
}

void Mechanism::set_body_pose(int body, const Pose& pose) {
    const TouchOnChange touch(state_);
    model_.require_body(body, "body");
    require_finite(pose.position, "pose position");
    const Pose target{pose.position, checked_rotation(pose.rotation, "pose rotation")};
    std::vector<Pose>& poses = state_.mutable_poses();
    if (model_.bodies_[body].fixed) {
        // Moving the fixed frame carries every moving body with it, so the warm start stays assembled.
        const Pose from = poses[body];
        const Quat delta_rotation = target.rotation * from.rotation.conjugate();
        for (size_t other = 0; other < model_.bodies_.size(); ++other) {
            if (model_.bodies_[other].fixed) continue;
            poses[other].position = target.position + delta_rotation * (poses[other].position - from.position);
            poses[other].rotation = (delta_rotation * poses[other].rotation).normalized();
        }
    }
    poses[body] = target;
    std::vector<JointState>& joints = state_.mutable_joint_states();
    for (size_t slot = 0; slot < model_.slots_.size(); ++slot) {
        if (model_.slots_[slot].drivable) joints[slot].value = slot_value(model_, state_, static_cast<int>(slot));
    }
}

void Mechanism::set_body_fixed(int body, bool fixed) {
    const TouchOnChange touch(state_);
    model_.require_body(body, "body");
    if (model_.bodies_[body].fixed == fixed) return;
    // A target's rows live on a moving body's block: a pinned body would have none to write.
    if (fixed && std::any_of(state_.targets().begin(), state_.targets().end(), [&](const Target& t) { return t.body == body; })) {
        fail(ErrorCode::InvalidState, "body '" + model_.bodies_[body].name + "' (" + std::to_string(body) +
                                          ") has a target; clear the target before fixing the body");
    }
    model_.bodies_[body].fixed = fixed;
    ++model_.topology_version_;  // the moving bodies, and so the pattern, change
    ++model_.rows_version_;
}

void Mechanism::set_settings(const SolverSettings& s) {
    const TouchOnChange touch(state_);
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
    const bool workspace_changed =
        s.linear_backend != model_.settings_.linear_backend || s.length_scale_mm != model_.settings_.length_scale_mm;
    model_.settings_ = s;
    if (workspace_changed) ++model_.topology_version_;
    ++model_.rows_version_;
}

void Mechanism::set_target(const Target& target) {
    model_.check_target(target);
    Target t = target;
    if (t.has_orientation) t.world_rotation.normalize();
    const std::vector<Target>& targets = state_.targets();
    for (size_t k = 0; k < targets.size(); ++k) {
        if (targets[k].body == t.body) {
            // A moved goal keeps the rows (like a new drive target); other changes make new ones.
            const bool same_rows = targets[k].has_orientation == t.has_orientation && targets[k].local_point == t.local_point;
            state_.mutable_targets(!same_rows)[k] = t;
            return;
        }
    }
    state_.mutable_targets(true).push_back(t);
}

void Mechanism::clear_target(int body) {
    model_.require_body(body, "link");
    const auto aims_at_body = [&](const Target& t) { return t.body == body; };
    if (std::none_of(state_.targets().begin(), state_.targets().end(), aims_at_body)) return;
    std::vector<Target>& targets = state_.mutable_targets(true);
    targets.erase(std::remove_if(targets.begin(), targets.end(), aims_at_body), targets.end());
}

}  // namespace kj
