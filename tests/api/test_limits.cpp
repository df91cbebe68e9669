// Passive limits, unreachable and conflicting drives: the chain is never torn.
#include "support.hpp"

#include <string>

using namespace kjtest;

namespace {

// Largest distance between the coupler-rocker pin as the coupler and as the rocker carry it.
double fourbar_joint_error(kj_mechanism_id m, const kjref_fourbar& fb) {
    const BodyPose crank = pose_of(m, fb.crank), coupler = pose_of(m, fb.coupler), rocker = pose_of(m, fb.rocker);
    const Vec3 A0(KJREF_FOURBAR_CRANK * std::cos(60 * kDeg), KJREF_FOURBAR_CRANK * std::sin(60 * kDeg), 0);
    const double t = (fb.rocker_angle_deg) * kDeg;
    const Vec3 B0 = Vec3(KJREF_FOURBAR_GROUND, 0, 0) + KJREF_FOURBAR_ROCKER * Vec3(std::cos(t), std::sin(t), 0);
    double e = (crank.world(A0) - coupler.position).norm();
    e = std::max(e, (coupler.world(B0 - A0) - rocker.world(B0 - Vec3(KJREF_FOURBAR_GROUND, 0, 0))).norm());
    e = std::max(e, (rocker.position - Vec3(KJREF_FOURBAR_GROUND, 0, 0)).norm());
    return std::max(e, crank.position.norm());
}

TEST(Limits, PassiveRockerLimitHoldsAndChainStaysIntact) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    const double lower = fb.rocker_angle_deg - 4.0, upper = fb.rocker_angle_deg + 6.0;
    KJ_ASSERT_OK(kj_joint_set_limits(m, fb.rocker_ground, 1, lower, upper));
    int blocked = 0, free_steps = 0;
    for (int step = 0; step <= 360; ++step) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, 60.0 + step));
        const kj_solve_report r = solve(m);
        const double rocker = joint_value(m, fb.rocker_ground);
        ASSERT_GE(rocker, lower - 1e-6) << "step " << step;
        ASSERT_LE(rocker, upper + 1e-6) << "step " << step;
        ASSERT_LT(fourbar_joint_error(m, fb), 1e-6) << "step " << step;
        ASSERT_LT(r.structural_residual_mm, 1e-6);
        if (r.converged) {
            ++free_steps;
            EXPECT_NEAR(joint_value(m, fb.ground_crank), 60.0 + step, 1e-6);
        } else {
            ++blocked;
            EXPECT_EQ(r.active_limit_count, 1);
            EXPECT_GT(r.drive_residual_mm, 1e-6);
            kj_joint_state s{};
            KJ_ASSERT_OK(kj_joint_get_state(m, fb.rocker_ground, &s));
            EXPECT_EQ(s.limit_active, 1);
        }
    }
    EXPECT_GT(blocked, 0);     // the limit does bind over a turn ...
    EXPECT_GT(free_steps, 0);  // ... and is released when the crank comes back
}

TEST(Limits, UnreachablePlungerGoesToClosestPoseWithoutTearing) {
    MechanismHandle m;
    kjref_gripper g{};
    KJ_ASSERT_OK(kjref_build_gripper(m, &g));
    KJ_ASSERT_OK(kj_joint_set_drive(m, g.plunger_slide, 70.0));  // links are 50 long: beyond reach
    const kj_solve_report r = solve(m);
    EXPECT_FALSE(r.converged);
    EXPECT_TRUE(r.termination == KJ_TERMINATION_UNREACHABLE || r.termination == KJ_TERMINATION_SINGULAR);
    EXPECT_LT(r.structural_residual_mm, 1e-6);
    const Vec3 plunger = pose_of(m, g.plunger).position;
    const Vec3 left = pose_of(m, g.jaw_left).position, right = pose_of(m, g.jaw_right).position;
    ASSERT_TRUE(plunger.allFinite() && left.allFinite() && right.allFinite());
    // Closest achievable: the links stand upright at the toggle, the plunger at their full length.
    // Gauss-Newton approaches a toggle slowly (the drive's Jacobian vanishes there), never past it.
    EXPECT_GT(plunger.z(), 0.95 * KJREF_GRIPPER_LINK);
    EXPECT_LE(plunger.z(), KJREF_GRIPPER_LINK + 1e-6);
    double previous = plunger.z();
    for (int again = 0; again < 3; ++again) {
        solve(m);
        const double z = pose_of(m, g.plunger).position.z();
        EXPECT_GE(z, previous);
        EXPECT_LE(z, KJREF_GRIPPER_LINK + 1e-6);
        previous = z;
    }
    EXPECT_NEAR((plunger - left).norm(), KJREF_GRIPPER_LINK, 1e-6);
    EXPECT_NEAR((plunger - right).norm(), KJREF_GRIPPER_LINK, 1e-6);
    EXPECT_NEAR(left.z(), 0.0, 1e-6);
    // Back within reach, it converges again on the branch it left.
    KJ_ASSERT_OK(kj_joint_set_drive(m, g.plunger_slide, 30.0));
    EXPECT_TRUE(solve(m).converged);
    EXPECT_NEAR(pose_of(m, g.jaw_right).position.x(), 40.0, 1e-6);
}

TEST(Limits, ConflictingDrivesKeepTheChainClosed) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, 80.0));
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.rocker_ground, fb.rocker_angle_deg - 30.0));  // not where crank 80 puts it
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_CONFLICTING_DRIVES));
    bool named = false;  // the message names the drives that conflict
    for (int32_t i = 0; i < validate(m).message_count; ++i) {
        kj_message msg{};
        KJ_ASSERT_OK(kj_mechanism_get_message(m, i, &msg));
        named = named || (msg.code == KJ_MESSAGE_CONFLICTING_DRIVES &&
                          std::string(msg.text) ==
                              "2 drives on a mechanism of mobility 1: 'ground_crank' and 'rocker_ground'; they "
                              "conflict, and a solve ends in the closest achievable pose");
    }
    EXPECT_TRUE(named);
    const kj_solve_report r = solve(m);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.termination, KJ_TERMINATION_UNREACHABLE);
    EXPECT_LT(fourbar_joint_error(m, fb), 1e-6);
    const double crank = joint_value(m, fb.ground_crank), rocker = joint_value(m, fb.rocker_ground);
    EXPECT_TRUE(std::isfinite(crank) && std::isfinite(rocker));
    // Each drive gives way part of the way: the pose lies between what each alone would ask.
    EXPECT_LT(crank, 80.0);
    EXPECT_GT(rocker, fb.rocker_angle_deg - 30.0);
}

}  // namespace
