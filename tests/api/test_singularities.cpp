// Singularity measures against closed forms: the four-bar's rocker, whose drive Jacobian is its
// angular velocity per crank rate (zero at the rocker's extremes, where the crank and the coupler
// line up), and the slider-crank driven at its slider, whose crank the slider stops determining at
// a dead centre; the joints and bodies each names; the reference trajectories away from both; and
// refused input.
#include "delta_closed_form.hpp"
#include "fourbar_closed_form.hpp"
#include "motion_support.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <set>
#include <string>

using namespace kjtest;

namespace {

kj_singularity_report singularity_of(kj_mechanism_id m, int32_t body, int32_t with_orientation = 0) {
    kj_singularity_report r{};
    r.struct_size = sizeof r;
    EXPECT_EQ(kj_mechanism_get_singularity(m, body, kj_vec3{0, 0, 0}, with_orientation, &r), KJ_OK) << kj_last_error_message();
    return r;
}

std::set<int32_t> listed(const int32_t* indices, int32_t count) {
    return std::set<int32_t>(indices, indices + std::min<int32_t>(count, KJ_SINGULARITY_LISTED));
}

// The rocker's pose (with_orientation) moves at its angular velocity, so its drive Jacobian's one
// singular value is |rocker rate / crank rate| times a constant of the geometry: over a full turn
// the measure over the closed-form ratio stays that constant, and at the rocker's extremes (the
// crank in line with the coupler, sin(t2 - t3) = 0) it vanishes. The crank's constraint measure
// stays away from zero all the way (a crank-rocker never reaches a toggle of its own).
TEST(FourbarSingularity, TheRockersMeasureIsItsRateRatioAndVanishesAtItsExtremes) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    const double sign = branch_sign(fb.rocker_angle_deg);
    const auto rate_ratio = [&](double crank) {
        const double t2 = crank * kDeg, t4 = freudenstein_rocker_deg(crank, sign) * kDeg;
        return fourbar_rocker_rate(t2, fourbar_coupler_angle(t2, t4), t4, 1.0);
    };
    double lowest_constraint = 1e300, first_ratio = 0.0, worst_ratio_change = 0.0;
    std::vector<double> extremes;
    for (int step = 0; step < 360; ++step) {
        const double crank = 60.0 + step;
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, crank));
        const kj_solve_report solved = solve(m);
        ASSERT_TRUE(solved.converged);
        lowest_constraint = std::min(lowest_constraint, solved.constraint_singularity);
        const kj_singularity_report r = singularity_of(m, fb.rocker, 1);
        const double ratio = r.inverse_measure / std::abs(rate_ratio(crank));
        if (std::abs(rate_ratio(crank)) > 0.05) {
            if (first_ratio == 0.0) first_ratio = ratio;
            worst_ratio_change = std::max(worst_ratio_change, std::abs(ratio / first_ratio - 1.0));
        }
        EXPECT_EQ(r.inverse_drive_count, 1);
        EXPECT_EQ(r.inverse_drives[0], 0) << "the crank, the only active coordinate";
        if (rate_ratio(crank) * rate_ratio(crank + 1.0) < 0.0) {
            // Bisect the closed form for the extreme.
            double lo = crank, hi = crank + 1.0;
            for (int k = 0; k < 60; ++k) {
                const double mid = 0.5 * (lo + hi);
                (rate_ratio(lo) * rate_ratio(mid) <= 0.0 ? hi : lo) = mid;
            }
            extremes.push_back(0.5 * (lo + hi));
        }
    }
    EXPECT_LT(worst_ratio_change, 1e-8) << "the measure is the rate ratio times a constant";
    EXPECT_GT(lowest_constraint, 1e-3) << "the crank determines the four-bar all the way round";
    ASSERT_EQ(extremes.size(), 2u) << "a crank-rocker's rocker has two extremes per turn";
    for (double extreme : extremes) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, extreme));
        ASSERT_TRUE(solve(m).converged);
        EXPECT_LT(singularity_of(m, fb.rocker, 1).inverse_measure, 1e-8 * first_ratio) << "at the extreme " << extreme;
        KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, extreme + 1.0));
        ASSERT_TRUE(solve(m).converged);
        EXPECT_GT(singularity_of(m, fb.rocker, 1).inverse_measure, 1e-3 * first_ratio) << "a degree past it";
    }
}

