// delta19 against the closed-form Delta forward kinematics, with its conservation laws.
#include "delta_closed_form.hpp"
#include "support.hpp"

#include <cstring>
#include <vector>

using namespace kjtest;

namespace {

void drive_step(kj_mechanism_id m, const kjref_delta19& delta, int k, double phase, double q[3]) {
    ASSERT_EQ(kjref_delta19_drive_step(m, &delta, k, phase, q), KJ_OK) << kj_last_error_message();
}

TEST(Delta19, ValidationCountsNineteenJointsAndMobilityFour) {
    MechanismHandle m;
    kjref_delta19 delta{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &delta));
    const kj_validation_report r = validate(m);
    EXPECT_EQ(r.joint_count, 19);
    EXPECT_EQ(r.moving_body_count, 13);
    EXPECT_EQ(r.drive_count, 4);
    EXPECT_EQ(r.loop_count, 6);
    EXPECT_EQ(r.grubler_dof, 4);
    EXPECT_EQ(r.mobility, 4);
    EXPECT_EQ(r.undriven_dof, 0);
    EXPECT_EQ(r.error_count, 0);
    EXPECT_EQ(r.warning_count, 0);
}

TEST(Delta19, ForwardTrajectoryMatchesClosedFormAndConservesRodsAndOrientation) {
    MechanismHandle m;
    kjref_delta19 delta{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &delta));
    const DeltaGeometry g = geometry();
    const double h = KJREF_DELTA_HALF_ROD_SPACING, rp = KJREF_DELTA_PLATFORM_RADIUS;
    double worst_position = 0, worst_rod = 0, worst_orientation = 0, worst_joint = 0, worst_tcp = 0;
    for (int k = 0; k < 400; ++k) {
        double q[3];
        drive_step(m, delta, k, 0.0, q);
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged) << "step " << k;
        const BodyPose platform = pose_of(m, delta.platform);
        worst_position = std::max(worst_position, (platform.position - delta_forward(g, q)).norm());
        worst_orientation = std::max(worst_orientation, Eigen::AngleAxisd(platform.rotation).angle());
        for (int i = 0; i < 3; ++i) {
            const BodyPose arm = pose_of(m, delta.arm[i]);
            for (int s = 0; s < 2; ++s) {
                const double side = s == 0 ? 1.0 : -1.0;
                // Anchors as each body carries them, from the assembled geometry.
                const Vec3 elbow0 = elbow(g, i, 0.0);
                const Vec3 arm_point = arm.world(elbow0 + side * h * g.t[i] - g.motor[i]);
                const Vec3 platform_point = platform.world(rp * g.u[i] + side * h * g.t[i]);
                worst_rod = std::max(worst_rod, std::abs((platform_point - arm_point).norm() - KJREF_DELTA_ROD_LENGTH));
                // The rod's own ends (its origin is the top anchor) coincide with the arm's and platform's anchors.
                const BodyPose rod = pose_of(m, delta.rod[i][s]);
                const Vec3 rod_bottom = rod.world(Vec3(0, 0, delta.platform_z) + rp * g.u[i] - elbow0);
                worst_joint = std::max(worst_joint, (rod.position - arm_point).norm());
                worst_joint = std::max(worst_joint, (rod_bottom - platform_point).norm());
            }
        }
        const BodyPose tcp = pose_of(m, delta.tcp);
        double tcp_target = 0;
        double unused[3];
        kjref_delta19_forward_step(k, 0.0, unused, &tcp_target);
        const Quat relative = platform.rotation.conjugate() * tcp.rotation;
        const double tcp_angle = 2 * std::atan2(relative.z(), relative.w()) / kDeg;
        worst_tcp = std::max(worst_tcp, std::abs(wrap_deg(tcp_angle - tcp_target)));
    }
    EXPECT_LT(worst_position, 1e-6);
    EXPECT_LT(worst_rod, 1e-6);
    EXPECT_LT(worst_joint, 1e-6);
    EXPECT_LT(worst_orientation, 1e-9);
    EXPECT_LT(worst_tcp, 1e-6);
}

// Both runs of the same call sequence give the same bits.
TEST(Delta19, TwoRunsAreBitIdentical) {
    MechanismHandle a, b;
    kjref_delta19 da{}, db{};
    KJ_ASSERT_OK(kjref_build_delta19(a, &da));
    KJ_ASSERT_OK(kjref_build_delta19(b, &db));
    std::vector<kj_pose> pa(14), pb(14);
    for (int k = 0; k < 300; ++k) {
        double q[3];
        drive_step(a, da, k, 0.3, q);
        drive_step(b, db, k, 0.3, q);
        solve(a);
        solve(b);
        int32_t na = 0, nb = 0;
        KJ_ASSERT_OK(kj_mechanism_get_body_poses(a, pa.data(), 14, &na));
        KJ_ASSERT_OK(kj_mechanism_get_body_poses(b, pb.data(), 14, &nb));
        ASSERT_EQ(na, 14);
        ASSERT_EQ(std::memcmp(pa.data(), pb.data(), sizeof(kj_pose) * 14), 0) << "step " << k;
    }
}

// Moving the fixed frame (a Delta on a gantry) carries the mechanism; the joints stay relative to it.
TEST(Delta19, MovingTheBaseCarriesTheMechanism) {
    MechanismHandle m;
    kjref_delta19 delta{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &delta));
    ASSERT_TRUE(solve(m).converged);
    const Vec3 before = pose_of(m, delta.platform).position;
    kj_pose base{};
    base.position = {1000.0, -250.0, 400.0};
    const Quat turn(Eigen::AngleAxisd(0.4, Vec3(0.3, 0.2, 1.0).normalized()));
    base.rotation = {turn.x(), turn.y(), turn.z(), turn.w()};
    KJ_ASSERT_OK(kj_body_set_pose(m, delta.base, &base));
    const kj_solve_report r = solve(m);
    ASSERT_TRUE(r.converged);
    EXPECT_LT(r.iterations, 3);  // the warm start was carried along, already assembled
    const Vec3 expected = to_eigen(base.position) + turn * before;
    EXPECT_LT((pose_of(m, delta.platform).position - expected).norm(), 1e-6);
}

TEST(Delta19, MotorTargetBeyondLimitIsClampedAndReported) {
    MechanismHandle m;
    kjref_delta19 delta{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &delta));
    KJ_ASSERT_OK(kj_joint_set_drive(m, delta.motor[0], 100.0));
    const kj_solve_report r = solve(m);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.clamped_drive_count, 1);
    kj_joint_state s{};
    KJ_ASSERT_OK(kj_joint_get_state(m, delta.motor[0], &s));
    EXPECT_EQ(s.drive_clamped, 1);
    EXPECT_EQ(s.drive_request, 100.0);
    EXPECT_EQ(s.drive_target, 75.0);
    EXPECT_NEAR(s.value, 75.0, 1e-9);
    const double q[3] = {75.0, 0.0, 0.0};
    EXPECT_LT((pose_of(m, delta.platform).position - delta_forward(geometry(), q)).norm(), 1e-6);
}

}  // namespace
