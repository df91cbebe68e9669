// Velocities against closed forms (the four-bar's loop equation differentiated, the slider-crank's
// slider, the Delta's Jacobian) and against central differences of position solves on random chains
// nobody designed; couplings, held limits and refused input.
#include "../random/chain_mechanism.hpp"
#include "delta_closed_form.hpp"
#include "fourbar_closed_form.hpp"
#include "motion_support.hpp"

#include <algorithm>

using namespace kjtest;

namespace {

// delta19 driven to step k of its trajectory (the motor angles into q) and solved; false unless it converged.
bool solve_delta19_step(kj_mechanism_id m, const kjref_delta19& delta, int k, double q[3]) {
    kjref_delta19_drive_step(m, &delta, k, 0.0, q);
    return solve(m).converged != 0;
}

class FourbarVelocities : public ::testing::TestWithParam<int> {};

// Over a full crank turn on each branch: the rocker's and the coupler's angular velocities, as the
// bodies turn and as the rocker joint's rate, equal the loop equation's derivatives.
TEST_P(FourbarVelocities, AngularVelocitiesFollowTheLoopEquationOverAFullTurn) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, GetParam(), &fb));
    const double sign = branch_sign(fb.rocker_angle_deg);
    const double crank_rate = 30.0;  // deg/s
    double worst = 0.0;
    for (int step = 0; step <= 360; step += 5) {
        const double crank = 60.0 + step;
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, crank));
        ASSERT_TRUE(solve(m).converged);
        const kj_velocity_report r = solve_velocities(m, {crank_rate});
        EXPECT_EQ(r.met, 1) << "crank " << crank;
        const double t2 = crank * kDeg, t4 = freudenstein_rocker_deg(crank, sign) * kDeg;
        const double t3 = fourbar_coupler_angle(t2, t4);
        const double rocker = fourbar_rocker_rate(t2, t3, t4, crank_rate), coupler = fourbar_coupler_rate(t2, t3, t4, crank_rate);
        worst = std::max({worst, std::abs(twist_of(m, fb.rocker).angular.z - rocker), std::abs(rate_of(m, fb.rocker_ground) - rocker),
                          std::abs(twist_of(m, fb.coupler).angular.z - coupler), std::abs(twist_of(m, fb.crank).angular.z - crank_rate)});
        // Planar: nothing leaves the plane.
        EXPECT_NEAR(twist_of(m, fb.coupler).linear.z, 0.0, 1e-12);
        EXPECT_NEAR(twist_of(m, fb.coupler).angular.x, 0.0, 1e-12);
        EXPECT_NEAR(rate_of(m, fb.ground_crank), crank_rate, 1e-9);
    }
    EXPECT_LT(worst, 1e-7) << "deg/s, for a crank at 30 deg/s";
}

INSTANTIATE_TEST_SUITE_P(BothAssemblyBranches, FourbarVelocities, ::testing::Values(1, 0));

// The slider's velocity in closed form, x' = -r w sin t (1 + r cos t / sqrt(l^2 - r^2 sin^2 t)),
// through both dead centres, where it vanishes.
TEST(SliderCrankVelocities, TheSliderFollowsTheClosedFormThroughBothDeadCentres) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    const double r = KJREF_SLIDER_CRANK, l = KJREF_SLIDER_ROD, w = 90.0;  // deg/s
    double worst = 0.0;
    for (int step = 0; step <= 360; step += 3) {
        const double crank = 90.0 + step;
        KJ_ASSERT_OK(kj_joint_set_drive(m, sc.ground_crank, crank));
        ASSERT_TRUE(solve(m).converged);
        EXPECT_EQ(solve_velocities(m, {w}).met, 1);
        const double t = crank * kDeg, s = std::sin(t), c = std::cos(t);
        const double expected = -r * (w * kDeg) * s * (1.0 + r * c / std::sqrt(l * l - r * r * s * s));
        worst = std::max({worst, std::abs(twist_of(m, sc.slider).linear.x - expected), std::abs(rate_of(m, sc.slider_track) - expected)});
        kj_vec3 pin{};
        KJ_ASSERT_OK(kj_body_get_point_velocity(m, sc.crank, kj_vec3{r, 0, 0}, &pin));
        // The crank pin moves on its circle at r w, whatever the crank body's frame.
        EXPECT_NEAR(std::hypot(pin.x, pin.y), r * w * kDeg, 1e-9);
    }
    EXPECT_LT(worst, 1e-8) << "mm/s";
}

