// The State is the mechanism's whole live state: a restored copy solves exactly as the state it was,
// even when the drives and the targets changed in between (the solver caches keyed to the rows and
// targets see the change).
#include "model/error.hpp"
#include "model/joint_values.hpp"
#include "model/mechanism.hpp"
#include "slider_crank.hpp"
#include "solve/inverse.hpp"
#include "solve/motion_predictor.hpp"
#include "solve/solver.hpp"
#include "solve/solver_workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace kj {
namespace {

// Bit for bit, coordinate by coordinate: a Pose has padding between its position and its rotation.
bool same_poses(const State& a, const State& b) {
    if (a.poses().size() != b.poses().size()) return false;
    for (size_t i = 0; i < a.poses().size(); ++i) {
        const Pose &p = a.poses()[i], &q = b.poses()[i];
        if (std::memcmp(p.position.data(), q.position.data(), 3 * sizeof(double)) != 0 ||
            std::memcmp(p.rotation.coeffs().data(), q.rotation.coeffs().data(), 4 * sizeof(double)) != 0)
            return false;
    }
    return true;
}

TEST(State, ARestoredStateSolvesAsTheStateItWasAfterTheDrivesChanged) {
    SliderCrank s;
    s.m.set_drive(s.crank_pivot, 120.0);
    ASSERT_TRUE(solve(s.m.model(), s.m.mutable_state(), s.workspaces).converged);
    State driven;
    driven = s.m.state();

    // In between: the drive cleared and the crank moved by hand, solved without it.
    s.m.clear_drive(s.crank_pivot);
    Pose turned = s.m.state().poses()[s.crank];
    turned.rotation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())) * turned.rotation;
    s.m.set_body_pose(s.crank, turned);
    solve(s.m.model(), s.m.mutable_state(), s.workspaces);

    s.m.mutable_state().restore(driven);
    EXPECT_TRUE(same_poses(s.m.state(), driven));
    EXPECT_TRUE(s.m.state().joint_states()[s.crank_pivot].driven);
    s.m.set_drive(s.crank_pivot, 150.0);
    ASSERT_TRUE(solve(s.m.model(), s.m.mutable_state(), s.workspaces).converged);

    // The same drive change on a mechanism that never left the driven state.
    SliderCrank reference;
    reference.m.set_drive(reference.crank_pivot, 120.0);
    ASSERT_TRUE(solve(reference.m.model(), reference.m.mutable_state(), reference.workspaces).converged);
    reference.m.set_drive(reference.crank_pivot, 150.0);
    ASSERT_TRUE(solve(reference.m.model(), reference.m.mutable_state(), reference.workspaces).converged);
    const double expected = joint_value(reference.m.model(), reference.m.state(), reference.crank_pivot);
    EXPECT_NEAR(joint_value(s.m.model(), s.m.state(), s.crank_pivot) * kDegPerRad, 150.0, 1e-9);
    EXPECT_NEAR(joint_value(s.m.model(), s.m.state(), s.crank_pivot), expected, 1e-12);
    for (size_t b = 0; b < reference.m.state().poses().size(); ++b) {
        EXPECT_LT((s.m.state().poses()[b].position - reference.m.state().poses()[b].position).norm(), 1e-9) << "body " << b;
    }
}

TEST(State, RestoringMovesTheVersionsOnlyWhenDrivesOrTargetsDiffer) {
    SliderCrank s;
    s.m.set_drive(s.crank_pivot, 100.0);
    State saved;
    saved = s.m.state();
    const unsigned rows = rows_version(s.m.model(), s.m.state()), targets = s.m.state().targets_version();
    s.m.mutable_state().restore(saved);
    EXPECT_EQ(rows_version(s.m.model(), s.m.state()), rows) << "nothing changed: the caches stay valid";
    EXPECT_EQ(s.m.state().targets_version(), targets);

    s.m.clear_drive(s.crank_pivot);
    Target target;
    target.body = s.crank;
    target.local_point = Vec3(0, 50, 0);
    target.world_point = Vec3(-10, 40, 0);
    s.m.set_target(target);
    const unsigned rows_after = rows_version(s.m.model(), s.m.state()), targets_after = s.m.state().targets_version();
    s.m.mutable_state().restore(saved);
    EXPECT_GT(rows_version(s.m.model(), s.m.state()), rows_after);
    EXPECT_GT(s.m.state().targets_version(), targets_after);
    EXPECT_TRUE(s.m.state().targets().empty());
    EXPECT_TRUE(s.m.state().joint_states()[s.crank_pivot].driven);
}