// Driven at its slider, the slider-crank's crank is undetermined at the dead centre (t = 0, the
// crank in line with the rod): the constraint measure falls to zero there in proportion to the
// slider's motion per crank turn, x_t = -r s (1 + r c / S), and names the joints and bodies of the
// crank's free turn; the slider's own joint, driven, takes no part.
TEST(SliderCrankSingularity, DrivenAtTheSliderTheMeasureVanishesAtTheDeadCentre) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    const double r = KJREF_SLIDER_CRANK, l = KJREF_SLIDER_ROD;
    std::vector<double> estimates, measures, slopes;
    const std::vector<double> angles = {40.0, 20.0, 10.0, 4.0, 2.0, 1.0};
    for (double crank : angles) {
        KJ_ASSERT_OK(kj_joint_clear_drive(m, sc.slider_track));
        KJ_ASSERT_OK(kj_joint_set_drive(m, sc.ground_crank, crank));
        ASSERT_TRUE(solve(m).converged);
        // Hand the drive to the slider where it is.
        KJ_ASSERT_OK(kj_joint_clear_drive(m, sc.ground_crank));
        KJ_ASSERT_OK(kj_joint_set_drive(m, sc.slider_track, joint_value(m, sc.slider_track)));
        const kj_solve_report solved = solve(m);
        ASSERT_TRUE(solved.converged) << crank;
        const kj_singularity_report q = singularity_of(m, sc.slider);
        estimates.push_back(solved.constraint_singularity);
        measures.push_back(q.constraint_measure);
        const double t = crank * kDeg, s = std::sin(t), c = std::cos(t);
        slopes.push_back(std::abs(-r * s * (1.0 + r * c / std::sqrt(l * l - r * r * s * s))));
        if (crank <= 4.0) {
            // Near the dead centre the weakest direction is the crank's free turn (far from it, the
            // weakest direction moves the slider too).
            EXPECT_EQ(listed(q.constraint_joints, q.constraint_joint_count),
                      (std::set<int32_t>{sc.ground_crank, sc.crank_rod, sc.rod_slider}))
                << crank;
            EXPECT_EQ(listed(q.constraint_bodies, q.constraint_body_count), (std::set<int32_t>{sc.crank, sc.rod})) << crank;
        }
        EXPECT_GE(solved.constraint_singularity, q.constraint_measure * (1.0 - 1e-9)) << "the estimate never reads low";
    }
    for (size_t k = 1; k < measures.size(); ++k) EXPECT_LT(measures[k], measures[k - 1]) << angles[k];
    // Near the dead centre the measure is the slider's slope times a constant.
    const double near = measures[5] / slopes[5], nearer = measures[4] / slopes[4];
    EXPECT_NEAR(near / nearer, 1.0, 1e-3);
    EXPECT_LT(measures[5], 0.05 * measures[0]);
    EXPECT_LT(estimates[5], 1.01 * measures[5]) << "near a singularity the solve's estimate has converged";
}

