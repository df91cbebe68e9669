// Accelerations against closed forms (the four-bar's loop equation differentiated twice, the
// slider-crank's slider) and against central differences of velocity solves along a drive trajectory,
// on random chains nobody designed and on rigs that hold every joint type and coupling; held limits
// and refused input.
#include "../random/chain_mechanism.hpp"
#include "fourbar_closed_form.hpp"
#include "motion_support.hpp"

#include <algorithm>
#include <string>

using namespace kjtest;

namespace {

class FourbarAccelerationsTest : public ::testing::TestWithParam<int> {};

// Over a full crank turn on each branch, the crank speeding up: the rocker's and the coupler's
// angular accelerations, as the bodies' and as the rocker joint's, equal the loop equation's second
// derivatives.
TEST_P(FourbarAccelerationsTest, AngularAccelerationsFollowTheLoopEquationOverAFullTurn) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, GetParam(), &fb));
    const double sign = branch_sign(fb.rocker_angle_deg);
    const double crank_rate = 30.0, crank_acceleration = 50.0;  // deg/s, deg/s^2
    double worst = 0.0, largest = 0.0;
    for (int step = 0; step <= 360; step += 5) {
        const double crank = 60.0 + step;
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, crank));
        ASSERT_TRUE(solve(m).converged);
        ASSERT_EQ(solve_velocities(m, {crank_rate}).met, 1);
        const kj_velocity_report r = solve_accelerations(m, {crank_acceleration});
        EXPECT_EQ(r.met, 1) << "crank " << crank;
        const double t2 = crank * kDeg, t4 = freudenstein_rocker_deg(crank, sign) * kDeg;
        const double t3 = fourbar_coupler_angle(t2, t4);
        const double w2 = crank_rate * kDeg;
        const double w3 = fourbar_coupler_rate(t2, t3, t4, w2), w4 = fourbar_rocker_rate(t2, t3, t4, w2);
        const FourbarAccelerations expected = fourbar_accelerations(t2, t3, t4, w2, w3, w4, crank_acceleration * kDeg);
        const double rocker = expected.rocker / kDeg, coupler = expected.coupler / kDeg;
        largest = std::max({largest, std::abs(rocker), std::abs(coupler)});
        worst = std::max({worst, std::abs(acceleration_of(m, fb.rocker).angular.z - rocker),
                          std::abs(joint_acceleration_of(m, fb.rocker_ground) - rocker),
                          std::abs(acceleration_of(m, fb.coupler).angular.z - coupler),
                          std::abs(acceleration_of(m, fb.crank).angular.z - crank_acceleration)});
        EXPECT_NEAR(acceleration_of(m, fb.coupler).linear.z, 0.0, 1e-9) << "planar: nothing leaves the plane";
        EXPECT_NEAR(joint_acceleration_of(m, fb.ground_crank), crank_acceleration, 1e-9);
    }
    EXPECT_GT(largest, 10.0) << "deg/s^2: the velocity terms are not negligible here";
    EXPECT_LT(worst, 1e-7) << "deg/s^2";
}

INSTANTIATE_TEST_SUITE_P(BothAssemblyBranches, FourbarAccelerationsTest, ::testing::Values(1, 0));

