// Screw (helical): a cylindrical joint whose slide follows its turn, `lead` mm per turn. The helix
// row measures the slide's miss from the nearest turn of the thread, so it needs no turn count: the
// thread's poses are exactly the poses where some whole number of turns makes the row zero.
#include "rows.hpp"

#include <cmath>
#include <numbers>

namespace kj {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    rows::freeze_axes(spec, a, b, g);
    rows::freeze_axis_pair(a, b, g);
    g.offset_at_assembly = rows::slide_along(a.rotation * g.axis_a, g, a, b, 0.0);
    g.lead_per_radian = spec.lead / kTwoPi;
}

// The slide the thread asks for at turn `turn` (wrapped), on the thread's turn nearest to `slide`.
double thread_slide(const JointGeometry& g, double turn, double slide) {
    const double turns = std::round((slide / g.lead_per_radian - turn) / kTwoPi);
    return g.lead_per_radian * (turn + kTwoPi * turns);
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& moving) {
    RowBlock& out = moving;
    const rows::Anchor anchor_a = rows::anchor(a, g.anchor_a);
    const rows::Anchor anchor_b = rows::anchor(b, g.anchor_b);
    rows::axis_on_line(g, a, b, anchor_a, anchor_b, length_scale, moving);
    // slide - lead/(2 pi) * turn: the slide's row less lead/(2 pi L) times the turn's gradients
    // (columns L dtheta), exact away from alignment too, so that assembly's Newton sees the true row.
    const Vec3 n = a.rotation * g.axis_a;
    Eigen::Matrix<double, 1, 6> jac_a, jac_b;
    const double slide = rows::separation_along(n, anchor_a, anchor_b, length_scale, jac_a, jac_b) - g.offset_at_assembly;
    const double turn = rows::turn_about_axis(g, a, b);
    Vec3 turn_by_a, turn_by_b;
    rows::turn_gradients(g, a, b, turn_by_a, turn_by_b);
    const double per_column = g.lead_per_radian / length_scale;
    const int k = out.count;
    out.residual(k) = slide - thread_slide(g, turn, slide);
    out.jac_a.row(k) = jac_a;
    out.jac_b.row(k) = jac_b;
    out.jac_a.block<1, 3>(k, 3) -= per_column * turn_by_a.transpose();
    out.jac_b.block<1, 3>(k, 3) -= per_column * turn_by_b.transpose();
    if constexpr (kMovingRows<Rows>) {
        moving.velocity_product(k) = rows::separation_along_product(moving.motion, n, anchor_a, anchor_b) -
                                     g.lead_per_radian * rows::turn_product(g, a, b, moving.motion);
    }
    out.count += 1;
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    out[0] = rows::turn_about_axis(g, a, b);
    return 1;
}

int motion_axes(const JointGeometry& g, const Frame& a, const Frame&, MotionAxis out[kMaxJointCoordinates]) {
    out[0] = MotionAxis{true, a.rotation * g.axis_a, g.lead_per_radian, false};
    return 1;
}

// The anchors' separation along the axis that the thread asks for at the current turn.
Vec3 kept_gap(const JointGeometry& g, const Frame& a, const Frame& b, const Vec3& gap) {
    const Vec3 n = a.rotation * g.axis_a;
    const double slide = gap.dot(n) - g.offset_at_assembly;
    return (g.offset_at_assembly + thread_slide(g, rows::turn_about_axis(g, a, b), slide)) * n;
}

}  // namespace

extern const JointTypeOps kScrewOps{.name = "screw",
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
                                    .kept_gap = kept_gap,
                                    .scalar_coordinates = 1};

}  // namespace kj
