// Revolute: point coincidence and two axis-alignment rows; value = rotation of B about the axis.
#include "rows.hpp"

#include <numbers>

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    rows::freeze_axes(spec, a, b, g);
    rows::freeze_axis_pair(a, b, g);
}

void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, RowBlock& out) {
    rows::point_coincidence(rows::anchor(a, g.anchor_a), rows::anchor(b, g.anchor_b), length_scale, out);
    const Vec3 n = a.rotation * g.axis_a;
    rows::direction_dot(n, b.rotation * g.perp_b1, length_scale, out);
    rows::direction_dot(n, b.rotation * g.perp_b2, length_scale, out);
}

void value_row(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, JointValueRow& out) {
    const Vec3 n = a.rotation * g.axis_a;
    out.value = rows::angle_about(n, a.rotation * g.perp_a1, b.rotation * g.perp_b1);
    out.row_scale = length_scale;
    // Exact while the axes are aligned, which the structural rows keep.
    out.jac_a << 0.0, 0.0, 0.0, -n.transpose();
    out.jac_b << 0.0, 0.0, 0.0, n.transpose();
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[3]) {
    out[0] = rows::angle_about(a.rotation * g.axis_a, a.rotation * g.perp_a1, b.rotation * g.perp_b1);
    return 1;
}

int motion_axes(const JointGeometry& g, const Frame& a, const Frame&, MotionAxis out[3]) {
    out[0] = MotionAxis{true, a.rotation * g.axis_a};
    return 1;
}

// The moving body turns so that B's axis lies on A's.
Quat aligned_rotation(const JointGeometry& g, const Frame& a, const Frame& b, bool moving_is_b, const Quat& moving_rotation) {
    const Vec3 na = a.rotation * g.axis_a;
    const Vec3 nb = b.rotation * g.axis_b;
    return ((moving_is_b ? rows::aligning(nb, na) : rows::aligning(na, nb)) * moving_rotation).normalized();
}

}  // namespace

extern const JointTypeOps kRevoluteOps{.name = "revolute",
                                       .structural_rows = 5,
                                       .coordinate_count = 1,
                                       .drivable = true,
                                       .coordinate = {{"angle", Quantity::Angle, std::numbers::pi}},
                                       .value_quantity = Quantity::Angle,
                                       .value_wraps = true,
                                       .uses_axis_a = true,
                                       .axis_b_role = nullptr,
                                       .axes_perpendicular = false,
                                       .freeze = freeze,
                                       .structure = structure,
                                       .value_row = value_row,
                                       .coordinates = coordinates,
                                       .primary_value = first_coordinate,
                                       .motion_axes = motion_axes,
                                       .rotation_vector_coordinates = false,
                                       .aligned_rotation = aligned_rotation};

}  // namespace kj
