#include "mechanism.hpp"

#include "../joints/joint_type.hpp"
#include "error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kj {

namespace {

[[noreturn]] void fail(ErrorCode code, const std::string& message) { throw Error(code, message); }

void require_value(double x, const std::string& what) {
    if (!std::isfinite(x)) fail(ErrorCode::InvalidArgument, what + " is not finite");
    if (std::abs(x) > kMaxMagnitude) {
        fail(ErrorCode::InvalidArgument,
             what + " = " + std::to_string(x) + " is beyond the accepted range of +-1e+09 (mm, or deg for an angle)");
    }
}

// Positions, anchors and points: finite and within +-kMaxMagnitude, so that no norm or product overflows.
void require_finite(const Vec3& v, const std::string& what) {
    if (!all_finite(v)) fail(ErrorCode::InvalidArgument, what + " has a non-finite component");
    if (v.cwiseAbs().maxCoeff() > kMaxMagnitude) {
        fail(ErrorCode::InvalidArgument, what + " has a component beyond the accepted range of +-1e+09 mm");
    }
}

// Directions and quaternions may have any finite length: scaling by the largest component first
// keeps their norm from overflowing (1e200) or underflowing.
template <typename Vector>
Vector unit_or_fail(const Vector& v, const std::string& what, const char* zero_message) {
    if (!v.allFinite()) fail(ErrorCode::InvalidArgument, what + " has a non-finite component");
    const double largest = v.cwiseAbs().maxCoeff();
    const Vector scaled = largest > 0.0 ? Vector(v / largest) : v;
    if (largest == 0.0 || scaled.norm() * largest < 1e-300) fail(ErrorCode::InvalidArgument, what + zero_message);
    return scaled.normalized();
}

Vec3 checked_direction(const Vec3& v, const std::string& what) {
    return unit_or_fail(v, what, " is a zero vector; it must give a direction");
}

Quat checked_rotation(const Quat& q, const std::string& what) {
    return Quat(unit_or_fail(Eigen::Vector4d(q.coeffs()), what, " is a zero quaternion"));
}

// Names are saved to JSON and handed to engines as UTF-8: well-formed sequences only (no overlong
// forms, no surrogates, nothing above U+10FFFF).
bool is_utf8(const std::string& text) {
    const auto* p = reinterpret_cast<const unsigned char*>(text.data());
    const auto* end = p + text.size();
    while (p < end) {
        const unsigned char c = *p;
        int length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
        if (length == 0 || end - p < length) return false;
        uint32_t code = length == 1 ? c : c & (0x7F >> length);
        for (int k = 1; k < length; ++k) {
            if ((p[k] & 0xC0) != 0x80) return false;
            code = (code << 6) | (p[k] & 0x3F);
        }
        static constexpr uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        p += length;
    }
    return true;
}

void require_name(const std::string& name, const char* what) {
    if (name.size() > kMaxNameBytes) {
        fail(ErrorCode::InvalidArgument, std::string(what) + " is " + std::to_string(name.size()) + " bytes long, beyond the limit of " +
                                             std::to_string(kMaxNameBytes));
    }
    if (!is_utf8(name)) fail(ErrorCode::InvalidArgument, std::string(what) + " is not valid UTF-8");
}

void require_limits(double lower, double upper) {
    require_value(lower, "lower_limit");
    require_value(upper, "upper_limit");
    if (lower > upper) fail(ErrorCode::InvalidArgument, "lower_limit is above upper_limit");
}

}  // namespace