// The Delta's Jacobian (delta_closed_form.hpp) gives the platform velocity from the motor rates.
TEST(DeltaVelocities, ThePlatformVelocityIsTheDeltaJacobiansAlongTheTrajectory) {
    MechanismHandle m;
    kjref_delta19 delta{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &delta));
    const DeltaGeometry g = geometry();
    double worst = 0.0, worst_turn = 0.0;
    for (int k = 0; k < 200; k += 7) {
        double q[3];
        ASSERT_TRUE(solve_delta19_step(m, delta, k, q)) << "step " << k;
        const double rates[3] = {40.0 * std::sin(0.3 * k), -25.0, 10.0 + k * 0.1};
        const double tcp_rate = 12.0;
        const kj_velocity_report r = solve_velocities(m, {rates[0], rates[1], rates[2], tcp_rate});
        EXPECT_EQ(r.met, 1);
        const DeltaJacobian j = delta_jacobian(g, pose_of(m, delta.platform).position, q);
        const Vec3 expected = j.jx.partialPivLu().solve(Vec3(j.d.cwiseProduct(Vec3(rates[0], rates[1], rates[2]))));
        const kj_twist platform = twist_of(m, delta.platform);
        worst = std::max(worst, (to_eigen(platform.linear) - expected).norm());
        EXPECT_LT(to_eigen(platform.angular).norm(), 1e-9) << "the parallelograms keep the platform's orientation";
        worst_turn = std::max(worst_turn, std::abs(to_eigen(twist_of(m, delta.tcp).angular).z() - tcp_rate));
    }
    EXPECT_LT(worst, 1e-8) << "mm/s";
    EXPECT_LT(worst_turn, 1e-9) << "deg/s";
}

// The platform's drive Jacobian against the Delta's (J_x^-1 D, each motor's column), the tool's
// rotation moving the platform not at all; and its inverse use against the closed-form inverse
// kinematics differentiated: q_i' = s_i . p' / (s_i . E_i'), the tool's rate (which moves no
// platform point) the least norm's zero.
TEST(DeltaDriveJacobian, ThePlatformsJacobianAndItsInverseAreTheDeltas) {
    MechanismHandle m;
    kjref_delta19 delta{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &delta));
    const DeltaGeometry g = geometry();
    double worst_column = 0.0, worst_rate = 0.0;
    for (int k = 0; k < 200; k += 11) {
        double q[3];
        ASSERT_TRUE(solve_delta19_step(m, delta, k, q)) << "step " << k;
        double jacobian[12];
        int32_t columns = 0;
        KJ_ASSERT_OK(kj_mechanism_get_point_jacobian(m, delta.platform, kj_vec3{0, 0, 0}, jacobian, 12, &columns));
        ASSERT_EQ(columns, 4);
        const DeltaJacobian j = delta_jacobian(g, pose_of(m, delta.platform).position, q);
        for (int c = 0; c < 4; ++c) {
            const Vec3 column(jacobian[c], jacobian[4 + c], jacobian[8 + c]);
            const Vec3 expected = c < 3 ? Vec3(j.jx.partialPivLu().solve(Vec3(j.d.cwiseProduct(Vec3::Unit(c))))) : Vec3::Zero();
            worst_column = std::max(worst_column, (column - expected).norm());
        }
        const Vec3 wanted(120.0 * std::cos(0.1 * k), -80.0, 35.0);  // mm/s
        double rates[4];
        int32_t reachable = 0;
        KJ_ASSERT_OK(
            kj_mechanism_drive_rates_for_point_velocity(m, delta.platform, kj_vec3{0, 0, 0}, to_abi(wanted), rates, 4, &reachable));
        EXPECT_EQ(reachable, 1);
        for (int i = 0; i < 3; ++i) worst_rate = std::max(worst_rate, std::abs(rates[i] - j.jx.row(i).dot(wanted) / j.d(i)));
        EXPECT_NEAR(rates[3], 0.0, 1e-9) << "the tool's turn moves no platform point";
    }
    EXPECT_LT(worst_column, 1e-9) << "mm/s per deg/s";
    EXPECT_LT(worst_rate, 1e-8) << "deg/s";
}

