// What a joint is: the user's description, the references frozen at assembly, and its drive/limit state.
#pragma once

#include "../math/math.hpp"
#include "../math/units.hpp"

#include <algorithm>
#include <string>

namespace kj {

enum class JointType : int {
    Revolute = 0,
    Prismatic = 1,
    Spherical = 2,
    Universal = 3,
    Cylindrical = 4,
    Planar = 5,
    Screw = 6,
    PointOnLine = 7,
    PointInPlane = 8,
    Distance = 9
};

constexpr int kGround = -1;              // body index of the world frame
constexpr int kMaxJointCoordinates = 6;  // a joint's free coordinates: five for point-in-plane and distance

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
    double lead = 0.0;               // screw: mm of slide per turn, signed (positive: right-handed)
    double distance = 0.0;           // distance: the rod's length in mm; 0 takes it from the assembled pose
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
    double offset_at_assembly =
        0.0;  // prismatic, cylindrical, screw, point-on-line: anchor separation along the axis at assembly; planar: along perp_a1
    double second_offset_at_assembly = 0.0;  // planar: anchor separation along perp_a2 at assembly
    double lead_per_radian = 0.0;            // screw: mm of slide per radian of turn
    double distance = 0.0;                   // distance: the rod's length (mm)
    double value_at_assembly = 0.0;          // the spec's, in core units (rad or mm)
};

// A joint's drivable, limitable scalar coordinate (docs/joints.md): every joint's value, and the other
// coordinates of a cylindrical (its slide) or planar joint (its x and y). The mechanism lists them as
// slots: slot j is joint j's value, the others follow the joints' (Model::coordinate_slots).
constexpr int kMaxScalarCoordinates = 3;  // planar: x, y and the angle

struct CoordinateSlot {
    int joint = 0;
    int coordinate = 0;     // in the joint's coordinates (kj_joint_state.coordinates' order)
    bool drivable = false;  // false: the value slot of a joint without a value (spherical, ...)
    bool wraps = false;     // an angle kept continuous across turns
    Quantity quantity = Quantity::Angle;
    double offset = 0.0;  // core units: the value at assembly (the value slot's), else 0
    bool use_limits = false;
    double lower = 0.0;  // core units (rad or mm), converted once when set
    double upper = 0.0;
    double lower_as_given = 0.0;  // caller units (deg or mm)
    double upper_as_given = 0.0;
};

// The live state of one coordinate slot.
struct JointState {
    bool driven = false;
    double drive_request = 0.0;           // what the caller asked for, in core units (rad or mm)
    double drive_request_as_given = 0.0;  // the same in the caller's unit (deg or mm), as given
    double drive_target = 0.0;            // the request clamped into the limits
    bool drive_clamped = false;
    bool limit_active = false;  // a passive joint held at limit_bound
    double limit_bound = 0.0;
    double value = 0.0;  // the coordinate, continuous across turns for angles
};

// A joint of the model: what the caller gave and what was frozen from it. Its live state is the
// State (State::joint_states, per coordinate slot).
struct Joint {
    JointSpec spec;
    JointGeometry geometry;
    // Its coordinates other than the value: the slots from joint count + first_other_slot on (counted
    // after the joints' value slots, so that adding a joint moves no index).
    int first_other_slot = 0;
    int other_slot_count = 0;
    // The type's facts about its value, read from the joint table once (the rows read them at every
    // evaluation, beside the fields above).
    bool value_wraps = false;
    bool value_is_angle = false;
};

// A value (core units) held within the slot's limits; unchanged while it has none.
inline double clamped_into_limits(const CoordinateSlot& slot, double value) {
    return slot.use_limits ? std::clamp(value, slot.lower, slot.upper) : value;
}

inline bool within_limits(const CoordinateSlot& slot, double value, double slack) {
    return !slot.use_limits || (value >= slot.lower - slack && value <= slot.upper + slack);
}

}  // namespace kj
