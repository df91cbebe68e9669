// Universal: point coincidence and the cross row keeping axis A (on A) perpendicular to axis B (on B).
#include "rows.hpp"

#include <numbers>

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    g.anchor_a = spec.anchor_a;
    g.anchor_b = spec.anchor_b;
    g.axis_a = spec.axis_a.normalized();
    g.axis_b = spec.axis_b.normalized();
    g.primary_ref_b = b.rotation.transpose() * (a.rotation * g.axis_a);
    g.secondary_ref_a = a.rotation.transpose() * (b.rotation * g.axis_b);
    g.relative_at_assembly = Quat(a.rotation.transpose() * b.rotation).normalized();
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& out) {
    rows::point_coincidence(rows::anchor(a, g.anchor_a), rows::anchor(b, g.anchor_b), length_scale, out);
    rows::direction_dot(a.rotation * g.axis_a, b.rotation * g.axis_b, length_scale, out);
}

// First angle: B's secondary axis turned about axis A; second: B turned about its secondary axis.
int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    const Vec3 n = a.rotation * g.axis_a;
    const Vec3 m = b.rotation * g.axis_b;
    out[0] = rows::angle_about(n, a.rotation * g.secondary_ref_a, m);
    out[1] = rows::angle_about(m, n, b.rotation * g.primary_ref_b);
    return 2;
}

int motion_axes(const JointGeometry& g, const Frame& a, const Frame& b, MotionAxis out[kMaxJointCoordinates]) {
    out[0] = MotionAxis{true, a.rotation * g.axis_a};
    out[1] = MotionAxis{true, b.rotation * g.axis_b};
    return 2;
}

// The moving body's axis turns into the plane perpendicular to the other's axis, the least turn.
Quat aligned_rotation(const JointGeometry& g, const Frame& a, const Frame& b, bool moving_is_b, const Quat& moving_rotation) {
    const Vec3 na = a.rotation * g.axis_a;
    const Vec3 nb = b.rotation * g.axis_b;
    const Vec3 moving = moving_is_b ? nb : na;
    const Vec3 held = moving_is_b ? na : nb;
    Vec3 wanted = moving - moving.dot(held) * held;
    if (wanted.norm() < 1e-9) {
        Vec3 u1, u2;
        perpendicular_basis(held, u1, u2);
        wanted = u1;
    }
    return (rows::aligning(moving, wanted.normalized()) * moving_rotation).normalized();
}

}  // namespace

extern const JointTypeOps kUniversalOps{
    .name = "universal",
    .structural_rows = 4,
    .coordinate_count = 2,
    .coordinate = {{"angle_a", Quantity::Angle, std::numbers::pi}, {"angle_b", Quantity::Angle, std::numbers::pi}},
    .axis_b_role = "axis_b (the universal joint's secondary axis)",
    .axes_perpendicular = true,
    .freeze = freeze,
    .structure = structure<RowBlock>,
    .moving_structure = structure<MovingRowBlock>,
    .coordinates = coordinates,
    .motion_axes = motion_axes,
    .aligned_rotation = aligned_rotation,
    .scalar_coordinates = 0};

}  // namespace kj
