// Point-in-plane: B's anchor stays in the plane through A's anchor normal to A's axis, B turning
// freely; coordinates = the slides along A's two perpendiculars and B's rotation since assembly.
// No scalar value: it takes no drive and no limits.
#include "rows.hpp"

#include <numbers>

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    rows::freeze_axes(spec, a, b, g);
    g.offset_at_assembly = rows::slide_along(a.rotation * g.perp_a1, g, a, b, 0.0);
    g.second_offset_at_assembly = rows::slide_along(a.rotation * g.perp_a2, g, a, b, 0.0);
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& out) {
    rows::point_on_line(a.rotation * g.axis_a, rows::anchor(a, g.anchor_a), rows::anchor(b, g.anchor_b), length_scale, out);
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    out[0] = rows::slide_along(a.rotation * g.perp_a1, g, a, b, g.offset_at_assembly);
    out[1] = rows::slide_along(a.rotation * g.perp_a2, g, a, b, g.second_offset_at_assembly);
    rows::rotation_since_assembly(g, a, b, out + 2);
    return 5;
}

int motion_axes(const JointGeometry& g, const Frame& a, const Frame&, MotionAxis out[kMaxJointCoordinates]) {
    out[0] = MotionAxis{false, a.rotation * g.perp_a1};
    out[1] = MotionAxis{false, a.rotation * g.perp_a2};
    rows::free_turns_about_anchor_b(out + 2);
    return 5;
}

}  // namespace

extern const JointTypeOps kPointInPlaneOps{.name = "point_in_plane",
                                           .structural_rows = 1,
                                           .coordinate_count = 5,
                                           .coordinate = {{"x", Quantity::Length, 0.5},
                                                          {"y", Quantity::Length, 0.5},
                                                          {"rotation_x", Quantity::Angle, 0.5 * std::numbers::pi},
                                                          {"rotation_y", Quantity::Angle, 0.5 * std::numbers::pi},
                                                          {"rotation_z", Quantity::Angle, 0.5 * std::numbers::pi}},
                                           .reads_axis_b = true,
                                           .freeze = freeze,
                                           .structure = structure<RowBlock>,
                                           .moving_structure = structure<MovingRowBlock>,
                                           .coordinates = coordinates,
                                           .motion_axes = motion_axes,
                                           .aligned_rotation = rows::free_rotation,
                                           .scalar_coordinates = 0};

}  // namespace kj
