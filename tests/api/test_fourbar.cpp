// The four-bar against Freudenstein's equation, on both assembly branches, and branch continuity.
#include "fourbar_closed_form.hpp"

using namespace kjtest;

namespace {

class FourbarBranch : public ::testing::TestWithParam<int> {};

TEST_P(FourbarBranch, RockerAngleFollowsFreudensteinOverFullCrankTurn) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, GetParam(), &fb));
    const double sign = branch_sign(fb.rocker_angle_deg);
    double worst = 0.0;
    for (int step = 0; step <= 360; ++step) {
        const double crank = 60.0 + step;
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, crank));
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged) << "crank " << crank;
        // The rocker's own body angle (it was assembled with the identity rotation).
        const double rocker = fb.rocker_angle_deg + planar_angle_deg(pose_of(m, fb.rocker));
        worst = std::max(worst, std::abs(wrap_deg(rocker - freudenstein_rocker_deg(crank, sign))));
        EXPECT_NEAR(wrap_deg(joint_value(m, fb.rocker_ground) - rocker), 0.0, 1e-9);
    }
    EXPECT_LT(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(BothAssemblyBranches, FourbarBranch, ::testing::Values(1, 0));

TEST(Fourbar, TenCrankTurnsStayOnAssembledBranch) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    const double sign = branch_sign(fb.rocker_angle_deg);
    for (int step = 0; step <= 3600; step += 3) {
        const double crank = 60.0 + step;
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, crank));
        ASSERT_TRUE(solve(m).converged);
        const BodyPose coupler_rocker = pose_of(m, fb.rocker);
        const double rocker = fb.rocker_angle_deg + planar_angle_deg(coupler_rocker);
        ASSERT_LT(std::abs(wrap_deg(rocker - freudenstein_rocker_deg(crank, sign))), 1e-6) << "crank " << crank;
    }
    // The crank's value is continuous: ten turns later it reads 3600 degrees more.
    EXPECT_NEAR(joint_value(m, fb.ground_crank), 3660.0, 1e-9);
}

TEST(Fourbar, LargeDriveJumpLandsOnSameBranchAsSlowSweep) {
    MechanismHandle slow, jump;
    kjref_fourbar a{}, b{};
    KJ_ASSERT_OK(kjref_build_fourbar(slow, 1, &a));
    KJ_ASSERT_OK(kjref_build_fourbar(jump, 1, &b));
    for (double crank = 61.0; crank <= 230.0; crank += 1.0) {
        KJ_ASSERT_OK(kj_joint_set_drive(slow, a.ground_crank, crank));
        ASSERT_TRUE(solve(slow).converged);
    }
    KJ_ASSERT_OK(kj_joint_set_drive(jump, b.ground_crank, 230.0));
    const kj_solve_report r = solve(jump);
    ASSERT_TRUE(r.converged);
    EXPECT_GT(r.substeps, 1);
    const BodyPose ps = pose_of(slow, a.rocker), pj = pose_of(jump, b.rocker);
    EXPECT_NEAR(wrap_deg(planar_angle_deg(ps) - planar_angle_deg(pj)), 0.0, 1e-6);
    EXPECT_LT((pose_of(slow, a.coupler).position - pose_of(jump, b.coupler).position).norm(), 1e-6);
}

TEST(Fourbar, ValidationReportsGrublerMinusTwoAndMobilityOne) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    const kj_validation_report r = validate(m);
    EXPECT_EQ(r.grubler_dof, -2);
    EXPECT_EQ(r.mobility, 1);
    EXPECT_EQ(r.redundant_constraints, 3);
    EXPECT_EQ(r.loop_count, 1);
    EXPECT_EQ(r.undriven_dof, 0);
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_REDUNDANT_CONSTRAINTS));
    KJ_ASSERT_OK(kj_joint_clear_drive(m, fb.ground_crank));
    EXPECT_EQ(validate(m).undriven_dof, 1);
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_UNDRIVEN_FREEDOM));
}

}  // namespace