// The Jacobian is the velocities' own map: its product with rates is the velocity solved for them;
// a coupler point's velocity off its path cannot be had, and the least-squares rate is the one whose
// velocity is the wanted one's projection on the path.
TEST(FourbarDriveJacobian, TheJacobianMapsRatesToVelocitiesAndAPathOffVelocityIsUnreachable) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, 75.0));
    ASSERT_TRUE(solve(m).converged);
    const kj_vec3 point{30.0, 20.0, 0.0};
    double body[6], column[3];
    int32_t columns = 0;
    KJ_ASSERT_OK(kj_mechanism_get_body_jacobian(m, fb.coupler, body, 6, &columns));
    KJ_ASSERT_OK(kj_mechanism_get_point_jacobian(m, fb.coupler, point, column, 3, &columns));
    EXPECT_EQ(kj_body_get_velocity(m, fb.coupler, nullptr), KJ_ERROR_NULL_POINTER);
    solve_velocities(m, {7.0});
    const kj_twist twist = twist_of(m, fb.coupler);
    kj_vec3 velocity{};
    KJ_ASSERT_OK(kj_body_get_point_velocity(m, fb.coupler, point, &velocity));
    for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(7.0 * body[r], (&twist.linear.x)[r], 1e-9);
        EXPECT_NEAR(7.0 * body[3 + r], (&twist.angular.x)[r], 1e-9);
        EXPECT_NEAR(7.0 * column[r], (&velocity.x)[r], 1e-9);
    }
    double rate = 0.0;
    int32_t reachable = -1;
    KJ_ASSERT_OK(kj_mechanism_drive_rates_for_point_velocity(m, fb.coupler, point, velocity, &rate, 1, &reachable));
    EXPECT_EQ(reachable, 1);
    EXPECT_NEAR(rate, 7.0, 1e-9);
    const Vec3 along = to_eigen(velocity).normalized(), across = Vec3::UnitZ().cross(along);
    KJ_ASSERT_OK(
        kj_mechanism_drive_rates_for_point_velocity(m, fb.coupler, point, to_abi(10.0 * along + 25.0 * across), &rate, 1, &reachable));
    EXPECT_EQ(reachable, 0);
    EXPECT_NEAR(rate * to_eigen(velocity).norm() / 7.0, 10.0, 1e-9) << "the least-squares rate: the projection on the path";
    // Refused: short buffers, a body out of range, a NaN point; the count alone.
    EXPECT_EQ(kj_mechanism_get_point_jacobian(m, fb.coupler, point, column, 2, &columns), KJ_ERROR_CAPACITY);
    EXPECT_EQ(kj_mechanism_get_body_jacobian(m, 99, body, 6, &columns), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_EQ(kj_mechanism_get_point_jacobian(m, fb.coupler, kj_vec3{NAN, 0, 0}, column, 3, &columns), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_drive_rates_for_point_velocity(m, fb.coupler, point, kj_vec3{INFINITY, 0, 0}, &rate, 1, &reachable),
              KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_drive_rates_for_point_velocity(m, fb.coupler, point, velocity, &rate, 0, &reachable), KJ_ERROR_CAPACITY);
    columns = 0;
    KJ_ASSERT_OK(kj_mechanism_get_body_jacobian(m, fb.coupler, nullptr, 0, &columns));
    EXPECT_EQ(columns, 1);
    // The velocities read back are still the ones solved for 7 deg/s.
    EXPECT_EQ(std::memcmp(&twist, &static_cast<const kj_twist&>(twist_of(m, fb.coupler)), sizeof twist), 0);
}

