// Inputs that once gave a wrong answer without saying so: a forward step that
// left its assembly branch while reporting converged, and inverse solves that
// stopped short of exactly reachable targets.
#include "support.hpp"

#include <fstream>
#include <sstream>
#include <string>

#ifndef KJ_REGRESSIONS_DIR
#error "KJ_REGRESSIONS_DIR must name tests/regressions"
#endif

namespace kjtest {
namespace {

kj_mechanism_id load_regression(const std::string& file) {
    std::ifstream in(std::string(KJ_REGRESSIONS_DIR) + "/" + file);
    EXPECT_TRUE(in) << file;
    std::stringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char error[512];
    EXPECT_EQ(kj_mechanism_load_json(text.data(), text.size(), &m, error, sizeof error), KJ_OK) << error;
    return m;
}

// Moves body 1 by 1e-9 mm along each axis: a pose set by the caller voids the motion history.
void void_motion_history(kj_mechanism_id m) {
    kj_pose p{};
    EXPECT_EQ(kj_body_get_pose(m, 1, &p), KJ_OK);
    p.position.x += 1e-9;
    p.position.y += 1e-9;
    p.position.z += 1e-9;
    EXPECT_EQ(kj_body_set_pose(m, 1, &p), KJ_OK) << kj_last_error_message();
}

struct BranchJumpRun {
    std::vector<kj_pose> poses;
    kj_solve_report last{};
};

// The drive schedule of the reproduction; `nudge` voids the motion history
// before the last solve.
BranchJumpRun run_branch_jump(bool nudge) {
    const kj_mechanism_id m = load_regression("predictor_branch_jump.json");
    int32_t t2 = -1, t3 = -1;
    EXPECT_EQ(kj_mechanism_find_joint(m, "t2", &t2), KJ_OK);
    EXPECT_EQ(kj_mechanism_find_joint(m, "t3", &t3), KJ_OK);
    const double schedule[4][2] = {{0, 0}, {-1.5724, -0.1246}, {-3.7547, -2.7080}, {-5.9957, -7.3524}};
    BranchJumpRun run;
    for (int k = 0; k < 4; ++k) {
        if (nudge && k == 3) {
            void_motion_history(m);
        }
        EXPECT_EQ(kj_joint_set_drive(m, t2, schedule[k][0]), KJ_OK);
        EXPECT_EQ(kj_joint_set_drive(m, t3, schedule[k][1]), KJ_OK);
        run.last = solve(m);
        EXPECT_TRUE(run.last.converged) << "step " << k;
    }
    run.poses = all_poses(m);
    kj_mechanism_destroy(m);
    return run;
}

TEST(CorrectnessRegressions, PredictedStepStaysOnTheBranchOfAStepWithoutHistory) {
    const BranchJumpRun predicted = run_branch_jump(false);
    const BranchJumpRun nudged = run_branch_jump(true);
    ASSERT_EQ(predicted.poses.size(), nudged.poses.size());
    double worst = 0;
    for (size_t b = 0; b < predicted.poses.size(); ++b) {
        worst = std::max(worst, (to_eigen(predicted.poses[b].position) - to_eigen(nudged.poses[b].position)).norm());
    }
    // The nudge is 1.7e-9 mm: both runs close the same root, so they agree far
    // below a branch gap.
    EXPECT_LT(worst, 1e-6) << "the predicted step left the branch the history-free step follows";
}

// The second reproduction: one drive that sweeps out, turns back at 9.92 deg
// and sweeps back; `nudge` voids the motion history before the solve just
// after the turn. Both runs must end on the branch they started on.
std::vector<kj_pose> run_turning_drive(bool nudge) {
    const kj_mechanism_id m = load_regression("predictor_branch_jump_2.json");
    int32_t t3 = -1;
    EXPECT_EQ(kj_mechanism_find_joint(m, "t3", &t3), KJ_OK);
    const double path[] = {0,
                           -1.3686595777,
                           -1.7020382685,
                           -0.7502250258,
                           1.5013928052,
                           4.8201485703,
                           7.291726408,
                           9.0495392605,
                           9.9215201583,
                           9.8223135357,
                           8.7616304282,
                           6.8432978885,
                           4.2550956714,
                           1.250375043,
                           -1.8767410065,
                           -4.8201485703,
                           -7.291726408,
                           -9.0495392605,
                           -9.9215201583,
                           -9.8223135357};
    for (double drive : path) {
        if (nudge && drive == 6.8432978885) {
            void_motion_history(m);
        }
        EXPECT_EQ(kj_joint_set_drive(m, t3, drive), KJ_OK);
        EXPECT_TRUE(solve(m).converged) << "at " << drive;
    }
    std::vector<kj_pose> poses = all_poses(m);
    kj_mechanism_destroy(m);
    return poses;
}

TEST(CorrectnessRegressions, DriveThatTurnsBackKeepsTheBranchOfAStepWithoutHistory) {
    const std::vector<kj_pose> predicted = run_turning_drive(false);
    const std::vector<kj_pose> nudged = run_turning_drive(true);
    ASSERT_EQ(predicted.size(), nudged.size());
    double worst = 0;
    for (size_t b = 0; b < predicted.size(); ++b) {
        worst = std::max(worst, (to_eigen(predicted[b].position) - to_eigen(nudged[b].position)).norm());
    }
    EXPECT_LT(worst, 1e-6) << "the run with motion history left the branch the history-free run follows";
}

struct SliderCrank {
    MechanismHandle m;
    kjref_slidercrank s{};
    SliderCrank() { EXPECT_EQ(kjref_build_slidercrank(m, &s), KJ_OK) << kj_last_error_message(); }
    Vec3 slider_at(double crank_deg) {
        EXPECT_EQ(kj_joint_set_drive(m, s.ground_crank, crank_deg), KJ_OK) << kj_last_error_message();
        EXPECT_TRUE(solve(m).converged);
        return pose_of(m, s.slider).position;
    }
};

// The slider at crank c is also where it stands at 360 - c: the inverse may
// answer either, and must call it reachable. (Not from dead centre itself:
// there the distance is stationary in the crank.)
void expect_inverse_reaches(double from_deg, double target_crank_deg) {
    SliderCrank sc;
    const Vec3 target = sc.slider_at(target_crank_deg);
    KJ_ASSERT_OK(kj_joint_set_drive(sc.m, sc.s.ground_crank, from_deg));
    ASSERT_TRUE(solve(sc.m).converged);
    double crank = NAN;
    int32_t reachable = 0;
    KJ_ASSERT_OK(kj_mechanism_solve_inverse(sc.m, sc.s.slider, kj_vec3{0, 0, 0}, kj_vec3{target.x(), target.y(), target.z()}, &crank, 1,
                                            &reachable));
    EXPECT_EQ(reachable, 1) << "from " << from_deg << " deg to the slider at crank " << target_crank_deg << ": answered " << crank;
    const double mirrored = 360.0 - target_crank_deg;
    const double error = std::min(std::abs(wrap_deg(crank - target_crank_deg)), std::abs(wrap_deg(crank - mirrored)));
    // Near dead centre (180 deg) the crank is determined only to the square root
    // of the tolerance.
    const bool near_dead_centre = std::abs(wrap_deg(target_crank_deg - 180.0)) < 10.0;
    EXPECT_LT(error, near_dead_centre ? 1e-3 : 1e-9) << "answered " << crank;

    // drive_to_position moves the mechanism there and says the same.
    KJ_ASSERT_OK(
        kj_mechanism_drive_to_position(sc.m, sc.s.slider, kj_vec3{0, 0, 0}, kj_vec3{target.x(), target.y(), target.z()}, &reachable));
    EXPECT_EQ(reachable, 1);
    EXPECT_LT((pose_of(sc.m, sc.s.slider).position - target).norm(), 1e-8);
}

TEST(CorrectnessRegressions, InverseReachesSliderNearDeadCentreFromAssembledPose) {
    expect_inverse_reaches(90.0, 185.0);
    expect_inverse_reaches(90.0, 175.0);
    expect_inverse_reaches(90.0, 180.0);  // dead centre itself
}

TEST(CorrectnessRegressions, InverseReachesSliderAcrossItsStroke) {
    for (double target = 100.0; target < 360.0; target += 20.0) expect_inverse_reaches(90.0, target);
}

}  // namespace
}  // namespace kjtest