// Validation names a pose near a constraint singularity: the slider-crank driven at its slider a
// hundredth of a degree from the dead centre gets the warning, its first joint and body ones of the
// crank's turn and its text naming the three joints; 40 degrees away, and the reference mechanisms
// at their assembled poses, get none.
TEST(SingularityValidation, APoseNearAConstraintSingularityIsNamed) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    const auto slider_driven_at = [&](double crank) {
        KJ_ASSERT_OK(kj_joint_clear_drive(m, sc.slider_track));
        KJ_ASSERT_OK(kj_joint_set_drive(m, sc.ground_crank, crank));
        ASSERT_TRUE(solve(m).converged);
        KJ_ASSERT_OK(kj_joint_clear_drive(m, sc.ground_crank));
        KJ_ASSERT_OK(kj_joint_set_drive(m, sc.slider_track, joint_value(m, sc.slider_track)));
    };
    slider_driven_at(40.0);
    EXPECT_FALSE(has_message(m, KJ_MESSAGE_NEAR_SINGULARITY));
    slider_driven_at(0.01);
    const kj_validation_report v = validate(m);
    bool found = false;
    for (int32_t i = 0; i < v.message_count; ++i) {
        kj_message msg{};
        msg.struct_size = sizeof msg;
        KJ_ASSERT_OK(kj_mechanism_get_message(m, i, &msg));
        if (msg.code != KJ_MESSAGE_NEAR_SINGULARITY) continue;
        found = true;
        EXPECT_EQ(msg.severity, KJ_SEVERITY_WARNING);
        EXPECT_TRUE(msg.joint == sc.ground_crank || msg.joint == sc.crank_rod || msg.joint == sc.rod_slider) << msg.joint;
        EXPECT_TRUE(msg.body == sc.crank || msg.body == sc.rod) << msg.body;
        const std::string text = msg.text;
        for (const char* name : {"ground_crank", "crank_rod", "rod_slider"}) EXPECT_NE(text.find(name), std::string::npos) << text;
        EXPECT_EQ(text.find("slider_track"), std::string::npos) << text;
    }
    EXPECT_TRUE(found) << "a hundredth of a degree from the dead centre";
    for (int which = 0; which < 2; ++which) {
        MechanismHandle r;
        if (which == 0) {
            kjref_fourbar fb{};
            KJ_ASSERT_OK(kjref_build_fourbar(r, 1, &fb));
        } else {
            kjref_delta19 delta{};
            KJ_ASSERT_OK(kjref_build_delta19(r, &delta));
        }
        EXPECT_FALSE(has_message(r, KJ_MESSAGE_NEAR_SINGULARITY)) << which;
    }
}

// delta19 along its reference trajectory: neither measure comes near zero, the solve's estimate is
// never below the full measure, and the platform's inverse measure names motors only.
TEST(DeltaSingularity, TheReferenceTrajectoryStaysAwayFromBothSingularities) {
    MechanismHandle m;
    kjref_delta19 delta{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &delta));
    double lowest_estimate = 1e300, lowest_inverse = 1e300;
    for (int k = 0; k < 200; k += 5) {
        double q[3], tcp = 0.0;
        kjref_delta19_forward_step(k, 0.0, q, &tcp);
        for (int i = 0; i < 3; ++i) KJ_ASSERT_OK(kj_joint_set_drive(m, delta.motor[i], q[i]));
        KJ_ASSERT_OK(kj_joint_set_drive(m, delta.tcp_rot, tcp));
        const kj_solve_report solved = solve(m);
        ASSERT_TRUE(solved.converged) << k;
        const kj_singularity_report r = singularity_of(m, delta.platform);
        EXPECT_GE(solved.constraint_singularity, r.constraint_measure * (1.0 - 1e-9)) << k;
        lowest_estimate = std::min(lowest_estimate, r.constraint_measure);
        lowest_inverse = std::min(lowest_inverse, r.inverse_measure);
        EXPECT_LE(r.inverse_drive_count, 3) << "the tool's turn does not move the platform";
    }
    EXPECT_GT(lowest_estimate, 1e-3);
    EXPECT_GT(lowest_inverse, 1e-2);
}