// The slider at x = r cos t + S, S = sqrt(l^2 - r^2 sin^2 t): x'' = x_tt w^2 + x_t a, with
// x_t = -r s - r^2 s c / S and x_tt = -r c - r^2 (c^2 - s^2) / S - r^4 s^2 c^2 / S^3; through both
// dead centres. The crank pin's acceleration has its tangential part r a and its centripetal r w^2.
TEST(SliderCrankAccelerations, TheSliderFollowsTheClosedFormThroughBothDeadCentres) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    const double r = KJREF_SLIDER_CRANK, l = KJREF_SLIDER_ROD, w = 90.0, a = -40.0;  // deg/s, deg/s^2
    double worst = 0.0;
    for (int step = 0; step <= 360; step += 3) {
        const double crank = 90.0 + step;
        KJ_ASSERT_OK(kj_joint_set_drive(m, sc.ground_crank, crank));
        ASSERT_TRUE(solve(m).converged);
        ASSERT_EQ(solve_velocities(m, {w}).met, 1);
        EXPECT_EQ(solve_accelerations(m, {a}).met, 1);
        const double t = crank * kDeg, s = std::sin(t), c = std::cos(t), root = std::sqrt(l * l - r * r * s * s);
        const double x_t = -r * s - r * r * s * c / root;
        const double x_tt = -r * c - r * r * (c * c - s * s) / root - std::pow(r, 4) * s * s * c * c / std::pow(root, 3);
        const double expected = x_tt * (w * kDeg) * (w * kDeg) + x_t * (a * kDeg);
        worst = std::max({worst, std::abs(acceleration_of(m, sc.slider).linear.x - expected),
                          std::abs(joint_acceleration_of(m, sc.slider_track) - expected)});
        kj_vec3 pin{};
        KJ_ASSERT_OK(kj_body_get_point_acceleration(m, sc.crank, kj_vec3{r, 0, 0}, &pin));
        EXPECT_NEAR(std::hypot(pin.x, pin.y), r * std::hypot(a * kDeg, (w * kDeg) * (w * kDeg)), 1e-8);
    }
    EXPECT_LT(worst, 1e-8) << "mm/s^2";
}

// The differenced velocities against the accelerations, each body and coordinate: the tolerance is
// the differences' own truncation error (at h and 2h it grows with h^2: a third of their gap) beside
// what the velocity solves' own error makes over 2h.
void expect_near_differences(const Motion& accelerations, const Motion& at_h, const Motion& at_2h, double h, const std::string& what) {
    double scale = 1.0;
    for (const Vec3& v : at_h.linear) scale = std::max(scale, v.norm());
    for (const Vec3& v : at_h.angular) scale = std::max(scale, v.norm());
    const double solve_noise = 1e-9 * scale / h;
    const auto tolerance = [&](double gap, double size) { return 2.0 * gap / 3.0 + solve_noise + 1e-8 * size; };
    for (size_t b = 0; b < accelerations.linear.size(); ++b) {
        EXPECT_LT((accelerations.linear[b] - at_h.linear[b]).norm(),
                  tolerance((at_2h.linear[b] - at_h.linear[b]).norm(), at_h.linear[b].norm()))
            << what << " body " << b << " linear";
        EXPECT_LT((accelerations.angular[b] - at_h.angular[b]).norm(),
                  tolerance((at_2h.angular[b] - at_h.angular[b]).norm(), at_h.angular[b].norm()))
            << what << " body " << b << " angular";
    }
    for (size_t c = 0; c < accelerations.coordinates.size(); ++c) {
        EXPECT_LT(std::abs(accelerations.coordinates[c] - at_h.coordinates[c]),
                  tolerance(std::abs(at_2h.coordinates[c] - at_h.coordinates[c]), std::abs(at_h.coordinates[c])))
            << what << " coordinate " << c;
    }
}

// One mechanism along q0 + w t + a t^2 / 2: false where it does not close or the rates are not met.
bool compare_with_differences(kj_mechanism_id m, const std::vector<Coordinate>& drives, const std::vector<double>& q0,
                              const std::vector<double>& w, const std::vector<double>& a, const std::vector<Coordinate>& read,
                              const std::string& what) {
    const double h = 1e-3;  // s
    Motion accelerations, at_h, at_2h;
    if (!accelerations_at_start(m, drives, q0, w, a, read, accelerations)) return false;
    if (!differenced_accelerations(m, drives, q0, w, a, h, read, at_h) ||
        !differenced_accelerations(m, drives, q0, w, a, 2 * h, read, at_2h))
        return false;
    expect_near_differences(accelerations, at_h, at_2h, h, what);
    return true;
}

