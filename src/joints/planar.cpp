// Planar: B's axis on A's (two rows) and B's anchor in A's plane through its anchor, normal to the
// axis; coordinates = the slides along A's two perpendiculars and the turn about the normal, which
// is the joint's value; each is driven and limited on its own.
#include "rows.hpp"

#include <numbers>

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    rows::freeze_axes(spec, a, b, g);
    rows::freeze_axis_pair(a, b, g);
    g.offset_at_assembly = rows::slide_along(a.rotation * g.perp_a1, g, a, b, 0.0);
    g.second_offset_at_assembly = rows::slide_along(a.rotation * g.perp_a2, g, a, b, 0.0);
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& out) {
    rows::axis_alignment(g, a, b, length_scale, out);
    rows::point_on_line(a.rotation * g.axis_a, rows::anchor(a, g.anchor_a), rows::anchor(b, g.anchor_b), length_scale, out);
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    out[0] = rows::slide_along(a.rotation * g.perp_a1, g, a, b, g.offset_at_assembly);
    out[1] = rows::slide_along(a.rotation * g.perp_a2, g, a, b, g.second_offset_at_assembly);
    out[2] = rows::turn_about_axis(g, a, b);
    return 3;
}

// x and y (coordinates 0 and 1); the turn is the value.
template <class Row>
void coordinate_row(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, int coordinate, Row& out) {
    if (coordinate == 0)
        rows::slide_row(a.rotation * g.perp_a1, g, a, b, g.offset_at_assembly, length_scale, out);
    else
        rows::slide_row(a.rotation * g.perp_a2, g, a, b, g.second_offset_at_assembly, length_scale, out);
}

double turn(const double c[kMaxJointCoordinates]) { return c[2]; }

int motion_axes(const JointGeometry& g, const Frame& a, const Frame&, MotionAxis out[kMaxJointCoordinates]) {
    out[0] = MotionAxis{false, a.rotation * g.perp_a1};
    out[1] = MotionAxis{false, a.rotation * g.perp_a2};
    out[2] = MotionAxis{true, a.rotation * g.axis_a};
    return 3;
}

}  // namespace

extern const JointTypeOps kPlanarOps{
    .name = "planar",
    .structural_rows = 3,
    .coordinate_count = 3,
    .coordinate = {{"x", Quantity::Length, 0.5}, {"y", Quantity::Length, 0.5}, {"angle", Quantity::Angle, std::numbers::pi}},
    .reads_axis_b = true,
    .freeze = freeze,
    .structure = structure<RowBlock>,
    .moving_structure = structure<MovingRowBlock>,
    .value_row = rows::turn_value_row<JointValueRow>,
    .moving_value_row = rows::turn_value_row<MovingValueRow>,
    .coordinates = coordinates,
    .primary_value = turn,
    .motion_axes = motion_axes,
    .aligned_rotation = rows::axis_aligned_rotation,
    .value_coordinate = 2,
    .scalar_coordinates = 3,
    .coordinate_row = coordinate_row<JointValueRow>,
    .moving_coordinate_row = coordinate_row<MovingValueRow>};

}  // namespace kj
