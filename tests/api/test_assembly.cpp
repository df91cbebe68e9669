// Assembly from poses far from closed: the reference mechanisms scrambled, then assembled, against
// their closed forms; the limits choose the branch; what cannot close is left exactly as it was.
#include "delta_closed_form.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

using namespace kjtest;

namespace {

// Throws every moving body well off its place: a translation and a turn that differ body by body.
void scramble_moving(kj_mechanism_id m, int32_t fixed_body, double distance_mm, double angle_deg) {
    int32_t count = 0;
    KJ_ASSERT_OK(kj_mechanism_body_count(m, &count));
    for (int32_t b = 0; b < count; ++b) {
        if (b == fixed_body) continue;
        kj_pose pose;
        KJ_ASSERT_OK(kj_body_get_pose(m, b, &pose));
        const double s = std::sin(1.7 * b + 0.3), c = std::cos(2.3 * b + 0.1);
        pose.position.x += distance_mm * s;
        pose.position.y += distance_mm * c;
        pose.position.z += distance_mm * s * c;
        const Quat turn(Eigen::AngleAxisd(angle_deg * kDeg * c, Vec3(s, 1.0, c).normalized()));
        const Quat q = turn * Quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
        pose.rotation = {q.x(), q.y(), q.z(), q.w()};
        KJ_ASSERT_OK(kj_body_set_pose(m, b, &pose));
    }
}

kj_assembly_report assemble(kj_mechanism_id m) {
    kj_assembly_report r{};
    EXPECT_EQ(kj_mechanism_assemble(m, &r), KJ_OK) << kj_last_error_message();
    return r;
}

// Freudenstein's rocker angle (deg from +x) for crank angle t2; `sign` picks one of the two branches.
double freudenstein_rocker_deg(double crank_deg, double sign) {
    const double a = KJREF_FOURBAR_CRANK, b = KJREF_FOURBAR_COUPLER, c = KJREF_FOURBAR_ROCKER, d = KJREF_FOURBAR_GROUND;
    const double t2 = crank_deg * kDeg;
    const double k1 = d / a, k2 = d / c, k3 = (a * a - b * b + c * c + d * d) / (2 * a * c);
    const double A = std::cos(t2) - k1 - k2 * std::cos(t2) + k3, B = -2 * std::sin(t2), C = k1 - (k2 + 1) * std::cos(t2) + k3;
    return 2 * std::atan2(-B + sign * std::sqrt(B * B - 4 * A * C), 2 * A) / kDeg;
}

class FourbarLimits : public ::testing::TestWithParam<double> {};

// The rocker's limits admit one Freudenstein branch (both lie within 20 deg of nothing else): whichever
// the scrambled start is nearer, assembly lands on the one the limits allow.
TEST_P(FourbarLimits, LimitsChooseTheBranch) {
    const double sign = GetParam();
    for (int open_branch : {1, 0}) {
        MechanismHandle m;
        kjref_fourbar fb{};
        KJ_ASSERT_OK(kjref_build_fourbar(m, open_branch, &fb));
        const double crank = 100.0;
        const double wanted = freudenstein_rocker_deg(crank, sign), other = freudenstein_rocker_deg(crank, -sign);
        ASSERT_GT(std::abs(wrap_deg(wanted - other)), 40.0);
        // The rocker joint reports the absolute angle, continuous from the assembled one: keep the limits on that turn.
        const double centre = fb.rocker_angle_deg + wrap_deg(wanted - fb.rocker_angle_deg);
        KJ_ASSERT_OK(kj_joint_set_limits(m, fb.rocker_ground, 1, centre - 20.0, centre + 20.0));
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, crank));
        scramble_moving(m, fb.frame, 150.0, 70.0);
        const kj_assembly_report r = assemble(m);
        ASSERT_TRUE(r.closed) << "branch " << open_branch << " residual " << r.residual_mm;
        EXPECT_EQ(r.group_count, 1);
        EXPECT_EQ(r.open_group_count, 0);
        EXPECT_NEAR(wrap_deg(joint_value(m, fb.rocker_ground) - wanted), 0.0, 1e-7);
        EXPECT_NEAR(joint_value(m, fb.ground_crank), crank, 1e-9);
        const double rocker_body = fb.rocker_angle_deg + planar_angle_deg(pose_of(m, fb.rocker));
        EXPECT_NEAR(wrap_deg(rocker_body - wanted), 0.0, 1e-7);
        // The mechanism carries on from there like any assembled one.
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, crank + 10.0));
        ASSERT_TRUE(solve(m).converged);
        EXPECT_NEAR(wrap_deg(joint_value(m, fb.rocker_ground) - freudenstein_rocker_deg(crank + 10.0, sign)), 0.0, 1e-7);
    }
}