// The platform's inverse measure is the smallest singular value of the Delta's closed-form drive
// Jacobian J_x^-1 D times a constant (the units' scale): along the trajectory their ratio holds.
// Moving the platform to the edge of arm 0's reach, where the arm and its rods line up, the measure
// falls to zero and names motor 0.
TEST(DeltaSingularity, ThePlatformsMeasureIsTheDeltaJacobiansAndVanishesWithAnArmInLine) {
    MechanismHandle m;
    kjref_delta19 delta{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &delta));
    const DeltaGeometry g = geometry();
    const auto closed_form = [&](const double q[3]) {
        const DeltaJacobian j = delta_jacobian(g, delta_forward(g, q), q);
        const Eigen::Matrix3d p = j.jx.inverse() * j.d.asDiagonal();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(p.transpose() * p);
        return std::sqrt(eigen.eigenvalues()(0));
    };
    const auto drive = [&](const double q[3]) {
        for (int i = 0; i < 3; ++i) kj_joint_set_drive(m, delta.motor[i], q[i]);
        return solve(m).converged != 0;
    };
    double first = 0.0, worst = 0.0;
    for (int k = 0; k < 200; k += 10) {
        double q[3], tcp = 0.0;
        kjref_delta19_forward_step(k, 0.0, q, &tcp);
        ASSERT_TRUE(drive(q)) << k;
        const double ratio = singularity_of(m, delta.platform).inverse_measure / closed_form(q);
        if (first == 0.0) first = ratio;
        worst = std::max(worst, std::abs(ratio / first - 1.0));
    }
    EXPECT_LT(worst, 1e-6);

    // The platform moved away from arm 0 (along -x at the trajectory's height; motor 0's travel
    // widened past its 75 deg limit to get there) to the edge of arm 0's reach, where its inverse kinematics' two branches meet (K = R in
    // delta_inverse_deg: the arm and its rods in line), the motors set by the closed-form inverse kinematics.
    const double z = delta_forward(g, std::array<double, 3>{0.0, 0.0, 0.0}.data()).z();
    const auto reach = [&](double x) {
        const Vec3 d = Vec3(x, 0.0, z) + KJREF_DELTA_PLATFORM_RADIUS * g.u[0] - g.motor[0];
        const double K =
            (KJREF_DELTA_ARM_LENGTH * KJREF_DELTA_ARM_LENGTH + d.squaredNorm() - KJREF_DELTA_ROD_LENGTH * KJREF_DELTA_ROD_LENGTH) /
            (2 * KJREF_DELTA_ARM_LENGTH);
        return K / std::hypot(d.dot(g.u[0]), d.z()) - 1.0;
    };
    double lo = -600.0, hi = -700.0;
    ASSERT_LT(reach(lo), 0.0);
    ASSERT_GT(reach(hi), 0.0);
    for (int k = 0; k < 80; ++k) {
        const double mid = 0.5 * (lo + hi);
        (reach(mid) < 0.0 ? lo : hi) = mid;
    }
    const auto platform_at = [&](double x) {
        double q[3];
        for (int i = 0; i < 3; ++i) q[i] = delta_inverse_deg(g, i, Vec3(x, 0.0, z));
        return drive(q);
    };
    KJ_ASSERT_OK(kj_joint_set_limits(m, delta.motor[0], 1, -45.0, 135.0));
    int32_t active[8];
    int32_t active_count = 0;
    KJ_ASSERT_OK(kj_mechanism_get_active_joints(m, active, 8, &active_count));
    const int32_t motor_0 = static_cast<int32_t>(std::find(active, active + active_count, delta.motor[0]) - active);
    double last = 1e300;
    for (double x = 0.0; x >= lo + 20.0; x -= 20.0) {
        ASSERT_TRUE(platform_at(x)) << x;
        last = singularity_of(m, delta.platform).inverse_measure;
    }
    // The last stretch in small steps of the motors (their angles change ever faster per mm there:
    // as the square root of the gap), so that the solve follows the platform's branch.
    double from[3], to[3];
    for (int i = 0; i < 3; ++i) {
        from[i] = delta_inverse_deg(g, i, Vec3(lo + 20.0, 0.0, z));
        to[i] = delta_inverse_deg(g, i, Vec3(lo, 0.0, z));
    }
    for (int k = 1; k <= 200; ++k) {
        double q[3];
        for (int i = 0; i < 3; ++i) q[i] = from[i] + (to[i] - from[i]) * k / 200.0;
        ASSERT_TRUE(drive(q)) << k;
    }
    EXPECT_LT((pose_of(m, delta.platform).position - Vec3(lo, 0.0, z)).norm(), 1e-6) << "on the closed form's branch";
    const kj_singularity_report at = singularity_of(m, delta.platform);
    EXPECT_LT(at.inverse_measure, 1e-3 * last) << "at the edge of arm 0's reach, x = " << lo;
    ASSERT_GE(at.inverse_drive_count, 1);
    EXPECT_EQ(at.inverse_drives[0], motor_0) << "motor 0 loses the platform";
    EXPECT_EQ(at.inverse_drive_count, 1);
}

