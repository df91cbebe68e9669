// The solve report's residuals apart by unit: positions in mm, angles in degrees, each against a
// figure computed from the poses or a closed form, never from the report's own mixed residual_mm.
#include "support.hpp"

using namespace kjtest;

namespace {

kj_joint_def joint_def(int32_t type, int32_t a, int32_t b) {
    kj_joint_def d;
    EXPECT_EQ(kj_joint_def_init(&d, sizeof d), KJ_OK);
    d.type = type;
    d.body_a = a;
    d.body_b = b;
    return d;
}

int32_t add_body(kj_mechanism_id m) {
    kj_body_def d;
    EXPECT_EQ(kj_body_def_init(&d, sizeof d), KJ_OK);
    int32_t body = -1;
    EXPECT_EQ(kj_mechanism_add_body(m, &d, &body), KJ_OK) << kj_last_error_message();
    return body;
}

double angle_deg(const Vec3& u, const Vec3& v) { return std::atan2(u.cross(v).norm(), u.dot(v)) / kDeg; }

// The four-bar's rocker (crank 60, coupler 180, rocker 120, ground 200) swings between the poses where
// crank and coupler line up: there |O2 B| = 180 + 60 or 180 - 60, and the law of cosines gives the
// rocker's angle at O4. Driven past the folded one, it stops there: the chain stays whole and only
// the drive misses, by an angle.
TEST(ResidualUnits, ARockerDrivenPastItsReachMissesInDegreesWithTheChainWhole) {
    MechanismHandle m;
    kjref_fourbar f{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &f));
    KJ_ASSERT_OK(kj_joint_clear_drive(m, f.ground_crank));
    const double g = KJREF_FOURBAR_GROUND, r = KJREF_FOURBAR_ROCKER, folded = KJREF_FOURBAR_COUPLER - KJREF_FOURBAR_CRANK;
    const double extreme_deg = std::acos((folded * folded - g * g - r * r) / (2 * g * r)) / kDeg;
    const double asked = extreme_deg + 13.0;
    kj_solve_report report{};
    for (double value = f.rocker_angle_deg; value <= asked + 1e-9; value += 1.0) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, f.rocker_ground, std::min(value, asked)));
        report = solve(m);
    }
    KJ_ASSERT_OK(kj_joint_set_drive(m, f.rocker_ground, asked));
    report = solve(m);
    ASSERT_EQ(report.struct_size, sizeof(kj_solve_report));
    EXPECT_FALSE(report.converged);
    const double reached = joint_value(m, f.rocker_ground);
    EXPECT_NEAR(reached, extreme_deg, 0.05);
    EXPECT_NEAR(report.drive_angle_deg, asked - reached, 1e-9);
    EXPECT_EQ(report.drive_position_mm, 0.0);
    EXPECT_LT(report.structural_position_mm, 1e-9);
    EXPECT_LT(report.structural_angle_deg, 1e-9);
    // The mixed figure scales the same miss by the length scale: what a reader took for a torn chain.
    EXPECT_GT(report.residual_mm, 1.0);
}

// A slider on a prismatic joint that a spherical joint also pins to the world cannot move: its whole
// drive is missed, in millimetres.
TEST(ResidualUnits, APinnedSliderMissesItsWholeStrokeInMillimetres) {
    MechanismHandle m;
    const int32_t slider = add_body(m);
    kj_joint_def slide = joint_def(KJ_JOINT_PRISMATIC, KJ_WORLD, slider);
    slide.axis_a = kj_vec3{1, 0, 0};
    const int32_t guide = add_joint(m, slide);
    kj_joint_def pin = joint_def(KJ_JOINT_SPHERICAL, KJ_WORLD, slider);
    pin.anchor_a = pin.anchor_b = kj_vec3{0, 30, 0};
    add_joint(m, pin);
    KJ_ASSERT_OK(kj_joint_set_drive(m, guide, 25.0));
    const kj_solve_report report = solve(m);
    EXPECT_FALSE(report.converged);
    const double reached = joint_value(m, guide);
    EXPECT_NEAR(report.drive_position_mm, 25.0 - reached, 1e-9);
    EXPECT_GT(report.drive_position_mm, 24.0);
    EXPECT_EQ(report.drive_angle_deg, 0.0);
    EXPECT_LT(report.structural_angle_deg, 1e-9);
}

// Two revolute joints about different axes through one point hold one body: no pose meets both, and
// the report's angle is the larger of the two misalignments measured on the poses.
TEST(ResidualUnits, ConflictingAxesReportTheirMisalignmentMeasuredOnThePoses) {
    MechanismHandle m;
    const int32_t body = add_body(m);
    const double tilt = 10.0 * kDeg;
    const Vec3 axes[2] = {Vec3::UnitZ(), Vec3(0, -std::sin(tilt), std::cos(tilt))};
    for (const Vec3& axis : axes) {
        kj_joint_def d = joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, body);
        d.axis_a = kj_vec3{axis.x(), axis.y(), axis.z()};
        d.axis_b = kj_vec3{0, 0, 1};
        add_joint(m, d);
    }
    const kj_solve_report report = solve(m);
    EXPECT_FALSE(report.converged);
    const Vec3 body_axis = pose_of(m, body).rotation * Vec3::UnitZ();
    const double measured = std::max(angle_deg(axes[0], body_axis), angle_deg(axes[1], body_axis));
    EXPECT_GT(measured, 4.0);
    EXPECT_NEAR(report.structural_angle_deg, measured, 1e-9);
    EXPECT_LT(report.structural_position_mm, 1e-9);  // both anchors are the body's origin at the world's
}

}  // namespace