INSTANTIATE_TEST_SUITE_P(BothRoots, FourbarLimits, ::testing::Values(1.0, -1.0));

TEST(Assembly, WhatCannotCloseIsLeftExactlyAsItWas) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    // Limits that exclude both Freudenstein roots at this crank angle: no start can close the loop.
    const double crank = 100.0;
    const double a = freudenstein_rocker_deg(crank, 1.0), b = freudenstein_rocker_deg(crank, -1.0);
    double gap_centre = 0.5 * (a + b);
    if (std::abs(wrap_deg(gap_centre - a)) < 60.0) gap_centre += 180.0;  // the wider of the two gaps between the roots
    const double centre = fb.rocker_angle_deg + wrap_deg(gap_centre - fb.rocker_angle_deg);
    KJ_ASSERT_OK(kj_joint_set_limits(m, fb.rocker_ground, 1, centre - 5.0, centre + 5.0));
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, crank));
    scramble_moving(m, fb.frame, 100.0, 30.0);
    const std::vector<kj_pose> before = all_poses(m);
    const kj_assembly_report r = assemble(m);
    EXPECT_FALSE(r.closed);
    EXPECT_EQ(r.open_group_count, 1);
    EXPECT_GT(r.starts, 1);
    EXPECT_GT(r.residual_mm, 1.0);
    EXPECT_TRUE(same_bits(before, all_poses(m)));
}

// With its frame freed the four-bar floats: a group attached to nothing. Its first body (the frame)
// is held where it is, and the rocker closes on a Freudenstein root, relative to it.
TEST(Assembly, AFloatingGroupIsHeldByItsFirstBody) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    KJ_ASSERT_OK(kj_body_set_fixed(m, fb.frame, 0));
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, 100.0));
    scramble_moving(m, fb.frame, 60.0, 20.0);
    const std::vector<kj_pose> before = all_poses(m);
    const kj_assembly_report r = assemble(m);
    ASSERT_TRUE(r.closed) << r.residual_mm;
    EXPECT_EQ(r.group_count, 1);
    EXPECT_EQ(std::memcmp(&before[fb.frame], &all_poses(m)[fb.frame], sizeof(kj_pose)), 0);
    EXPECT_NEAR(joint_value(m, fb.ground_crank), 100.0, 1e-9);
    const double rocker = joint_value(m, fb.rocker_ground);  // no limit: either root closes the loop
    EXPECT_LT(std::min(std::abs(wrap_deg(rocker - freudenstein_rocker_deg(100.0, 1.0))),
                       std::abs(wrap_deg(rocker - freudenstein_rocker_deg(100.0, -1.0)))),
              1e-7);
}

// delta19 (universal, spherical, prismatic and revolute joints in one tree) scrambled by 150 mm and
// 45 deg per body: the platform comes back to the closed-form forward kinematics, level. No limit
// tells the parallelograms from crossed rods, so much further off (250 mm, 80 deg) it closes on a
// crossed branch instead: the nearest closed pose, which this test does not ask for.
TEST(Assembly, DeltaFromAScrambledPoseMeetsForwardKinematics) {
    const double motors[3] = {12.0, -8.0, 25.0};
    std::vector<kj_pose> first;
    for (int run = 0; run < 2; ++run) {
        MechanismHandle m;
        kjref_delta19 d{};
        KJ_ASSERT_OK(kjref_build_delta19(m, &d));
        for (int i = 0; i < 3; ++i) KJ_ASSERT_OK(kj_joint_set_drive(m, d.motor[i], motors[i]));
        KJ_ASSERT_OK(kj_joint_set_drive(m, d.tcp_rot, 30.0));
        scramble_moving(m, d.base, 150.0, 45.0);
        const kj_assembly_report r = assemble(m);
        ASSERT_TRUE(r.closed) << "residual " << r.residual_mm << " open groups " << r.open_group_count;
        const BodyPose platform = pose_of(m, d.platform);
        const Vec3 expected = delta_forward(geometry(), motors);
        EXPECT_LT((platform.position - expected).norm(), 1e-7);
        EXPECT_LT(Eigen::AngleAxisd(platform.rotation).angle(), 1e-9);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(joint_value(m, d.motor[i]), motors[i], 1e-9);
        EXPECT_NEAR(joint_value(m, d.tcp_rot), 30.0, 1e-9);
        if (run == 0)
            first = all_poses(m);
        else
            EXPECT_TRUE(same_bits(first, all_poses(m))) << "the same inputs must assemble bit for bit alike";
    }
}