// Random chains (revolute, prismatic, spherical and universal joints in loops): every body's and
// every driven coordinate's acceleration against the differenced velocities.
TEST(RandomChainAccelerations, EveryBodyAcceleratesAsDifferencesOfVelocitySolves) {
    int compared = 0;
    for (uint64_t seed = 0; seed < 60; ++seed) {
        const kjrandom::Chain chain = kjrandom::generate_chain(seed);
        const kj_mechanism_id m = kjrandom::build_mechanism(chain);
        if (m == KJ_NULL_MECHANISM) continue;
        kjrandom::Random random(seed + 29);
        std::vector<double> q0, w, a;
        std::vector<Coordinate> read;
        for (int d : chain.drives) {
            q0.push_back(0.0);
            w.push_back(random.uniform(-20.0, 20.0));
            a.push_back(random.uniform(-30.0, 30.0));
            read.push_back(Coordinate{d, -1});
        }
        std::vector<Coordinate> drives;
        for (int d : chain.drives) drives.push_back(Coordinate{d, -1});
        if (compare_with_differences(m, drives, q0, w, a, read, "seed " + std::to_string(seed))) ++compared;
        kj_mechanism_destroy(m);
    }
    EXPECT_GE(compared, 30) << "too few chains closed to compare";
}

// A rig: a mechanism, its drives with where they start, and the coordinates to compare.
struct Rig {
    std::string name;
    std::vector<Coordinate> drives;
    std::vector<double> q0;
    std::vector<Coordinate> read;
};

// The joint types the random chains do not make, and the three couplings, each in a small mechanism
// whose drives determine it, tilted off the axes so that no term vanishes by symmetry.
Rig build_rig(kj_mechanism_id m, int which) {
    const Vec3 n = Vec3(0.2, -0.3, 0.93).normalized();  // a tilted axis
    Rig rig;
    if (which == 0) {
        // A screw jack along n: the shaft turns (revolute, driven), the platform slides (prismatic), the thread couples them.
        rig.name = "screw jack";
        const int32_t shaft = add_body(m, "shaft", Vec3::Zero());
        const int32_t platform = add_body(m, "platform", 50.0 * n);
        const int32_t crank = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, shaft, Vec3::Zero(), Vec3::Zero(), n));
        const int32_t slide = add_joint(m, joint_def(KJ_JOINT_PRISMATIC, KJ_WORLD, platform, Vec3(80, 0, 0) + 50.0 * n, Vec3(80, 0, 0), n));
        kj_joint_def screw = joint_def(KJ_JOINT_SCREW, shaft, platform, 50.0 * n, Vec3::Zero(), n);
        screw.lead = 6.0;
        const int32_t thread = add_joint(m, screw);
        rig.drives = {{crank}};
        rig.q0 = {20.0};
        rig.read = {{crank}, {slide}, {thread}};
    } else if (which == 1) {
        // A Scotch yoke: the crank's pin on a point-on-line joint along the yoke's slot (y), the yoke on a prismatic joint (x).
        rig.name = "scotch yoke";
        const double r = 40.0;
        const int32_t crank = add_body(m, "crank", Vec3::Zero());
        const int32_t yoke = add_body(m, "yoke", Vec3(r, 0, 0));
        const int32_t motor = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, crank, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()));
        const int32_t track = add_joint(m, joint_def(KJ_JOINT_PRISMATIC, KJ_WORLD, yoke, Vec3(r, 0, 0), Vec3::Zero(), Vec3::UnitX()));
        const int32_t pin = add_joint(m, joint_def(KJ_JOINT_POINT_ON_LINE, yoke, crank, Vec3::Zero(), Vec3(r, 0, 0), Vec3::UnitY()));
        rig.drives = {{motor}};
        rig.q0 = {35.0};
        rig.read = {{motor}, {track}, {pin}};
    } else if (which == 2) {
        // A follower on a prismatic joint along x whose face (a point-in-plane joint, normal x) a
        // tilted crank's tip, off its plane, pushes.
        rig.name = "point-in-plane follower";
        const double r = 40.0;
        const int32_t crank = add_body(m, "crank", Vec3::Zero());
        const Vec3 tip(r, 0, 15);
        const int32_t follower = add_body(m, "follower", tip);
        const int32_t motor = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, crank, Vec3::Zero(), Vec3::Zero(), n));
        const int32_t track = add_joint(m, joint_def(KJ_JOINT_PRISMATIC, KJ_WORLD, follower, tip, Vec3::Zero(), Vec3::UnitX()));
        add_joint(m, joint_def(KJ_JOINT_POINT_IN_PLANE, follower, crank, Vec3::Zero(), tip, Vec3::UnitX()));
        rig.drives = {{motor}};
        rig.q0 = {10.0};
        rig.read = {{motor}, {track}};
    } else if (which == 3) {
        // A table on a planar joint (its turn driven) whose pin two rods (distance joints) hold.
        rig.name = "planar table on two rods";
        const int32_t table = add_body(m, "table", Vec3(0, 0, 0));
        const int32_t turn = add_joint(m, joint_def(KJ_JOINT_PLANAR, KJ_WORLD, table, Vec3::Zero(), Vec3(10, 5, 0), Vec3::UnitZ()));
        add_joint(m, joint_def(KJ_JOINT_DISTANCE, KJ_WORLD, table, Vec3(-60, -20, 0), Vec3(10, 5, 0), Vec3::UnitZ()));
        add_joint(m, joint_def(KJ_JOINT_DISTANCE, KJ_WORLD, table, Vec3(55, -35, 0), Vec3(-20, 0, 0), Vec3::UnitZ()));
        rig.drives = {{turn, 2}};
        rig.q0 = {15.0};
        rig.read = {{turn, 2}, {turn, 0}, {turn, 1}};
    } else {
        // A wheel (revolute, driven) geared to a second wheel, a rack on it (rack and pinion), and a
        // sleeve on a cylindrical joint along n whose turn is driven and whose slide follows the
        // wheel (a linear coupling to its slide coordinate).
        rig.name = "couplings and a cylindrical sleeve";
        const int32_t wheel = add_body(m, "wheel", Vec3::Zero());
        const int32_t gear = add_body(m, "gear", Vec3(60, 0, 0));
        const int32_t rack = add_body(m, "rack", Vec3(0, 40, 0));
        const int32_t sleeve = add_body(m, "sleeve", Vec3(0, 0, 30));
        const int32_t spin = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, wheel, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()));
        const int32_t mesh = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, gear, Vec3(60, 0, 0), Vec3::Zero(), Vec3::UnitZ()));
        const int32_t track = add_joint(m, joint_def(KJ_JOINT_PRISMATIC, KJ_WORLD, rack, Vec3(0, 40, 0), Vec3::Zero(), Vec3::UnitX()));
        const int32_t sleeve_joint = add_joint(m, joint_def(KJ_JOINT_CYLINDRICAL, KJ_WORLD, sleeve, Vec3(0, 0, 30), Vec3::Zero(), n));
        add_coupling(m, KJ_COUPLING_GEAR, spin, mesh, -0.5);
        add_coupling(m, KJ_COUPLING_RACK_AND_PINION, spin, track, 2.0 * M_PI * 20.0);
        add_coupling(m, KJ_COUPLING_LINEAR, spin, sleeve_joint, 0.25, 0.0, 1);  // mm of slide per degree
        rig.drives = {{spin}, {sleeve_joint, 0}};
        rig.q0 = {5.0, -12.0};
        rig.read = {{spin}, {mesh}, {track}, {sleeve_joint, 0}, {sleeve_joint, 1}};
    }
    return rig;
}

