// Distance: B's anchor at a fixed distance from A's (a massless rod with a ball at each end);
// coordinates = the rod's swing since assembly (two angles about A's perpendiculars to the rod as it
// was) and B's rotation since assembly. No scalar value: it takes no drive and no limits.
#include "rows.hpp"

#include <numbers>

namespace kj {
namespace {

// The rod's direction in the world (A's anchor to B's); where the anchors meet, the assembled one.
Vec3 rod_direction(const JointGeometry& g, const Frame& a, const Vec3& separation) {
    const double length = separation.norm();
    return length > 0.0 ? Vec3(separation / length) : Vec3(a.rotation * g.axis_a);
}

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    g.anchor_a = spec.anchor_a;
    g.anchor_b = spec.anchor_b;
    const Vec3 separation = rows::anchor(b, g.anchor_b).world - rows::anchor(a, g.anchor_a).world;
    g.distance = spec.distance > 0.0 ? spec.distance : separation.norm();
    g.axis_a = separation.norm() > 0.0 ? Vec3(a.rotation.transpose() * separation.normalized()) : Vec3::UnitZ();
    perpendicular_basis(g.axis_a, g.perp_a1, g.perp_a2);
    g.relative_at_assembly = Quat(a.rotation.transpose() * b.rotation).normalized();
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& moving) {
    RowBlock& out = moving;
    const rows::Anchor anchor_a = rows::anchor(a, g.anchor_a);
    const rows::Anchor anchor_b = rows::anchor(b, g.anchor_b);
    // Along the rod, the derivative of d . u for a fixed u is that of |d|: u turning with A adds u x d = 0.
    const Vec3 u = rod_direction(g, a, anchor_b.world - anchor_a.world);
    Eigen::Matrix<double, 1, 6> jac_a, jac_b;
    const int k = out.count;
    out.residual(k) = rows::separation_along(u, anchor_a, anchor_b, length_scale, jac_a, jac_b) - g.distance;
    out.jac_a.row(k) = jac_a;
    out.jac_b.row(k) = jac_b;
    if constexpr (kMovingRows<Rows>) {
        // |d|'' = u . d'' + (|d'|^2 - (u . d')^2) / |d|: the rate across the rod turns it.
        const Vec3 rate = rows::separation_rate(moving.motion, anchor_a, anchor_b);
        const double length = (anchor_b.world - anchor_a.world).norm();
        const double across_sq = rate.squaredNorm() - rate.dot(u) * rate.dot(u);
        moving.velocity_product(k) =
            u.dot(rows::separation_product(moving.motion, anchor_a, anchor_b)) + (length > 0.0 ? across_sq / length : 0.0);
    }
    out.count += 1;
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    const Vec3 separation = rows::anchor(b, g.anchor_b).world - rows::anchor(a, g.anchor_a).world;
    const Vec3 now_in_a = a.rotation.transpose() * rod_direction(g, a, separation);
    const Vec3 swing = quat_log(rows::aligning(g.axis_a, now_in_a));
    out[0] = swing.dot(g.perp_a1);
    out[1] = swing.dot(g.perp_a2);
    rows::rotation_since_assembly(g, a, b, out + 2);
    return 5;
}

// The rod swings about A's anchor (two axes across it), and B turns about its own anchor.
int motion_axes(const JointGeometry& g, const Frame& a, const Frame& b, MotionAxis out[kMaxJointCoordinates]) {
    const Vec3 u = rod_direction(g, a, rows::anchor(b, g.anchor_b).world - rows::anchor(a, g.anchor_a).world);
    Vec3 across_1, across_2;
    perpendicular_basis(u, across_1, across_2);
    out[0] = MotionAxis{true, across_1};
    out[1] = MotionAxis{true, across_2};
    rows::free_turns_about_anchor_b(out + 2);
    return 5;
}

Vec3 kept_gap(const JointGeometry& g, const Frame& a, const Frame&, const Vec3& gap) { return g.distance * rod_direction(g, a, gap); }

}  // namespace

extern const JointTypeOps kDistanceOps{.name = "distance",
                                       .structural_rows = 1,
                                       .coordinate_count = 5,
                                       .coordinate = {{"swing_1", Quantity::Angle, 0.5 * std::numbers::pi},
                                                      {"swing_2", Quantity::Angle, 0.5 * std::numbers::pi},
                                                      {"rotation_x", Quantity::Angle, 0.5 * std::numbers::pi},
                                                      {"rotation_y", Quantity::Angle, 0.5 * std::numbers::pi},
                                                      {"rotation_z", Quantity::Angle, 0.5 * std::numbers::pi}},
                                       .uses_axis_a = false,
                                       .freeze = freeze,
                                       .structure = structure<RowBlock>,
                                       .moving_structure = structure<MovingRowBlock>,
                                       .coordinates = coordinates,
                                       .motion_axes = motion_axes,
                                       .aligned_rotation = rows::free_rotation,
                                       .kept_gap = kept_gap,
                                       .scalar_coordinates = 0};

}  // namespace kj
