// Slider-crank, gripper and scissor lift against their closed forms.
#include "support.hpp"

using namespace kjtest;

namespace {

TEST(SliderCrank, SliderPositionFollowsClosedFormOverFullTurn) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    const double r = KJREF_SLIDER_CRANK, l = KJREF_SLIDER_ROD;
    double worst = 0;
    for (int step = 0; step <= 360; step += 2) {
        const double theta = 90.0 + step;
        KJ_ASSERT_OK(kj_joint_set_drive(m, sc.ground_crank, theta));
        ASSERT_TRUE(solve(m).converged);
        const double t = theta * kDeg;
        const double expected = r * std::cos(t) + std::sqrt(l * l - r * r * std::sin(t) * std::sin(t));
        worst = std::max(worst, std::abs(pose_of(m, sc.slider).position.x() - expected));
        worst = std::max(worst, std::abs(joint_value(m, sc.slider_track) - expected));
    }
    EXPECT_LT(worst, 1e-6);
}

TEST(Gripper, JawsSymmetricWithOpeningFormula) {
    MechanismHandle m;
    kjref_gripper g{};
    KJ_ASSERT_OK(kjref_build_gripper(m, &g));
    const double link = KJREF_GRIPPER_LINK;
    for (double z = 30.0; z >= 5.0; z -= 1.0) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, g.plunger_slide, z));
        ASSERT_TRUE(solve(m).converged);
        const Vec3 left = pose_of(m, g.jaw_left).position, right = pose_of(m, g.jaw_right).position;
        EXPECT_NEAR(left.x() + right.x(), 0.0, 1e-9) << "z " << z;
        EXPECT_NEAR(right.x() - left.x(), 2 * std::sqrt(link * link - z * z), 1e-6) << "z " << z;
        EXPECT_NEAR(pose_of(m, g.plunger).position.z(), z, 1e-9);
    }
}

class Scissor : public ::testing::TestWithParam<int> {};

TEST_P(Scissor, PlatformHeightFollowsStageCount) {
    const int stages = GetParam();
    MechanismHandle m;
    kjref_scissor sc{};
    KJ_ASSERT_OK(kjref_build_scissor(m, stages, &sc));
    const double L = KJREF_SCISSOR_BAR;
    for (double theta : {30.0, 35.0, 45.0, 60.0, 40.0, 20.0}) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, sc.span_drive, L * std::cos(theta * kDeg)));
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged) << "theta " << theta << " residual " << r.residual_mm;
        const BodyPose platform = pose_of(m, sc.platform);
        // Joint errors of the tolerance's size grow about N^2-fold up the stack: allow for it past ten stages.
        const double allowed = 1e-6 * std::max(1.0, stages / 10.0);
        EXPECT_NEAR(platform.position.z(), stages * L * std::sin(theta * kDeg), allowed) << "theta " << theta;
        EXPECT_NEAR(platform.position.x(), 0.0, 1e-6);
        EXPECT_LT(Eigen::AngleAxisd(platform.rotation).angle(), 1e-9);
    }
}

INSTANTIATE_TEST_SUITE_P(StageCounts, Scissor, ::testing::Values(1, 10, 100));

// Past 250 moving bodies validation's rank comes from the sparse QR instead of the dense one: the
// counts follow the stage count in closed form on both sides of that size. A scissor lift of N stages
// has 2N + 3 moving bodies and 3N + 4 five-row joints; it moves one way (mobility 1), so the rank is
// 6 (2N + 3) - 1 and 5 (3N + 4) minus that, 3N + 3 rows, are redundant (each planar loop's).
class ScissorValidation : public ::testing::TestWithParam<int> {};

TEST_P(ScissorValidation, FindsMobilityOneAndTheRedundantRowsOfEachLoop) {
    const int stages = GetParam();
    MechanismHandle m;
    kjref_scissor sc{};
    KJ_ASSERT_OK(kjref_build_scissor(m, stages, &sc));
    const kj_validation_report r = validate(m);
    EXPECT_EQ(r.moving_body_count, 2 * stages + 3);
    EXPECT_EQ(r.joint_count, 3 * stages + 4);
    EXPECT_EQ(r.grubler_dof, -3 * stages - 2);
    EXPECT_EQ(r.mobility, 1);
    EXPECT_EQ(r.redundant_constraints, 3 * stages + 3);
    EXPECT_EQ(r.undriven_dof, 0);
}

INSTANTIATE_TEST_SUITE_P(DenseAndSparseRank, ScissorValidation, ::testing::Values(10, 130));

}  // namespace