TEST(EveryJointTypeAccelerations, EachTypeAndCouplingAcceleratesAsDifferencesOfVelocitySolves) {
    for (int which = 0; which < 5; ++which) {
        MechanismHandle m;
        const Rig rig = build_rig(m, which);
        std::vector<double> w, a;
        for (size_t d = 0; d < rig.drives.size(); ++d) {
            w.push_back(d == 0 ? 60.0 : -25.0);
            a.push_back(d == 0 ? -80.0 : 45.0);
        }
        EXPECT_TRUE(compare_with_differences(m, rig.drives, rig.q0, w, a, rig.read, rig.name)) << rig.name << " did not close";
    }
}

// A joint held at its limit does not accelerate, and accelerations that would move it are said to miss.
TEST(LimitAccelerations, AJointHeldAtItsLimitDoesNotAccelerate) {
    MechanismHandle m;
    kjref_fourbar fb{};
    ASSERT_TRUE(hold_rocker_at_its_limit(m, fb)) << "the crank's travel never carried the rocker to its limit";
    solve_velocities(m, {30.0});
    const kj_velocity_report r = solve_accelerations(m, {20.0});
    EXPECT_EQ(r.met, 0);
    EXPECT_NEAR(joint_acceleration_of(m, fb.rocker_ground), 0.0, 1e-9);
}

