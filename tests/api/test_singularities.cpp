// Singularity measures against closed forms: the four-bar's rocker, whose drive Jacobian is its
// angular velocity per crank rate (zero at the rocker's extremes, where the crank and the coupler
// line up), and the slider-crank driven at its slider, whose crank the slider stops determining at
// a dead centre; the joints and bodies each names; the reference trajectories away from both; and
// refused input.
#include "fourbar_closed_form.hpp"
#include "motion_support.hpp"

#include <algorithm>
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
