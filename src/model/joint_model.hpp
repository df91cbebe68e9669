// What a joint is: the user's description, the references frozen at assembly, and its drive/limit state.
#pragma once

#include "math.hpp"
#include "units.hpp"

#include <algorithm>
#include <string>

namespace kj {

enum class JointType : int { Revolute = 0, Prismatic = 1, Spherical = 2, Universal = 3 };

constexpr int kGround = -1;  // body index of the world frame

// The caller's description of a joint, as given: lengths in mm, the limits and the value at
// assembly in the primary value's caller unit (degrees for an angle, mm for a length).
struct JointSpec {
    std::string name;
    JointType type = JointType::Revolute;
    int body_a = kGround;
    int body_b = kGround;
    Vec3 anchor_a = Vec3::Zero();  // in A's local frame
    Vec3 anchor_b = Vec3::Zero();  // in B's local frame
    Vec3 axis_a = Vec3::UnitZ();   // in A's local frame
    Vec3 axis_b = Vec3::Zero();    // in B's local frame; zero = take it from the assembled pose
    bool use_limits = false;
    double lower_limit = 0.0;
    double upper_limit = 0.0;
    double value_at_assembly = 0.0;  // the joint value the assembled pose stands for
};

// References frozen from the body poses when the joint was added; all in body-local frames.
struct JointGeometry {
    Vec3 anchor_a = Vec3::Zero();
    Vec3 anchor_b = Vec3::Zero();
    Vec3 axis_a = Vec3::UnitZ();   // unit
    Vec3 perp_a1 = Vec3::UnitX();  // unit, perpendicular to axis_a
    Vec3 perp_a2 = Vec3::UnitY();  // axis_a x perp_a1
    Vec3 axis_b = Vec3::UnitZ();   // revolute/prismatic: the axis as B carries it; universal: the secondary axis
    Vec3 perp_b1 = Vec3::UnitX();  // B's copies of perp_a1/perp_a2 at assembly, perpendicular to axis_b
    Vec3 perp_b2 = Vec3::UnitY();
    Vec3 primary_ref_b = Vec3::UnitZ();            // universal: axis_a as B saw it at assembly
    Vec3 secondary_ref_a = Vec3::UnitX();          // universal: axis_b as A saw it at assembly
    Quat relative_at_assembly = Quat::Identity();  // R_A^T R_B at assembly
    double offset_at_assembly = 0.0;               // prismatic: anchor separation along the axis at assembly
    double value_at_assembly = 0.0;                // the spec's, in core units (rad or mm)
};

// The spec's limits in core units (rad or mm), converted once when they are set; they apply while
// spec.use_limits is set.
struct JointLimits {
    double lower = 0.0;
    double upper = 0.0;
};

struct JointState {
    bool driven = false;
    double drive_request = 0.0;           // what the caller asked for, in core units (rad or mm)
    double drive_request_as_given = 0.0;  // the same in the caller's unit (deg or mm), as given
    double drive_target = 0.0;            // the request clamped into the limits
    bool drive_clamped = false;
    bool limit_active = false;  // a passive joint held at limit_bound
    double limit_bound = 0.0;
    double value = 0.0;  // primary coordinate, continuous across turns for revolutes
};

// A joint of the model: what the caller gave and what was frozen from it. Its live state is the
// mechanism's State (Mechanism::joint_states).
struct Joint {
    JointSpec spec;
    JointGeometry geometry;
    JointLimits limits;
};

// A value (core units) held within the joint's limits; unchanged while it has none.
inline double clamped_into_limits(const Joint& joint, double value) {
    return joint.spec.use_limits ? std::clamp(value, joint.limits.lower, joint.limits.upper) : value;
}

inline bool within_limits(const Joint& joint, double value, double slack) {
    return !joint.spec.use_limits || (value >= joint.limits.lower - slack && value <= joint.limits.upper + slack);
}

}  // namespace kj