// A gear's driven joint turns at its ratio: the coupling row holds velocities as it holds values.
TEST(CouplingVelocities, AGearedJointTurnsAtItsRatio) {
    MechanismHandle m;
    const int32_t a = add_body(m, "a", Vec3(0, 0, 0)), b = add_body(m, "b", Vec3(100, 0, 0));
    const int32_t ja = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, -1, a, Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 1)));
    const int32_t jb = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, -1, b, Vec3(100, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 1)));
    kj_coupling_def gear{};
    KJ_ASSERT_OK(kj_coupling_def_init(&gear, sizeof gear));
    gear.type = KJ_COUPLING_GEAR;
    gear.joint_a = ja;
    gear.joint_b = jb;
    gear.ratio = -2.5;
    int32_t id = -1;
    KJ_ASSERT_OK(kj_mechanism_add_coupling(m, &gear, &id));
    KJ_ASSERT_OK(kj_joint_set_drive(m, ja, 10.0));
    ASSERT_TRUE(solve(m).converged);
    EXPECT_EQ(solve_velocities(m, {8.0}).met, 1);
    EXPECT_NEAR(rate_of(m, jb), -20.0, 1e-9);
    EXPECT_NEAR(twist_of(m, b).angular.z, -20.0, 1e-9);
}

// A rocker held at its limit makes the four-bar rigid: it stays still, and the crank's rate cannot
// be had, which the report says.
TEST(LimitVelocities, AJointHeldAtItsLimitStaysStillAndTheMissIsSaid) {
    MechanismHandle m;
    kjref_fourbar fb{};
    ASSERT_TRUE(hold_rocker_at_its_limit(m, fb)) << "the crank's travel never carried the rocker to its limit";
    const kj_velocity_report r = solve_velocities(m, {30.0});
    EXPECT_EQ(r.met, 0);
    EXPECT_GT(r.residual, 1e-3);
    EXPECT_NEAR(rate_of(m, fb.rocker_ground), 0.0, 1e-9);
}

// Central differences of position solves: every body's origin velocity and angular velocity (deg/s)
// from the poses with the drives at -h q' and +h q' (h in s); false where a solve does not close.
bool central_difference(kj_mechanism_id m, const std::vector<int>& drives, const std::vector<double>& rates, double h,
                        std::vector<Vec3>& linear, std::vector<Vec3>& angular) {
    int32_t bodies = 0;
    kj_mechanism_body_count(m, &bodies);
    std::vector<BodyPose> poses[2];
    for (int side = 0; side < 2; ++side) {
        for (size_t d = 0; d < drives.size(); ++d) kj_joint_set_drive(m, drives[d], (side == 0 ? -h : h) * rates[d]);
        if (!solve(m).converged) return false;
        for (int32_t b = 0; b < bodies; ++b) poses[side].push_back(pose_of(m, b));
    }
    linear.clear();
    angular.clear();
    for (int32_t b = 0; b < bodies; ++b) {
        linear.push_back((poses[1][b].position - poses[0][b].position) / (2 * h));
        const Eigen::AngleAxisd turn(poses[1][b].rotation * poses[0][b].rotation.conjugate());
        angular.push_back(turn.axis() * turn.angle() / (2 * h) / kDeg);
    }
    return true;
}

