// Prismatic: axis alignment, no twist, B's anchor on A's line; value = slide along the axis.
#include "rows.hpp"

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    rows::freeze_axes(spec, a, b, g);
    rows::freeze_axis_pair(a, b, g);
    const rows::Anchor anchor_a = rows::anchor(a, g.anchor_a);
    const rows::Anchor anchor_b = rows::anchor(b, g.anchor_b);
    g.offset_at_assembly = (anchor_b.world - anchor_a.world).dot(a.rotation * g.axis_a);
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& out) {
    const Vec3 n = a.rotation * g.axis_a;
    const Vec3 u1 = a.rotation * g.perp_a1;
    const Vec3 u2 = a.rotation * g.perp_a2;
    const Vec3 w1 = b.rotation * g.perp_b1;
    const Vec3 w2 = b.rotation * g.perp_b2;
    rows::direction_dot(n, w1, length_scale, out);
    rows::direction_dot(n, w2, length_scale, out);
    rows::direction_dot(u1, w2, length_scale, out);  // twist about the axis
    const rows::Anchor anchor_a = rows::anchor(a, g.anchor_a);
    const rows::Anchor anchor_b = rows::anchor(b, g.anchor_b);
    rows::point_on_line(u1, anchor_a, anchor_b, length_scale, out);
    rows::point_on_line(u2, anchor_a, anchor_b, length_scale, out);
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    const Vec3 d = rows::anchor(b, g.anchor_b).world - rows::anchor(a, g.anchor_a).world;
    out[0] = d.dot(a.rotation * g.axis_a) - g.offset_at_assembly;
    return 1;
}

int motion_axes(const JointGeometry& g, const Frame& a, const Frame&, MotionAxis out[kMaxJointCoordinates]) {
    out[0] = MotionAxis{false, a.rotation * g.axis_a};
    return 1;
}

// No rotation is free: the moving body's frame follows the other's as it did at assembly.
Quat aligned_rotation(const JointGeometry& g, const Frame& a, const Frame& b, bool moving_is_b, const Quat&) {
    Mat3 frame_a, frame_b;
    frame_a << g.perp_a1, g.perp_a2, g.axis_a;
    frame_b << g.perp_b1, g.perp_b2, g.axis_b;
    const Mat3 target = moving_is_b ? Mat3(a.rotation * frame_a * frame_b.transpose()) : Mat3(b.rotation * frame_b * frame_a.transpose());
    return Quat(target).normalized();
}

}  // namespace

extern const JointTypeOps kPrismaticOps{.name = "prismatic",
                                        .structural_rows = 5,
                                        .coordinate_count = 1,
                                        .coordinate = {{"slide", Quantity::Length, 0.5}},
                                        .reads_axis_b = true,
                                        .freeze = freeze,
                                        .structure = structure<RowBlock>,
                                        .moving_structure = structure<MovingRowBlock>,
                                        .value_row = rows::axis_slide_row<JointValueRow>,
                                        .moving_value_row = rows::axis_slide_row<MovingValueRow>,
                                        .coordinates = coordinates,
                                        .motion_axes = motion_axes,
                                        .aligned_rotation = aligned_rotation,
                                        .scalar_coordinates = 1};

}  // namespace kj
