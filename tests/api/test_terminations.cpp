// Each termination code from a case built for it (docs/solver.md, "Termination"): a budget that ran
// out says so, apart from drives that cannot be met and a chain that cannot close.
#include "editor_support.hpp"

#include <string>

using namespace kjtest;

namespace {

void set_budget(kj_mechanism_id m, int32_t iterations, int32_t substeps) {
    kj_solver_settings s;
    kj_solver_settings_init(&s, sizeof s);
    EXPECT_EQ(kj_mechanism_get_solver_settings(m, &s), KJ_OK);
    s.max_iterations = iterations;
    s.max_substeps = substeps;
    EXPECT_EQ(kj_mechanism_set_solver_settings(m, &s), KJ_OK) << kj_last_error_message();
}

}  // namespace

TEST(Terminations, BeforeAnySolveThereIsNone) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    kj_solve_report r{};
    r.struct_size = sizeof r;
    KJ_ASSERT_OK(kj_mechanism_get_solve_report(m, &r));
    EXPECT_EQ(r.termination, KJ_TERMINATION_NO_SOLVE);
    EXPECT_STREQ(kj_termination_string(r.termination), "no solve");
}

// One iteration and one sub-step for a 35 degree motor jump: the solve stops still closing in, and
// says the budget ran out; the default budget from there converges.
TEST(Terminations, ABudgetThatRanOutSaysSo) {
    MechanismHandle m;
    kjref_delta19 d{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    set_budget(m, 1, 1);
    KJ_ASSERT_OK(kj_joint_set_drive(m, d.motor[0], 35.0));
    const kj_solve_report spent = solve(m);
    EXPECT_FALSE(spent.converged);
    EXPECT_EQ(spent.termination, KJ_TERMINATION_BUDGET_SPENT);
    EXPECT_STREQ(kj_termination_string(spent.termination), "budget spent");
    set_budget(m, 50, 1000);
    const kj_solve_report more = solve(m);
    EXPECT_TRUE(more.converged);
    EXPECT_EQ(more.termination, KJ_TERMINATION_CONVERGED);
}

// A four-bar with a few iterations for a 90 degree crank jump in one sub-step: the same.
TEST(Terminations, AFourBarGivenTooFewIterationsSaysTheBudgetRanOut) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    set_budget(m, 3, 1);
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.ground_crank, 90.0));
    EXPECT_EQ(solve(m).termination, KJ_TERMINATION_BUDGET_SPENT);
}

// Two drives on a mechanism of mobility 1 that cannot both hold, with the whole budget: unreachable,
// not a budget that ran out.
TEST(Terminations, ConflictingDrivesAreUnreachableWithTheBudgetToSpare) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    KJ_ASSERT_OK(kj_joint_set_drive(m, fb.rocker_ground, 0.0));
    const kj_solve_report r = solve(m);
    EXPECT_EQ(r.termination, KJ_TERMINATION_UNREACHABLE);
    EXPECT_LT(r.structural_residual_mm, 1e-6);
}

// A gripper whose plunger is pinned beyond its links' reach: the chain cannot close.
TEST(Terminations, AChainThatCannotCloseFails) {
    MechanismHandle m;
    kjref_gripper g{};
    KJ_ASSERT_OK(kjref_build_gripper(m, &g));
    pin_plunger_beyond_reach(m, g, 200.0);
    const kj_solve_report r = solve(m);
    EXPECT_EQ(r.termination, KJ_TERMINATION_FAILED);
    EXPECT_GT(r.structural_residual_mm, 100.0);
}