// Random chains: every body's velocity against central differences of position solves. The
// tolerance comes from the step: the differences at h and 2h tell their own truncation error
// (a third of their gap, as it grows with h^2), beside the solves' own error over 2h.
TEST(RandomChainVelocities, EveryBodyMovesAsCentralDifferencesOfPositionSolves) {
    int compared = 0;
    for (uint64_t seed = 0; seed < 80; ++seed) {
        const kjrandom::Chain chain = kjrandom::generate_chain(seed);
        const kj_mechanism_id m = kjrandom::build_mechanism(chain);
        if (m == KJ_NULL_MECHANISM) continue;
        kjrandom::Random random(seed + 17);
        std::vector<double> rates;
        for (size_t d = 0; d < chain.drives.size(); ++d) rates.push_back(random.uniform(-20.0, 20.0));
        std::vector<kj_twist> twists;
        kj_velocity_report r{};
        if (solve(m).converged) {
            r = solve_velocities(m, rates);
            int32_t count = 0;
            KJ_ASSERT_OK(kj_mechanism_get_body_velocities(m, nullptr, 0, &count));
            twists.resize(count);
            KJ_ASSERT_OK(kj_mechanism_get_body_velocities(m, twists.data(), count, &count));
        }
        const double h = 1e-4;  // s
        std::vector<Vec3> linear, angular, linear_2h, angular_2h;
        const bool closed = r.met == 1 && central_difference(m, chain.drives, rates, h, linear, angular) &&
                            central_difference(m, chain.drives, rates, 2 * h, linear_2h, angular_2h);
        kj_mechanism_destroy(m);
        if (!closed) continue;
        ++compared;
        // A pose whose rows close to 1e-10 mm can sit 1e-8 mm off along a poorly conditioned motion
        // (random chains near a toggle): two such poses over 2h.
        const double solve_noise = 2 * 1e-8 / (2 * h);
        for (size_t b = 0; b < twists.size(); ++b) {
            const double linear_tolerance = 2 * (linear_2h[b] - linear[b]).norm() / 3 + solve_noise + 1e-9 * linear[b].norm();
            const double angular_tolerance = 2 * (angular_2h[b] - angular[b]).norm() / 3 + solve_noise + 1e-9 * angular[b].norm();
            EXPECT_LT((to_eigen(twists[b].linear) - linear[b]).norm(), linear_tolerance) << "seed " << seed << " body " << b;
            EXPECT_LT((to_eigen(twists[b].angular) - angular[b]).norm(), angular_tolerance) << "seed " << seed << " body " << b;
        }
    }
    EXPECT_GE(compared, 40) << "too few chains closed to compare";
}