// A four-bar whose coupler is a rod between two spherical joints spins idly about the rod: the
// measure leaves that spin out and reads what the revolute coupler's four-bar reads, scaled alike.
TEST(IdleSpinSingularity, ARodsIdleSpinIsNoSingularity) {
    MechanismHandle m;
    const double a = KJREF_FOURBAR_CRANK, c = KJREF_FOURBAR_ROCKER, d = KJREF_FOURBAR_GROUND;
    const double t2 = 60.0 * kDeg, t4 = freudenstein_rocker_deg(60.0, 1.0) * kDeg;
    const Vec3 pin_a(a * std::cos(t2), a * std::sin(t2), 0.0), pin_b(d + c * std::cos(t4), c * std::sin(t4), 0.0);
    const int32_t crank = add_body(m, "crank", Vec3::Zero());
    const int32_t rod = add_body(m, "rod", pin_a);
    const int32_t rocker = add_body(m, "rocker", Vec3(d, 0, 0));
    const int32_t motor = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, crank, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()));
    add_joint(m, joint_def(KJ_JOINT_SPHERICAL, crank, rod, pin_a, Vec3::Zero(), Vec3::UnitZ()));
    add_joint(m, joint_def(KJ_JOINT_SPHERICAL, rod, rocker, pin_b - pin_a, pin_b - Vec3(d, 0, 0), Vec3::UnitZ()));
    add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, rocker, Vec3(d, 0, 0), Vec3::Zero(), Vec3::UnitZ()));
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_IDLE_SPIN, rod)) << "the rod spins idly";
    double lowest = 1e300;
    for (double crank_deg = 60.0; crank_deg < 420.0; crank_deg += 10.0) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, motor, crank_deg));
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged) << crank_deg;
        lowest = std::min(lowest, r.constraint_singularity);
        const kj_singularity_report q = singularity_of(m, rocker);
        EXPECT_GT(q.constraint_measure, 1e-3) << crank_deg;
        EXPECT_GE(r.constraint_singularity, q.constraint_measure * (1.0 - 1e-6)) << crank_deg;
    }
    EXPECT_GT(lowest, 1e-3);
}

// Refused input says why and changes nothing; a solve that factorized nothing says so (-1).
TEST(SingularityInput, BadInputIsRefusedAndNothingMeasuredReadsMinusOne) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    kj_singularity_report r{};
    r.struct_size = sizeof r;
    EXPECT_EQ(kj_mechanism_get_singularity(m, sc.crank, kj_vec3{0, 0, 0}, 0, &r), KJ_ERROR_INVALID_STATE) << "before any solve";
    ASSERT_TRUE(solve(m).converged);
    const std::vector<kj_pose> before = all_poses(m);
    EXPECT_EQ(kj_mechanism_get_singularity(m, sc.crank, kj_vec3{0, 0, 0}, 0, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_get_singularity(m, 99, kj_vec3{0, 0, 0}, 0, &r), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_EQ(kj_mechanism_get_singularity(m, sc.crank, kj_vec3{NAN, 0, 0}, 0, &r), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_get_singularity(KJ_NULL_MECHANISM, sc.crank, kj_vec3{0, 0, 0}, 0, &r), KJ_ERROR_INVALID_HANDLE);
    EXPECT_TRUE(same_bits(before, all_poses(m)));

    MechanismHandle still;
    add_body(still, "anvil", Vec3::Zero(), true);
    EXPECT_EQ(solve(still).constraint_singularity, -1.0) << "nothing moves: nothing measured";
}

}  // namespace
