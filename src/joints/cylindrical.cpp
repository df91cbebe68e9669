// Cylindrical: B's axis on A's line (axis alignment, anchor on the line); coordinates = the turn about
// the axis and the slide along it, each driven and limited on its own. The turn is the joint's value.
#include "rows.hpp"

#include <numbers>

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    rows::freeze_axes(spec, a, b, g);
    rows::freeze_axis_pair(a, b, g);
    g.offset_at_assembly = rows::slide_along(a.rotation * g.axis_a, g, a, b, 0.0);
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& out) {
    const rows::Anchor anchor_a = rows::anchor(a, g.anchor_a);
    const rows::Anchor anchor_b = rows::anchor(b, g.anchor_b);
    rows::axis_on_line(g, a, b, anchor_a, anchor_b, length_scale, out);
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    out[0] = rows::turn_about_axis(g, a, b);
    out[1] = rows::slide_along(a.rotation * g.axis_a, g, a, b, g.offset_at_assembly);
    return 2;
}

// The slide (coordinate 1); the turn is the value.
template <class Row>
void coordinate_row(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, int, Row& out) {
    rows::axis_slide_row(g, a, b, length_scale, out);
}

int motion_axes(const JointGeometry& g, const Frame& a, const Frame&, MotionAxis out[kMaxJointCoordinates]) {
    const Vec3 n = a.rotation * g.axis_a;
    out[0] = MotionAxis{true, n};
    out[1] = MotionAxis{false, n};
    return 2;
}

}  // namespace

extern const JointTypeOps kCylindricalOps{.name = "cylindrical",
                                          .structural_rows = 4,
                                          .coordinate_count = 2,
                                          .coordinate = {{"angle", Quantity::Angle, std::numbers::pi}, {"slide", Quantity::Length, 0.5}},
                                          .reads_axis_b = true,
                                          .freeze = freeze,
                                          .structure = structure<RowBlock>,
                                          .moving_structure = structure<MovingRowBlock>,
                                          .value_row = rows::turn_value_row<JointValueRow>,
                                          .moving_value_row = rows::turn_value_row<MovingValueRow>,
                                          .coordinates = coordinates,
                                          .motion_axes = motion_axes,
                                          .aligned_rotation = rows::axis_aligned_rotation,
                                          .scalar_coordinates = 2,
                                          .coordinate_row = coordinate_row<JointValueRow>,
                                          .moving_coordinate_row = coordinate_row<MovingValueRow>};

}  // namespace kj