// Refused input says why and changes nothing; velocities of an earlier state are refused too.
TEST(VelocityInput, BadInputIsRefusedAndChangesNothing) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    const double rate = 10.0;
    kj_twist t{};
    EXPECT_EQ(kj_mechanism_solve_velocities(m, &rate, 1, nullptr), KJ_ERROR_INVALID_STATE) << "before any solve";
    EXPECT_EQ(kj_body_get_velocity(m, sc.crank, &t), KJ_ERROR_INVALID_STATE) << kj_last_error_message();
    ASSERT_TRUE(solve(m).converged);
    const std::vector<kj_pose> before = all_poses(m);
    const double two[2] = {1.0, 2.0}, nan = NAN, huge = INFINITY;
    EXPECT_EQ(kj_mechanism_solve_velocities(m, two, 2, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("1 active"), std::string::npos) << kj_last_error_message();
    EXPECT_EQ(kj_mechanism_solve_velocities(m, nullptr, 1, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_solve_velocities(m, &nan, 1, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_solve_velocities(m, &huge, 1, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_solve_velocities(m, &rate, -1, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_solve_velocities(KJ_NULL_MECHANISM, &rate, 1, nullptr), KJ_ERROR_INVALID_HANDLE);
    EXPECT_TRUE(same_bits(before, all_poses(m)));
    EXPECT_EQ(kj_body_get_velocity(m, sc.crank, &t), KJ_ERROR_INVALID_STATE) << "no velocities were stored";

    KJ_ASSERT_OK(kj_mechanism_solve_velocities(m, &rate, 1, nullptr));
    EXPECT_EQ(kj_body_get_velocity(m, 99, &t), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_EQ(kj_body_get_velocity(m, sc.crank, nullptr), KJ_ERROR_NULL_POINTER);
    std::vector<kj_twist> short_buffer(1);
    int32_t count = 0;
    EXPECT_EQ(kj_mechanism_get_body_velocities(m, short_buffer.data(), 1, &count), KJ_ERROR_CAPACITY);
    EXPECT_EQ(kj_mechanism_get_body_velocities(m, nullptr, 0, &count), KJ_OK);
    EXPECT_EQ(count, 4);
    double r = 0.0;
    EXPECT_EQ(kj_joint_get_rate(m, sc.rod_slider, &r), KJ_OK) << "a revolute pin has a value and so a rate";
    KJ_ASSERT_OK(kj_body_get_velocity(m, sc.crank, &t));
    EXPECT_NEAR(t.angular.z, rate, 1e-9);

    // A later edit of the state: those velocities are of an earlier pose.
    KJ_ASSERT_OK(kj_joint_set_drive(m, sc.ground_crank, 100.0));
    EXPECT_EQ(kj_body_get_velocity(m, sc.crank, &t), KJ_ERROR_INVALID_STATE);
    EXPECT_NE(std::string(kj_last_error_message()).find("earlier state"), std::string::npos) << kj_last_error_message();
}

// A second read-out of the same pose uses the factorization at hand and gives the same bits.
TEST(VelocityReuse, TheSamePoseAnswersTheSameWithoutAFactorization) {
    MechanismHandle m;
    kjref_delta19 delta{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &delta));
    KJ_ASSERT_OK(kj_joint_set_drive(m, delta.motor[0], 10.0));
    ASSERT_TRUE(solve(m).converged);
    const std::vector<double> rates = {5.0, -3.0, 2.0, 1.0};
    solve_velocities(m, rates);
    const kj_twist first = twist_of(m, delta.platform);
    const kj_velocity_report again = solve_velocities(m, rates);
    EXPECT_EQ(again.factorized, 0);
    const kj_twist second = twist_of(m, delta.platform);
    EXPECT_EQ(std::memcmp(&first, &second, sizeof first), 0);
}

}  // namespace

// A refused change leaves the mechanism as it was, velocities and accelerations included: each
// call below fails its checks, after which the motion read-outs still answer, the same bits.
TEST(VelocityInput, ARefusedChangeLeavesTheMotionReadable) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 0, &fb));
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, 70.0));
    ASSERT_TRUE(solve(m).converged);
    const double rate = 30.0, acceleration = 5.0;
    KJ_ASSERT_OK(kj_mechanism_solve_velocities(m, &rate, 1, nullptr));
    KJ_ASSERT_OK(kj_mechanism_solve_accelerations(m, &acceleration, 1, nullptr));
    kj_twist velocity{}, accel{};
    KJ_ASSERT_OK(kj_body_get_velocity(m, fb.rocker, &velocity));
    KJ_ASSERT_OK(kj_body_get_acceleration(m, fb.rocker, &accel));

    kj_coupling_def coupling;
    kj_coupling_def_init(&coupling, sizeof coupling);
    coupling.joint_a = -1;
    coupling.joint_b = fb.rocker_ground;
    kj_joint_def joint;
    kj_joint_def_init(&joint, sizeof joint);
    joint.body_a = fb.crank;
    joint.body_b = fb.crank;  // a joint joins two bodies
    kj_body_def body;
    kj_body_def_init(&body, sizeof body);
    body.pose.position.x = NAN;
    kj_pose pose{};
    pose.rotation = {0, 0, 0, 0};  // no rotation
    kj_solver_settings settings;
    kj_solver_settings_init(&settings, sizeof settings);
    kj_mechanism_get_solver_settings(m, &settings);
    settings.max_iterations = 0;
    int32_t out = -1;
    const std::pair<const char*, kj_status> refused[] = {
        {"add_coupling", kj_mechanism_add_coupling(m, &coupling, &out)},
        {"add_joint", kj_mechanism_add_joint(m, &joint, &out)},
        {"add_body", kj_mechanism_add_body(m, &body, &out)},
        {"set_limits", kj_joint_set_limits(m, fb.rocker_ground, 1, 10.0, -10.0)},
        {"set_pose", kj_body_set_pose(m, fb.coupler, &pose)},
        {"set_fixed", kj_body_set_fixed(m, 99, 1)},
        {"set_settings", kj_mechanism_set_solver_settings(m, &settings)},
    };
    for (const auto& [call, status] : refused) {
        EXPECT_NE(status, KJ_OK) << call;
    }
    kj_twist velocity_after{}, accel_after{};
    KJ_ASSERT_OK(kj_body_get_velocity(m, fb.rocker, &velocity_after));
    KJ_ASSERT_OK(kj_body_get_acceleration(m, fb.rocker, &accel_after));
    EXPECT_EQ(std::memcmp(&velocity, &velocity_after, sizeof velocity), 0);
    EXPECT_EQ(std::memcmp(&accel, &accel_after, sizeof accel), 0);
}