// The predictor's history is part of the State: a trajectory continued from a restored State takes
// the steps it took from where it was saved (bit for bit too: the twin tests below).
TEST(State, ATrajectoryContinuedFromARestoredStateTakesTheSameSteps) {
    SliderCrank s;
    auto step = [&](int k) {
        s.m.set_drive(s.crank_pivot, 90.0 + 4.0 * k);
        ASSERT_TRUE(solve(s.m.model(), s.m.mutable_state(), s.workspaces).converged) << "step " << k;
    };
    for (int k = 1; k <= 10; ++k) step(k);
    State saved;
    saved = s.m.state();
    std::vector<State> first;
    for (int k = 11; k <= 20; ++k) {
        step(k);
        first.emplace_back();
        first.back() = s.m.state();
    }
    s.m.mutable_state().restore(saved);
    for (int k = 11; k <= 20; ++k) {
        step(k);
        for (size_t b = 0; b < s.m.state().poses().size(); ++b) {
            EXPECT_LT((s.m.state().poses()[b].position - first[k - 11].poses()[b].position).norm(), 1e-10) << "step " << k;
        }
        EXPECT_EQ(s.m.state().report().iterations, first[k - 11].report().iterations) << "step " << k;
    }
    // Without the history the same steps start from the last pose alone: more iterations.
    s.m.mutable_state().restore(saved);
    MotionPredictor::forget(s.m.mutable_state());
    int without = 0, with = 0;
    for (int k = 11; k <= 20; ++k) {
        step(k);
        without += s.m.state().report().iterations;
        with += first[k - 11].report().iterations;
    }
    EXPECT_GT(without, with) << "the history did nothing: the test above could not fail";
}

// Every variable a solve reads back, bit for bit: poses, joint coordinates with their turns and drive
// state, and the report (the timing apart).
void expect_same_continuation(const Mechanism& a, const Mechanism& b, int step) {
    EXPECT_TRUE(same_poses(a.state(), b.state())) << "step " << step;
    for (size_t s = 0; s < a.state().joint_states().size(); ++s) {
        const JointState &p = a.state().joint_states()[s], &q = b.state().joint_states()[s];
        EXPECT_EQ(std::memcmp(&p.value, &q.value, sizeof(double)), 0) << "step " << step << " slot " << s;
        EXPECT_EQ(std::memcmp(&p.drive_request, &q.drive_request, sizeof(double)), 0) << "step " << step << " slot " << s;
        EXPECT_EQ(p.limit_active, q.limit_active) << "step " << step << " slot " << s;
    }
    const SolveReport &p = a.state().report(), &q = b.state().report();
    EXPECT_EQ(p.iterations, q.iterations) << "step " << step;
    EXPECT_EQ(p.factorizations, q.factorizations) << "step " << step;
    EXPECT_EQ(p.substeps, q.substeps) << "step " << step;
    EXPECT_EQ(std::memcmp(&p.residual_mm, &q.residual_mm, sizeof(double)), 0) << "step " << step;
    EXPECT_EQ(std::memcmp(&p.singularity_measure, &q.singularity_measure, sizeof(double)), 0) << "step " << step;
}

// The slider's target for tracked step k: back and forth along the track, so that the predictor is
// refused at every turn and the solves start from the last pose and its linearization.
Target slider_target(int k) {
    Target target;
    target.body = 2;  // the slider
    target.world_point = Vec3(std::sqrt(150.0 * 150.0 - 50.0 * 50.0) + 12.0 * std::sin(0.9 * k), 0, 0);
    return target;
}

// Two twins take the same steps; one of them leaves after step 10 (`detour`) and is restored to the
// State it saved there. From then on the two solve bit for bit alike: nothing a later solve reads
// lives outside the State, and the restored twin's caches cannot stand in for its state.
template <class Step, class Detour>
void expect_twins_agree_after_a_detour(Step step, Detour detour, bool (*met)(const SolveReport&)) {
    SliderCrank stayed, left;
    for (int k = 1; k <= 10; ++k) {
        step(stayed, k);
        step(left, k);
    }
    State saved;
    saved = left.m.state();
    detour(left);
    left.m.mutable_state().restore(saved);
    for (int k = 11; k <= 30; ++k) {
        step(stayed, k);
        step(left, k);
        ASSERT_TRUE(met(stayed.m.state().report())) << "step " << k;
        expect_same_continuation(stayed.m, left.m, k);
    }
}

// A detour that touches everything the solvers cache: other drives, a pose moved by hand, an inverse
// query, tracked solves towards other targets.
TEST(State, ATwinRestoredAfterADetourContinuesBitForBitForward) {
    const auto step = [](SliderCrank& s, int k) {
        s.m.set_drive(s.crank_pivot, 90.0 + 7.0 * std::sin(0.8 * k) + 2.0 * k);
        solve(s.m.model(), s.m.mutable_state(), s.workspaces);
    };
    const auto detour = [](SliderCrank& s) {
        s.m.set_drive(s.crank_pivot, 200.0);
        solve(s.m.model(), s.m.mutable_state(), s.workspaces);
        Target far = slider_target(3);
        far.world_point.x() -= 25.0;
        s.m.set_target(far);
        solve(s.m.model(), s.m.mutable_state(), s.workspaces);
        std::vector<double> values;
        query_inverse(s.m.model(), s.m.mutable_state(), s.workspaces, slider_target(7), values);
        s.m.clear_target(2);
        Pose turned = s.m.state().poses()[s.crank];
        turned.rotation = Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())) * turned.rotation;
        s.m.set_body_pose(s.crank, turned);
    };
    expect_twins_agree_after_a_detour(step, detour, [](const SolveReport& r) { return r.converged; });
}

