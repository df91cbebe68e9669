// Point-on-line: B's anchor stays on the line through A's anchor along A's axis, B turning freely
// about its anchor; coordinates = the slide along the line (the joint's value) and B's rotation
// since assembly as a rotation vector in A's frame.
#include "rows.hpp"

#include <numbers>

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    rows::freeze_axes(spec, a, b, g);
    g.offset_at_assembly = rows::slide_along(a.rotation * g.axis_a, g, a, b, 0.0);
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& out) {
    const rows::Anchor anchor_a = rows::anchor(a, g.anchor_a);
    const rows::Anchor anchor_b = rows::anchor(b, g.anchor_b);
    rows::point_on_line(a.rotation * g.perp_a1, anchor_a, anchor_b, length_scale, out);
    rows::point_on_line(a.rotation * g.perp_a2, anchor_a, anchor_b, length_scale, out);
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    out[0] = rows::slide_along(a.rotation * g.axis_a, g, a, b, g.offset_at_assembly);
    rows::rotation_since_assembly(g, a, b, out + 1);
    return 4;
}

int motion_axes(const JointGeometry& g, const Frame& a, const Frame&, MotionAxis out[kMaxJointCoordinates]) {
    out[0] = MotionAxis{false, a.rotation * g.axis_a};
    rows::free_turns_about_anchor_b(out + 1);
    return 4;
}

}  // namespace

extern const JointTypeOps kPointOnLineOps{.name = "point_on_line",
                                          .structural_rows = 2,
                                          .coordinate_count = 4,
                                          .coordinate = {{"slide", Quantity::Length, 0.5},
                                                         {"rotation_x", Quantity::Angle, 0.5 * std::numbers::pi},
                                                         {"rotation_y", Quantity::Angle, 0.5 * std::numbers::pi},
                                                         {"rotation_z", Quantity::Angle, 0.5 * std::numbers::pi}},
                                          .reads_axis_b = true,
                                          .freeze = freeze,
                                          .structure = structure<RowBlock>,
                                          .moving_structure = structure<MovingRowBlock>,
                                          .value_row = rows::axis_slide_row<JointValueRow>,
                                          .moving_value_row = rows::axis_slide_row<MovingValueRow>,
                                          .coordinates = coordinates,
                                          .motion_axes = motion_axes,
                                          .aligned_rotation = rows::free_rotation,
                                          .scalar_coordinates = 1};

}  // namespace kj