// scissor_N driven to theta, every moving body thrown off, then assembled.
kj_assembly_report assemble_scrambled_scissor(kj_mechanism_id m, int stages, double theta_deg, double distance_mm, double angle_deg,
                                              kjref_scissor& sc) {
    EXPECT_EQ(kjref_build_scissor(m, stages, &sc), KJ_OK);
    EXPECT_EQ(kj_joint_set_drive(m, sc.span_drive, KJREF_SCISSOR_BAR * std::cos(theta_deg * kDeg)), KJ_OK);
    scramble_moving(m, sc.frame, distance_mm, angle_deg);
    return assemble(m);
}

// scissor_10 (prismatic slides and 30 pins) scrambled: the platform height is N L sin(theta).
TEST(Assembly, ScissorFromAScrambledPoseMeetsItsHeight) {
    MechanismHandle m;
    kjref_scissor sc{};
    const kj_assembly_report r = assemble_scrambled_scissor(m, 10, 40.0, 40.0, 8.0, sc);
    ASSERT_TRUE(r.closed) << "residual " << r.residual_mm;
    const BodyPose platform = pose_of(m, sc.platform);
    EXPECT_NEAR(platform.position.z(), 10 * KJREF_SCISSOR_BAR * std::sin(40.0 * kDeg), 1e-6);
    EXPECT_NEAR(platform.position.x(), 0.0, 1e-6);
    EXPECT_LT(Eigen::AngleAxisd(platform.rotation).angle(), 1e-9);
}

// scissor_300 has 603 tree coordinates, past the 600 the dense search takes: its group is left to
// the finishing (sparse) solve, which closes it from a mildly scrambled pose onto its height.
TEST(Assembly, AGroupTooLargeToSearchIsLeftToTheSolve) {
    MechanismHandle m;
    kjref_scissor sc{};
    const kj_assembly_report r = assemble_scrambled_scissor(m, 300, 35.0, 3.0, 0.2, sc);
    EXPECT_EQ(r.unsearched_group_count, 1);
    EXPECT_EQ(r.starts, 0);
    ASSERT_TRUE(r.closed);
    EXPECT_NEAR(pose_of(m, sc.platform).position.z(), 300 * KJREF_SCISSOR_BAR * std::sin(35.0 * kDeg), 1e-6 * 30);
}

TEST(Assembly, AnAssembledMechanismStaysWhereItIs) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, 60.0));  // the assembled crank angle
    const BodyPose rocker = pose_of(m, fb.rocker);
    const kj_assembly_report r = assemble(m);
    ASSERT_TRUE(r.closed);
    EXPECT_EQ(r.starts, 1);
    EXPECT_LT((pose_of(m, fb.rocker).position - rocker.position).norm(), 1e-9);
    EXPECT_NEAR(joint_value(m, fb.rocker_ground), fb.rocker_angle_deg, 1e-9);
}

TEST(Assembly, BadCallsAreRefused) {
    kj_assembly_report r{};
    EXPECT_EQ(kj_mechanism_assemble(KJ_NULL_MECHANISM, &r), KJ_ERROR_INVALID_HANDLE);
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, 80.0));
    EXPECT_EQ(kj_mechanism_assemble(m, nullptr), KJ_OK);  // the report is optional
    ASSERT_TRUE(solve(m).converged);
    MechanismHandle empty;
    EXPECT_EQ(kj_mechanism_assemble(empty, &r), KJ_OK);
    EXPECT_EQ(r.group_count, 0);
}

}  // namespace