// Refused input says why and changes nothing; accelerations of an earlier state or of other
// velocities are refused too.
TEST(AccelerationInput, BadInputIsRefusedAndStaleAccelerationsAreNotRead) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    const double acceleration = 10.0, rate = 5.0;
    kj_twist t{};
    EXPECT_EQ(kj_mechanism_solve_accelerations(m, &acceleration, 1, nullptr), KJ_ERROR_INVALID_STATE) << "before any solve";
    ASSERT_TRUE(solve(m).converged);
    EXPECT_EQ(kj_mechanism_solve_accelerations(m, &acceleration, 1, nullptr), KJ_ERROR_INVALID_STATE) << "before the velocities";
    EXPECT_NE(std::string(kj_last_error_message()).find("kj_mechanism_solve_velocities"), std::string::npos) << kj_last_error_message();
    KJ_ASSERT_OK(kj_mechanism_solve_velocities(m, &rate, 1, nullptr));
    const std::vector<kj_pose> before = all_poses(m);
    const double two[2] = {1.0, 2.0}, nan = NAN, huge = 1e300;
    EXPECT_EQ(kj_mechanism_solve_accelerations(m, two, 2, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("1 active"), std::string::npos) << kj_last_error_message();
    EXPECT_EQ(kj_mechanism_solve_accelerations(m, nullptr, 1, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_solve_accelerations(m, &nan, 1, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_solve_accelerations(m, &huge, 1, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_solve_accelerations(m, &acceleration, -1, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_solve_accelerations(KJ_NULL_MECHANISM, &acceleration, 1, nullptr), KJ_ERROR_INVALID_HANDLE);
    EXPECT_TRUE(same_bits(before, all_poses(m)));
    EXPECT_EQ(kj_body_get_acceleration(m, sc.crank, &t), KJ_ERROR_INVALID_STATE) << "none was stored";

    KJ_ASSERT_OK(kj_mechanism_solve_accelerations(m, &acceleration, 1, nullptr));
    KJ_ASSERT_OK(kj_body_get_acceleration(m, sc.crank, &t));
    EXPECT_NEAR(t.angular.z, acceleration, 1e-9);
    EXPECT_EQ(kj_body_get_acceleration(m, 99, &t), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_EQ(kj_body_get_acceleration(m, sc.crank, nullptr), KJ_ERROR_NULL_POINTER);
    std::vector<kj_twist> short_buffer(1);
    int32_t count = 0;
    EXPECT_EQ(kj_mechanism_get_body_accelerations(m, short_buffer.data(), 1, &count), KJ_ERROR_CAPACITY);
    EXPECT_EQ(kj_mechanism_get_body_accelerations(m, nullptr, 0, &count), KJ_OK);
    EXPECT_EQ(count, 4);
    double value = 0.0;
    EXPECT_EQ(kj_joint_get_coordinate_acceleration(m, sc.ground_crank, 3, &value), KJ_ERROR_OUT_OF_RANGE);
    kj_vec3 point{};
    EXPECT_EQ(kj_body_get_point_acceleration(m, sc.crank, kj_vec3{NAN, 0, 0}, &point), KJ_ERROR_INVALID_ARGUMENT);

    // New velocities: the accelerations were of the old ones.
    KJ_ASSERT_OK(kj_mechanism_solve_velocities(m, &rate, 1, nullptr));
    EXPECT_EQ(kj_body_get_acceleration(m, sc.crank, &t), KJ_ERROR_INVALID_STATE);
    KJ_ASSERT_OK(kj_mechanism_solve_accelerations(m, &acceleration, 1, nullptr));
    // A later edit of the state: those accelerations are of an earlier pose.
    KJ_ASSERT_OK(kj_joint_set_drive(m, sc.ground_crank, 100.0));
    EXPECT_EQ(kj_body_get_acceleration(m, sc.crank, &t), KJ_ERROR_INVALID_STATE);
    EXPECT_NE(std::string(kj_last_error_message()).find("earlier state"), std::string::npos) << kj_last_error_message();
    EXPECT_EQ(kj_joint_get_acceleration(m, sc.ground_crank, &value), KJ_ERROR_INVALID_STATE);
}

}  // namespace