int Mechanism::add_body(const std::string& name, const Pose& pose, bool fixed) {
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
    require_limits(spec.lower_limit, spec.upper_limit);
    if (spec.use_limits && !ops.drivable) {
        fail(ErrorCode::InvalidArgument, std::string("limits apply to revolute and prismatic joints, not ") + ops.name);
    }
    if (!spec.name.empty() && find_joint(spec.name) != kNotFound)
        fail(ErrorCode::DuplicateName, "a joint named '" + spec.name + "' already exists");

    Joint joint;
    joint.spec = spec;
    ops.freeze(unit_spec, frame(spec.body_a), frame(spec.body_b), joint.geometry);
    const double unit = value_unit(spec.type);
    joint.geometry.value_at_assembly = spec.value_at_assembly / unit;
    joint.limits = JointLimits{spec.lower_limit / unit, spec.upper_limit / unit};
    JointState state;
    state.value = joint.geometry.value_at_assembly;
    joints_.push_back(joint);
    state_.joints.push_back(state);
    if (!spec.name.empty()) joint_names_.emplace(spec.name, static_cast<int>(joints_.size()) - 1);
    ++topology_version_;
    ++rows_version_;
    return static_cast<int>(joints_.size()) - 1;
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

void Mechanism::check_drive(int joint, double value) const {
    require_joint(joint);
    require_value(value, "the drive value");
    const Joint& j = joints_[joint];
    if (!joint_type_ops(j.spec.type).drivable) {
        fail(ErrorCode::InvalidState, std::string("joint '") + j.spec.name + "' is " + joint_type_ops(j.spec.type).name +
                                          "; only revolute and prismatic joints take a drive");
    }
}

void Mechanism::set_drive(int joint, double value) {
    check_drive(joint, value);
    JointState& state = state_.joints[joint];
    if (!state.driven) ++rows_version_;
    state.driven = true;
    state.limit_active = false;
    state.drive_request = value / value_unit(joints_[joint].spec.type);
    state.drive_request_as_given = value;
}

void Mechanism::clear_drive(int joint) {
    require_joint(joint);
    JointState& state = state_.joints[joint];
    if (state.driven) ++rows_version_;
    state.driven = false;
    state.drive_clamped = false;
}

void Mechanism::set_limits(int joint, bool enabled, double lower, double upper) {
    require_joint(joint);
    Joint& j = joints_[joint];
    require_limits(lower, upper);  // kept even when not in use, so checked even then
    if (enabled && !joint_type_ops(j.spec.type).drivable)
        fail(ErrorCode::InvalidState, "limits apply to revolute and prismatic joints only");
    j.spec.use_limits = enabled;
    j.spec.lower_limit = lower;
    j.spec.upper_limit = upper;
    const double unit = value_unit(j.spec.type);
    j.limits = JointLimits{lower / unit, upper / unit};
    state_.joints[joint].limit_active = false;
    ++rows_version_;
}

void Mechanism::set_body_pose(int body, const Pose& pose) {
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
    for (size_t j = 0; j < joints_.size(); ++j) {
        if (joint_type_ops(joints_[j].spec.type).drivable) state_.joints[j].value = joint_value(static_cast<int>(j));
    }
}

void Mechanism::set_body_fixed(int body, bool fixed) {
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

int Mechanism::joint_coordinates(int joint, double out[3]) const {
    require_joint(joint);
    const Joint& j = joints_[joint];
    const int count = joint_type_ops(j.spec.type).coordinates(j.geometry, frame(j.spec.body_a), frame(j.spec.body_b), out);
    if (joint_type_ops(j.spec.type).drivable) out[0] = joint_value(joint);
    return count;
}

double Mechanism::joint_value(int joint) const {
    require_joint(joint);
    const Joint& j = joints_[joint];
    double c[3] = {0.0, 0.0, 0.0};
    const JointTypeOps& ops = joint_type_ops(j.spec.type);
    ops.coordinates(j.geometry, frame(j.spec.body_a), frame(j.spec.body_b), c);
    const double raw = ops.primary_value(c);
    return ops.drivable ? continuous_value(j, state_.joints[joint].value, raw) : raw;
}

void Mechanism::restore_state(const State& saved) {
    if (saved.poses.size() != bodies_.size() || saved.joints.size() != joints_.size()) {
        fail(ErrorCode::InvalidState, "a saved state of another topology (" + std::to_string(saved.poses.size()) + " bodies, " +
                                          std::to_string(saved.joints.size()) + " joints) cannot be restored");
    }
    const auto same_rows = [](const Target& a, const Target& b) {
        return a.body == b.body && a.has_orientation == b.has_orientation && a.local_point == b.local_point;
    };
    const bool targets_changed = saved.targets.size() != state_.targets.size() ||
                                 !std::equal(saved.targets.begin(), saved.targets.end(), state_.targets.begin(), same_rows);
    bool drives_changed = false;
    for (size_t j = 0; j < joints_.size(); ++j) drives_changed = drives_changed || saved.joints[j].driven != state_.joints[j].driven;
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
    require_body(body, "link");
    const auto before = state_.targets.size();
    state_.targets.erase(std::remove_if(state_.targets.begin(), state_.targets.end(), [&](const Target& t) { return t.body == body; }),
                         state_.targets.end());
    if (state_.targets.size() != before) ++targets_version_;
}

void Mechanism::swap_targets(std::vector<Target>& targets) {
    state_.targets.swap(targets);
    ++targets_version_;
}

}  // namespace kj
