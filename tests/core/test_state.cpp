// The State is the mechanism's whole live state: a restored copy solves exactly as the state it was,
// even when the drives and the targets changed in between (the solver caches keyed to the rows and
// targets see the change).
#include "model/error.hpp"
#include "model/mechanism.hpp"
#include "slider_crank.hpp"
#include "solve/motion_predictor.hpp"
#include "solve/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace kj {
namespace {

// Bit for bit, coordinate by coordinate: a Pose has padding between its position and its rotation.
bool same_poses(const State& a, const State& b) {
    if (a.poses.size() != b.poses.size()) return false;
    for (size_t i = 0; i < a.poses.size(); ++i) {
        const Pose &p = a.poses[i], &q = b.poses[i];
        if (std::memcmp(p.position.data(), q.position.data(), 3 * sizeof(double)) != 0 ||
            std::memcmp(p.rotation.coeffs().data(), q.rotation.coeffs().data(), 4 * sizeof(double)) != 0)
            return false;
    }
    return true;
}

TEST(State, ARestoredStateSolvesAsTheStateItWasAfterTheDrivesChanged) {
    SliderCrank s;
    s.m.set_drive(s.crank_pivot, 120.0);
    ASSERT_TRUE(solve(s.m, s.workspaces).converged);
    State driven;
    s.m.save_state(driven);

    // In between: the drive cleared and the crank moved by hand, solved without it.
    s.m.clear_drive(s.crank_pivot);
    Pose turned = s.m.poses()[s.crank];
    turned.rotation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())) * turned.rotation;
    s.m.set_body_pose(s.crank, turned);
    solve(s.m, s.workspaces);

    s.m.restore_state(driven);
    EXPECT_TRUE(same_poses(s.m.state(), driven));
    EXPECT_TRUE(s.m.joint_states()[s.crank_pivot].driven);
    s.m.set_drive(s.crank_pivot, 150.0);
    ASSERT_TRUE(solve(s.m, s.workspaces).converged);

    // The same drive change on a mechanism that never left the driven state.
    SliderCrank reference;
    reference.m.set_drive(reference.crank_pivot, 120.0);
    ASSERT_TRUE(solve(reference.m, reference.workspaces).converged);
    reference.m.set_drive(reference.crank_pivot, 150.0);
    ASSERT_TRUE(solve(reference.m, reference.workspaces).converged);
    const double expected = reference.m.joint_value(reference.crank_pivot);
    EXPECT_NEAR(s.m.joint_value(s.crank_pivot) * kDegPerRad, 150.0, 1e-9);
    EXPECT_NEAR(s.m.joint_value(s.crank_pivot), expected, 1e-12);
    for (size_t b = 0; b < reference.m.poses().size(); ++b) {
        EXPECT_LT((s.m.poses()[b].position - reference.m.poses()[b].position).norm(), 1e-9) << "body " << b;
    }
}

TEST(State, RestoringMovesTheVersionsOnlyWhenDrivesOrTargetsDiffer) {
    SliderCrank s;
    s.m.set_drive(s.crank_pivot, 100.0);
    State saved;
    s.m.save_state(saved);
    const unsigned rows = s.m.rows_version(), targets = s.m.targets_version();
    s.m.restore_state(saved);
    EXPECT_EQ(s.m.rows_version(), rows) << "nothing changed: the caches stay valid";
    EXPECT_EQ(s.m.targets_version(), targets);

    s.m.clear_drive(s.crank_pivot);
    Target target;
    target.body = s.crank;
    target.local_point = Vec3(0, 50, 0);
    target.world_point = Vec3(-10, 40, 0);
    s.m.set_target(target);
    const unsigned rows_after = s.m.rows_version(), targets_after = s.m.targets_version();
    s.m.restore_state(saved);
    EXPECT_GT(s.m.rows_version(), rows_after);
    EXPECT_GT(s.m.targets_version(), targets_after);
    EXPECT_TRUE(s.m.targets().empty());
    EXPECT_TRUE(s.m.joint_states()[s.crank_pivot].driven);
}

// The predictor's history is part of the State: a trajectory continued from a restored State takes
// the steps it took from where it was saved. (Not bit for bit: a step may reuse the factorization of
// an earlier one, which lives in the solver's workspace, not in the State.)
TEST(State, ATrajectoryContinuedFromARestoredStateTakesTheSameSteps) {
    SliderCrank s;
    auto step = [&](int k) {
        s.m.set_drive(s.crank_pivot, 90.0 + 4.0 * k);
        ASSERT_TRUE(solve(s.m, s.workspaces).converged) << "step " << k;
    };
    for (int k = 1; k <= 10; ++k) step(k);
    State saved;
    s.m.save_state(saved);
    std::vector<State> first;
    for (int k = 11; k <= 20; ++k) {
        step(k);
        first.emplace_back();
        s.m.save_state(first.back());
    }
    s.m.restore_state(saved);
    for (int k = 11; k <= 20; ++k) {
        step(k);
        for (size_t b = 0; b < s.m.poses().size(); ++b) {
            EXPECT_LT((s.m.poses()[b].position - first[k - 11].poses[b].position).norm(), 1e-10) << "step " << k;
        }
        EXPECT_EQ(s.m.report().iterations, first[k - 11].report.iterations) << "step " << k;
    }
    // Without the history the same steps start from the last pose alone: more iterations.
    s.m.restore_state(saved);
    MotionPredictor::forget(s.m);
    int without = 0, with = 0;
    for (int k = 11; k <= 20; ++k) {
        step(k);
        without += s.m.report().iterations;
        with += first[k - 11].report.iterations;
    }
    EXPECT_GT(without, with) << "the history did nothing: the test above could not fail";
}

TEST(State, AStateOfAnotherTopologyIsRefused) {
    SliderCrank s;
    State saved;
    s.m.save_state(saved);
    s.m.add_body("extra", Pose{}, false);
    EXPECT_THROW(s.m.restore_state(saved), Error);
    EXPECT_EQ(s.m.poses().size(), 4u);
}

}  // namespace
}  // namespace kj
