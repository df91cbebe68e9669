// Revolute: point coincidence and two axis-alignment rows; value = rotation of B about the axis.
#include "rows.hpp"

#include <numbers>

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    rows::freeze_axes(spec, a, b, g);
    rows::freeze_axis_pair(a, b, g);
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& out) {
    rows::point_coincidence(rows::anchor(a, g.anchor_a), rows::anchor(b, g.anchor_b), length_scale, out);
    rows::axis_alignment(g, a, b, length_scale, out);
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    out[0] = rows::turn_about_axis(g, a, b);
    return 1;
}

int motion_axes(const JointGeometry& g, const Frame& a, const Frame&, MotionAxis out[kMaxJointCoordinates]) {
    out[0] = MotionAxis{true, a.rotation * g.axis_a};
    return 1;
}

}  // namespace

extern const JointTypeOps kRevoluteOps{.name = "revolute",
                                       .structural_rows = 5,
                                       .coordinate_count = 1,
                                       .coordinate = {{"angle", Quantity::Angle, std::numbers::pi}},
                                       .reads_axis_b = true,
                                       .freeze = freeze,
                                       .structure = structure<RowBlock>,
                                       .moving_structure = structure<MovingRowBlock>,
                                       .value_row = rows::turn_value_row<JointValueRow>,
                                       .moving_value_row = rows::turn_value_row<MovingValueRow>,
                                       .coordinates = coordinates,
                                       .motion_axes = motion_axes,
                                       .aligned_rotation = rows::axis_aligned_rotation,
                                       .scalar_coordinates = 1};

}  // namespace kj