// Tracked solves elsewhere that keep the targets' rows (only the point moves): nothing but the State
// tells the restored twin's caches from the other's. (Before the state epoch, the restored twin
// reused its inverse workspace's factorization of the detour.)
TEST(State, ATwinRestoredAfterADetourContinuesBitForBitTracking) {
    const auto step = [](SliderCrank& s, int k) {
        if (k == 1) s.m.set_drive(s.crank_pivot, 90.0);
        s.m.set_target(slider_target(k));
        solve(s.m.model(), s.m.mutable_state(), s.workspaces);
    };
    const auto detour = [](SliderCrank& s) {
        for (int k = 1; k <= 3; ++k) {
            Target far = slider_target(k);
            far.world_point.x() -= 10.0 * k;
            s.m.set_target(far);
            solve(s.m.model(), s.m.mutable_state(), s.workspaces);
        }
    };
    expect_twins_agree_after_a_detour(step, detour, [](const SolveReport& r) { return r.reachable; });
}

// A read-out reuses the linearization of the state as it is; once the state is restored (even to
// itself) or edited, that linearization belongs to another state and is made again. The one made
// again is the one a fresh mechanism in that state makes, bit for bit.
TEST(State, AfterARestoreTheLinearizationIsMadeAgainNeverReused) {
    SliderCrank s;
    s.m.set_drive(s.crank_pivot, 120.0);
    ASSERT_TRUE(solve(s.m.model(), s.m.mutable_state(), s.workspaces).converged);
    bool made = false;
    const Linearization& first = current_linearization(s.m.model(), s.m.mutable_state(), s.workspaces, &made);
    EXPECT_TRUE(made) << "a solve's last factorization is of an iterate before its end, never current";
    const double rcond = first.tracking_rcond;
    EXPECT_TRUE(first.factorization_is_current(s.m.state()));
    current_linearization(s.m.model(), s.m.mutable_state(), s.workspaces, &made);
    EXPECT_FALSE(made) << "nothing changed: the current linearization serves again";

    State saved;
    saved = s.m.state();
    State elsewhere = saved;
    elsewhere.mutable_poses()[s.crank].rotation = Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ())) * elsewhere.poses()[s.crank].rotation;
    s.m.mutable_state().restore(elsewhere);
    EXPECT_FALSE(s.workspaces.forward(s.m.model(), s.m.mutable_state()).linearization.factorization_is_current(s.m.state()))
        << "another state's factorization";
    s.m.mutable_state().restore(saved);
    EXPECT_FALSE(s.workspaces.forward(s.m.model(), s.m.mutable_state()).linearization.factorization_is_current(s.m.state()));
    const Linearization& again = current_linearization(s.m.model(), s.m.mutable_state(), s.workspaces, &made);
    EXPECT_TRUE(made);
    EXPECT_EQ(std::memcmp(&again.tracking_rcond, &rcond, sizeof(double)), 0);

    // An edit of the state moves it too.
    s.m.set_drive(s.crank_pivot, 121.0);
    EXPECT_FALSE(s.workspaces.forward(s.m.model(), s.m.mutable_state()).linearization.factorization_is_current(s.m.state()));

    // A solve that starts closed (the drive met) factorizes nothing itself: its singularity measure is
    // the state's own linearization, the one a read-out would use, and equal to a fresh mechanism's.
    s.m.set_drive(s.crank_pivot, 120.0);
    s.m.mutable_state().restore(saved);
    solve(s.m.model(), s.m.mutable_state(), s.workspaces);
    SliderCrank fresh;
    fresh.m.set_drive(fresh.crank_pivot, 120.0);
    solve(fresh.m.model(), fresh.m.mutable_state(), fresh.workspaces);
    fresh.m.mutable_state().restore(saved);
    solve(fresh.m.model(), fresh.m.mutable_state(), fresh.workspaces);
    EXPECT_EQ(s.m.state().report().iterations, 0);
    EXPECT_EQ(std::memcmp(&s.m.state().report().singularity_measure, &fresh.m.state().report().singularity_measure, sizeof(double)), 0);
    EXPECT_NEAR(s.m.state().report().singularity_measure, std::sqrt(rcond), 0.0);
}

TEST(State, AStateOfAnotherTopologyIsRefused) {
    SliderCrank s;
    State saved;
    saved = s.m.state();
    s.m.add_body("extra", Pose{}, false);
    EXPECT_THROW(s.m.mutable_state().restore(saved), Error);
    EXPECT_EQ(s.m.state().poses().size(), 4u);
}

}  // namespace
}  // namespace kj
