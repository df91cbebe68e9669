// Inverse mode: Cartesian targets in, drive values out, against the closed-form Delta inverse kinematics.
#include "delta_closed_form.hpp"
#include "support.hpp"

#include <cstring>
#include <iomanip>
#include <vector>

using namespace kjtest;

namespace {

kj_vec3 v(const Vec3& x) { return kj_vec3{x.x(), x.y(), x.z()}; }
const kj_vec3 kOrigin{0, 0, 0};

struct Delta {
    MechanismHandle m;
    kjref_delta19 d{};
    Delta() { EXPECT_EQ(kjref_build_delta19(m, &d), KJ_OK) << kj_last_error_message(); }
    Vec3 platform() const { return pose_of(m, d.platform).position; }
};

Vec3 inverse_trajectory_point(double platform_z, int k) {
    return Vec3(150 * std::cos(2 * M_PI * k / 200), 150 * std::sin(2 * M_PI * k / 200), platform_z + 100 * std::sin(2 * M_PI * k / 100));
}

double largest_rod_error(const Delta& delta) {
    const DeltaGeometry g = geometry();
    double worst = 0;
    const BodyPose platform = pose_of(delta.m, delta.d.platform);
    for (int i = 0; i < 3; ++i) {
        const BodyPose arm = pose_of(delta.m, delta.d.arm[i]);
        for (double side : {1.0, -1.0}) {
            const Vec3 top = arm.world(elbow(g, i, 0.0) + side * KJREF_DELTA_HALF_ROD_SPACING * g.t[i] - g.motor[i]);
            const Vec3 bottom = platform.world(KJREF_DELTA_PLATFORM_RADIUS * g.u[i] + side * KJREF_DELTA_HALF_ROD_SPACING * g.t[i]);
            worst = std::max(worst, std::abs((bottom - top).norm() - KJREF_DELTA_ROD_LENGTH));
        }
    }
    return worst;
}

TEST(Inverse, ActiveJointsAreTheDrivenOnesInJointOrder) {
    Delta delta;
    int32_t count = 0, joints[4] = {};
    KJ_ASSERT_OK(kj_mechanism_active_joint_count(delta.m, &count));
    EXPECT_EQ(count, 4);
    KJ_ASSERT_OK(kj_mechanism_get_active_joints(delta.m, joints, 4, &count));
    EXPECT_EQ(joints[0], delta.d.motor[0]);
    EXPECT_EQ(joints[1], delta.d.motor[1]);
    EXPECT_EQ(joints[2], delta.d.motor[2]);
    EXPECT_EQ(joints[3], delta.d.tcp_rot);
    EXPECT_EQ(kj_mechanism_get_active_joints(delta.m, joints, 3, &count), KJ_ERROR_CAPACITY);
}

TEST(Inverse, Delta19TrackedTrajectoryMatchesClosedFormInverseKinematics) {
    Delta delta;
    const DeltaGeometry g = geometry();
    double worst_motor = 0, worst_platform = 0;
    for (int k = 0; k < 400; ++k) {
        const Vec3 target = inverse_trajectory_point(delta.d.platform_z, k);
        KJ_ASSERT_OK(kj_mechanism_set_target(delta.m, delta.d.platform, kOrigin, v(target)));
        const kj_solve_report r = solve(delta.m);
        ASSERT_TRUE(r.converged) << "step " << k;
        ASSERT_TRUE(r.reachable) << "step " << k;
        EXPECT_EQ(r.target_count, 1);
        EXPECT_LT(r.target_distance_mm, 1e-9);
        for (int i = 0; i < 3; ++i)
            worst_motor = std::max(worst_motor, std::abs(joint_value(delta.m, delta.d.motor[i]) - delta_inverse_deg(g, i, target)));
        worst_platform = std::max(worst_platform, (delta.platform() - target).norm());
        // The target leaves the tcp rotation free: it keeps its drive.
        ASSERT_NEAR(joint_value(delta.m, delta.d.tcp_rot), 0.0, 1e-6);
    }
    EXPECT_LT(worst_motor, 1e-6);
    EXPECT_LT(worst_platform, 1e-6);
    EXPECT_LT(largest_rod_error(delta), 1e-6);
}

TEST(Inverse, ForwardThenInverseRoundTripRecoversMotorsAndChangesNothing) {
    Delta delta;
    for (int k = 0; k < 200; k += 7) {
        double q[3], tcp;
        kjref_delta19_forward_step(k, 0.0, q, &tcp);
        for (int i = 0; i < 3; ++i) KJ_ASSERT_OK(kj_joint_set_drive(delta.m, delta.d.motor[i], q[i]));
        KJ_ASSERT_OK(kj_joint_set_drive(delta.m, delta.d.tcp_rot, tcp));
        ASSERT_TRUE(solve(delta.m).converged);
        const Vec3 reached = delta.platform();
        // Ask from somewhere else, so the answer is not just the warm start.
        KJ_ASSERT_OK(kj_joint_set_drive(delta.m, delta.d.motor[0], q[0] + 10.0));
        ASSERT_TRUE(solve(delta.m).converged);
        const std::vector<kj_pose> before = all_poses(delta.m);
        kj_solve_report report_before{}, report_after{};
        kj_mechanism_get_solve_report(delta.m, &report_before);
        double values[4];
        int32_t reachable = -1;
        KJ_ASSERT_OK(kj_mechanism_solve_inverse(delta.m, delta.d.platform, kOrigin, v(reached), values, 4, &reachable));
        EXPECT_EQ(reachable, 1);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(values[i], q[i], 1e-6) << "step " << k << " motor " << i;
        EXPECT_NEAR(values[3], tcp, 1e-6);
        EXPECT_TRUE(same_bits(before, all_poses(delta.m)));
        kj_mechanism_get_solve_report(delta.m, &report_after);
        EXPECT_EQ(std::memcmp(&report_before, &report_after, sizeof report_before), 0);
        kj_joint_state state{};
        KJ_ASSERT_OK(kj_joint_get_state(delta.m, delta.d.motor[0], &state));
        EXPECT_NEAR(state.drive_request, q[0] + 10.0, 1e-12);
    }
}

// A pure query leaves even the solver's reuse state alone: later solves are bit-identical to a
// mechanism that was never asked.
TEST(Inverse, QueryLeavesLaterSolvesBitIdentical) {
    Delta asked, untouched;
    for (int k = 0; k < 60; ++k) {
        double q[3], tcp;
        kjref_delta19_forward_step(k, 0.0, q, &tcp);
        for (Delta* d : {&asked, &untouched}) {
            for (int i = 0; i < 3; ++i) KJ_ASSERT_OK(kj_joint_set_drive(d->m, d->d.motor[i], q[i]));
            KJ_ASSERT_OK(kj_joint_set_drive(d->m, d->d.tcp_rot, tcp));
            solve(d->m);
        }
        if (k % 10 == 3) {
            double values[4];
            KJ_ASSERT_OK(kj_mechanism_solve_inverse(asked.m, asked.d.platform, kOrigin, v(Vec3(30, -20, -800)), values, 4, nullptr));
        }
        ASSERT_TRUE(same_bits(all_poses(asked.m), all_poses(untouched.m))) << "step " << k;
    }
}

// Drives `body`'s origin towards `target`, which no pose reaches, and checks that the pose it ends at
// is the closest within the motors' limits: no small move of any motor gets the point closer.
void expect_closest_pose_within_limits(Delta& delta, int32_t body, const Vec3& target) {
    int32_t reachable = -1;
    KJ_ASSERT_OK(kj_mechanism_drive_to_position(delta.m, body, kOrigin, v(target), &reachable));
    EXPECT_EQ(reachable, 0);
    kj_solve_report r{};
    KJ_ASSERT_OK(kj_mechanism_get_solve_report(delta.m, &r));
    EXPECT_EQ(r.reachable, 0);
    EXPECT_LT(r.structural_residual_mm, 1e-6);
    EXPECT_LT(largest_rod_error(delta), 1e-6);
    double motors[3];
    for (int i = 0; i < 3; ++i) {
        motors[i] = joint_value(delta.m, delta.d.motor[i]);
        ASSERT_TRUE(std::isfinite(motors[i]));
        EXPECT_GE(motors[i], -45.0 - 1e-9);
        EXPECT_LE(motors[i], 75.0 + 1e-9);
    }
    const auto distance = [&] { return (pose_of(delta.m, body).position - target).norm(); };
    const double best = distance();
    EXPECT_NEAR(r.target_distance_mm, best, 1e-6);
    // Bounded work: the rod target and (-200, 350, -1050) took 13,588 and 23,018 iterations while a
    // motor at its limit and tcp_rot's noise-sized rate shortened every step; now 110-260.
    EXPECT_LT(r.iterations, 1000);
    for (int i = 0; i < 3; ++i) {
        for (double step : {-0.05, 0.05}) {
            const double moved = motors[i] + step;
            if (moved < -45.0 || moved > 75.0) continue;
            KJ_ASSERT_OK(kj_joint_set_drive(delta.m, delta.d.motor[i], moved));
            ASSERT_TRUE(solve(delta.m).converged);
            EXPECT_GE(distance(), best - 1e-7) << std::setprecision(15) << "motor " << i << " step " << step << " best " << best << " now "
                                               << distance();
            KJ_ASSERT_OK(kj_joint_set_drive(delta.m, delta.d.motor[i], motors[i]));
        }
    }
}

class UnreachableTarget : public ::testing::TestWithParam<Vec3> {};

TEST_P(UnreachableTarget, ClosestPoseWithinLimitsIsALocalMinimum) {
    Delta delta;
    expect_closest_pose_within_limits(delta, delta.d.platform, GetParam());
}

INSTANTIATE_TEST_SUITE_P(OutsideWorkspaceAndBeyondLimits, UnreachableTarget,
                         ::testing::Values(Vec3(0, 0, -2000), Vec3(900, 0, -900), Vec3(0, 0, -300), Vec3(-200, 350, -1050)));

// A rod's origin (its elbow end) aimed in the base plane, where the closest pose holds motor 0 at its
// upper limit: the steps that push against the limit must not stall the others (found by the fuzzer,
// which ended 40 steps later still 500 mm away and still closing in).
TEST(Inverse, RodTargetInTheBasePlaneEndsAtTheClosestPoseWithAMotorAtItsLimit) {
    Delta delta;
    expect_closest_pose_within_limits(delta, delta.d.rod[0][0], Vec3(1, 64.4062, 0));
}

TEST(Inverse, BadInputGetsAClearErrorAndChangesNothing) {
    Delta delta;
    ASSERT_TRUE(solve(delta.m).converged);
    const std::vector<kj_pose> before = all_poses(delta.m);
    double values[4];
    const kj_vec3 target{0, 0, -800};
    EXPECT_EQ(kj_mechanism_solve_inverse(delta.m, 99, kOrigin, target, values, 4, nullptr), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_EQ(kj_mechanism_solve_inverse(delta.m, delta.d.base, kOrigin, target, values, 4, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("fixed"), std::string::npos);
    EXPECT_EQ(kj_mechanism_solve_inverse(delta.m, delta.d.platform, kOrigin, kj_vec3{NAN, 0, 0}, values, 4, nullptr),
              KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_solve_inverse(delta.m, delta.d.platform, kj_vec3{0, INFINITY, 0}, target, values, 4, nullptr),
              KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_solve_inverse(delta.m, delta.d.platform, kOrigin, target, values, 3, nullptr), KJ_ERROR_CAPACITY);
    EXPECT_EQ(kj_mechanism_solve_inverse(delta.m, delta.d.platform, kOrigin, target, nullptr, 4, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_drive_to_position(delta.m, 99, kOrigin, target, nullptr), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_EQ(kj_mechanism_set_target(delta.m, delta.d.platform, kOrigin, kj_vec3{0, 0, NAN}), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_set_target_pose(delta.m, delta.d.platform, kOrigin, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_clear_target(delta.m, -4), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_TRUE(same_bits(before, all_poses(delta.m)));
    EXPECT_EQ(solve(delta.m).target_count, 0);  // none of the failed calls left a target behind

    MechanismHandle undriven;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(undriven, 1, &fb));
    KJ_ASSERT_OK(kj_joint_clear_drive(undriven, fb.ground_crank));
    EXPECT_EQ(kj_mechanism_solve_inverse(undriven, fb.coupler, kOrigin, kj_vec3{40, 60, 0}, values, 4, nullptr), KJ_ERROR_INVALID_STATE);
    EXPECT_NE(std::string(kj_last_error_message()).find("drive"), std::string::npos);
}

TEST(Inverse, ScissorPlatformTracksAHeightTarget) {
    MechanismHandle m;
    kjref_scissor sc{};
    KJ_ASSERT_OK(kjref_build_scissor(m, 10, &sc));
    const double L = KJREF_SCISSOR_BAR, N = 10;
    for (double height : {5000.0, 6500.0, 3000.0, 8000.0}) {
        KJ_ASSERT_OK(kj_mechanism_set_target(m, sc.platform, kOrigin, kj_vec3{0, 0, height}));
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged && r.reachable) << "height " << height;
        EXPECT_NEAR(pose_of(m, sc.platform).position.z(), height, 1e-6);
        EXPECT_NEAR(joint_value(m, sc.span_drive), std::sqrt(L * L - (height / N) * (height / N)), 1e-6);
    }
    KJ_ASSERT_OK(kj_mechanism_clear_target(m, sc.platform));
    EXPECT_EQ(solve(m).target_count, 0);
}

TEST(Inverse, GripperJawTracksAnOpening) {
    MechanismHandle m;
    kjref_gripper g{};
    KJ_ASSERT_OK(kjref_build_gripper(m, &g));
    const double link = KJREF_GRIPPER_LINK;
    for (double opening : {80.0, 90.0, 60.0, 99.0}) {
        KJ_ASSERT_OK(kj_mechanism_set_target(m, g.jaw_right, kOrigin, kj_vec3{opening / 2, 0, 0}));
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged && r.reachable) << "opening " << opening;
        EXPECT_NEAR(joint_value(m, g.plunger_slide), std::sqrt(link * link - opening * opening / 4), 1e-6);
        EXPECT_NEAR(pose_of(m, g.jaw_left).position.x(), -opening / 2, 1e-6);
    }
}

// Two targets the symmetric gripper cannot both meet: least squares puts each jaw halfway.
TEST(Inverse, ConflictingTargetsMeetInTheLeastSquaresCompromise) {
    MechanismHandle m;
    kjref_gripper g{};
    KJ_ASSERT_OK(kjref_build_gripper(m, &g));
    KJ_ASSERT_OK(kj_mechanism_set_target(m, g.jaw_right, kOrigin, kj_vec3{40, 0, 0}));
    KJ_ASSERT_OK(kj_mechanism_set_target(m, g.jaw_left, kOrigin, kj_vec3{-30, 0, 0}));
    const kj_solve_report r = solve(m);
    EXPECT_EQ(r.reachable, 0);
    EXPECT_EQ(r.target_count, 2);
    EXPECT_LT(r.structural_residual_mm, 1e-6);
    EXPECT_NEAR(pose_of(m, g.jaw_right).position.x(), 35.0, 1e-4);
    EXPECT_NEAR(pose_of(m, g.jaw_left).position.x(), -35.0, 1e-4);
    EXPECT_NEAR(r.target_distance_mm, 5.0, 1e-4);
}

// A gimbal (three revolutes about x, y, z in series) has orientational freedom: a pose target sets it.
TEST(Inverse, OrientationTargetTurnsAGimbal) {
    MechanismHandle m;
    int32_t bodies[3], joints[3];
    const Vec3 axes[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    for (int k = 0; k < 3; ++k) {
        kj_body_def b;
        kj_body_def_init(&b, sizeof b);
        KJ_ASSERT_OK(kj_mechanism_add_body(m, &b, &bodies[k]));
        kj_joint_def j;
        kj_joint_def_init(&j, sizeof j);
        j.body_a = k == 0 ? KJ_WORLD : bodies[k - 1];
        j.body_b = bodies[k];
        j.axis_a = v(axes[k]);
        KJ_ASSERT_OK(kj_mechanism_add_joint(m, &j, &joints[k]));
        KJ_ASSERT_OK(kj_joint_set_drive(m, joints[k], 0.0));
    }
    const Quat goal =
        Eigen::AngleAxisd(0.4, Vec3::UnitX()) * Eigen::AngleAxisd(-0.7, Vec3::UnitY()) * Eigen::AngleAxisd(1.1, Vec3::UnitZ());
    kj_pose target{};
    target.rotation = {goal.x(), goal.y(), goal.z(), goal.w()};
    KJ_ASSERT_OK(kj_mechanism_set_target_pose(m, bodies[2], kOrigin, &target));
    const kj_solve_report r = solve(m);
    ASSERT_TRUE(r.converged && r.reachable);
    EXPECT_LT(goal.angularDistance(pose_of(m, bodies[2]).rotation), 1e-9);
    EXPECT_NEAR(joint_value(m, joints[0]), 0.4 / kDeg, 1e-6);
    EXPECT_NEAR(joint_value(m, joints[1]), -0.7 / kDeg, 1e-6);
    EXPECT_NEAR(joint_value(m, joints[2]), 1.1 / kDeg, 1e-6);
}

}  // namespace
