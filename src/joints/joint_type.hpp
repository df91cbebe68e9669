// A joint type is a constraint function: its residual rows and their Jacobian blocks.
// The solver sees joint types only through this table.
#pragma once

#include "joint_model.hpp"

#include <string>
#include <string_view>
#include <type_traits>

namespace kj {

constexpr int kMaxJointRows = 6;  // five structural rows plus one drive or limit row

// The velocities of a joint's two bodies (world frame: each origin's velocity in mm/s, the angular
// velocity in rad/s; zero for the world), for the rows' velocity-product terms.
struct RowMotion {
    Vec3 linear_a = Vec3::Zero();
    Vec3 angular_a = Vec3::Zero();
    Vec3 linear_b = Vec3::Zero();
    Vec3 angular_b = Vec3::Zero();
};

// Rows of one joint. Columns of each block are the body increment [dp (mm), L * dtheta (mm)],
// so that every row, angular rows scaled by the length scale L, is measured in mm.
struct RowBlock {
    int count = 0;
    unsigned angular = 0;  // bit k: structural row k measures an orientation error (L times a sine), not a distance
    Eigen::Matrix<double, kMaxJointRows, 1> residual;
    Eigen::Matrix<double, kMaxJointRows, 6> jac_a;
    Eigen::Matrix<double, kMaxJointRows, 6> jac_b;
};

struct JointValueRow {
    double value = 0.0;      // raw coordinate: rad (revolute, wrapped) or mm (prismatic)
    double row_scale = 1.0;  // mm per unit of value in the row below
    Eigen::Matrix<double, 1, 6> jac_a;
    Eigen::Matrix<double, 1, 6> jac_b;
};

// Rows that also take each row's velocity product (accelerations): the row's second time derivative
// as the bodies move with `motion` and no acceleration (J-dot times the velocities, mm/s^2). The
// joint types write their rows once, as templates on the rows' type: the solver's instance computes
// no product and tests for none, the accelerations' computes them beside the rows.
struct MovingRowBlock : RowBlock {
    explicit MovingRowBlock(const RowMotion& m) : motion(m) {}
    const RowMotion& motion;
    Eigen::Matrix<double, kMaxJointRows, 1> velocity_product;
};
// Its product is exact where the joint's structural rows hold and the bodies move as they allow.
struct MovingValueRow : JointValueRow {
    explicit MovingValueRow(const RowMotion& m) : motion(m) {}
    const RowMotion& motion;
    double velocity_product = 0.0;
};
template <class Rows>
constexpr bool kMovingRows = std::is_same_v<Rows, MovingRowBlock> || std::is_same_v<Rows, MovingValueRow>;

struct CoordinateInfo {
    const char* name = "";
    Quantity quantity = Quantity::Angle;
    // Assembly restarts draw the coordinate within +-reach of where it is (angles in rad, lengths
    // in length scales).
    double sample_reach = 0.0;
};

// One coordinate's instantaneous motion of B relative to A, in the world: a rotation about `axis`
// through A's anchor (or B's, about_anchor_b), advancing `pitch` mm along it per radian (a screw), or
// a translation along it.
struct MotionAxis {
    bool rotation = true;
    Vec3 axis = Vec3::UnitZ();
    double pitch = 0.0;
    bool about_anchor_b = false;
};

// The first coordinate: revolute, prismatic and universal joints report it as their value.
double first_coordinate(const double coordinates[kMaxJointCoordinates]);

// A joint type's rows and coordinates. Members with a default are what most types have.
struct JointTypeOps {
    const char* name;      // as the file formats and the kj command spell it
    int structural_rows;   // rows that hold the joint together (also its Grubler count)
    int coordinate_count;  // DOF the joint leaves free
    CoordinateInfo coordinate[kMaxJointCoordinates];
    bool uses_axis_a = true;
    const char* axis_b_role = nullptr;  // non-null: axis_b is required, and this names it in messages
    bool reads_axis_b = false;          // axis_b, when given, is B's reference axis (zero: as assembled)
    bool axes_perpendicular = false;    // the rows hold axis_a (on A) perpendicular to axis_b (on B)
    // Freeze the assembly references from the current world frames of A and B.
    void (*freeze)(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& out);
    // Append the structural rows (with their velocity products: moving_structure).
    void (*structure)(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, RowBlock& out);
    void (*moving_structure)(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, MovingRowBlock& out);
    // The scalar value and its Jacobian row (drivable types only).
    void (*value_row)(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, JointValueRow& out) = nullptr;
    void (*moving_value_row)(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, MovingValueRow& out) = nullptr;
    // The free coordinates for reporting (rad or mm), relative to the assembled pose; returns how many.
    int (*coordinates)(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]);
    // The primary value from the coordinates, before value_at_assembly and turn counting.
    double (*primary_value)(const double coordinates[kMaxJointCoordinates]) = first_coordinate;
    // The motion each coordinate gives B relative to A, at the current pose (assembly moves trees
    // of joints with these); returns coordinate_count.
    int (*motion_axes)(const JointGeometry& g, const Frame& a, const Frame& b, MotionAxis out[kMaxJointCoordinates]);
    // Spherical: the coordinates are one rotation vector, not three turns in sequence.
    bool rotation_vector_coordinates = false;
    // The rotation of the moving body (B when moving_is_b, else A) that makes the joint's axes hold
    // with the other body where it is, nearest to `moving_rotation`.
    Quat (*aligned_rotation)(const JointGeometry& g, const Frame& a, const Frame& b, bool moving_is_b, const Quat& moving_rotation);
    // The part of the anchors' separation `gap` (B's minus A's, world) that the joint holds as it is,
    // once the axes are aligned; null: the components along the translation axes (motion_axes).
    Vec3 (*kept_gap)(const JointGeometry& g, const Frame& a, const Frame& b, const Vec3& gap) = nullptr;
    // Which coordinate is the primary value (drivable types: the one one-coordinate calls act on).
    int value_coordinate = 0;
    // How many leading coordinates take drives and limits (cylindrical 2, planar 3, a type without a
    // drivable value 0, else 1).
    int scalar_coordinates;
    // A scalar coordinate's raw value (as `coordinates` gives it) and its Jacobian row; null for types
    // whose only scalar coordinate is the value (value_row gives it).
    void (*coordinate_row)(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, int coordinate,
                           JointValueRow& out) = nullptr;
    void (*moving_coordinate_row)(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, int coordinate,
                                  MovingValueRow& out) = nullptr;

    // Facts that follow from the fields above, never stated twice.
    bool drivable() const { return scalar_coordinates > 0; }                                // has a value that drives and limits act on
    Quantity value_quantity() const { return coordinate[value_coordinate].quantity; }       // of the primary value
    bool value_wraps() const { return drivable() && value_quantity() == Quantity::Angle; }  // kept continuous across turns
};

constexpr int kJointTypeCount = 10;

// In JointType order: a type's number is its index here.
extern const JointTypeOps* const kJointTypeTable[kJointTypeCount];

// Inline: the solver asks at every row of every iteration. A number outside the table (a caller's
// unchecked type) reads as revolute; add_joint refuses such types.
inline const JointTypeOps& joint_type_ops(JointType type) {
    const auto index = static_cast<unsigned>(type);
    return *kJointTypeTable[index < kJointTypeCount ? index : 0];
}
// The caller's units per core unit of a joint's primary value, and so of its drive and limits.
inline double value_unit(JointType type) { return caller_unit(joint_type_ops(type).value_quantity()); }
// The type a file names, or null.
const JointTypeOps* find_joint_type(std::string_view name, JointType* out_type);
// "revolute, prismatic, ... or distance" (only those with a drivable value when asked): for messages
// that list the types.
std::string joint_type_names(bool drivable_only = false);

// A slot's value from its raw coordinate: the value at assembly added, and angles kept continuous
// across turns near the last accepted value. Inline: the rows' evaluation calls it for every slot at
// every iteration.
inline double continuous_value(double offset, bool wraps, double last_value, double raw) {
    const double value = raw + offset;
    if (!wraps) return value;
    return last_value + wrap_angle(value - last_value);
}
inline double continuous_value(const CoordinateSlot& slot, double last_value, double raw) {
    return continuous_value(slot.offset, slot.wraps, last_value, raw);
}

// A scalar coordinate's row at the current frames: the value's (value_row) or another's (coordinate_row).
inline void scalar_coordinate_row(const JointTypeOps& ops, const JointGeometry& g, const Frame& a, const Frame& b, double length_scale,
                                  int coordinate, JointValueRow& out) {
    if (coordinate == ops.value_coordinate)
        ops.value_row(g, a, b, length_scale, out);
    else
        ops.coordinate_row(g, a, b, length_scale, coordinate, out);
}
inline void scalar_coordinate_row(const JointTypeOps& ops, const JointGeometry& g, const Frame& a, const Frame& b, double length_scale,
                                  int coordinate, MovingValueRow& out) {
    if (coordinate == ops.value_coordinate)
        ops.moving_value_row(g, a, b, length_scale, out);
    else
        ops.moving_coordinate_row(g, a, b, length_scale, coordinate, out);
}

// A drive or limit row after a joint's rows so far: row_scale times (value - goal) in mm, with the
// coordinate's Jacobians, or none when the row does not pull (a limit inside its range: the rows
// after the last are zero). Returns the row's index. The solver's and the assembly's rows alike.
inline int append_value_row(RowBlock& block, const JointValueRow& row, double value, double goal, bool pulls = true) {
    const int k = block.count++;
    block.residual(k) = row.row_scale * (value - goal);
    if (pulls) {
        block.jac_a.row(k) = row.jac_a;
        block.jac_b.row(k) = row.jac_b;
    }
    return k;
}

}  // namespace kj
