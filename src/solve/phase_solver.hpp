// One phase of a solve: damped Gauss-Newton on the rows weighted by its policy, reusing one
// factorization across iterations and steps (chord / modified Newton) while it keeps contracting.
#pragma once

#include "evaluation.hpp"

#include <vector>

namespace kj {

struct PhaseResult {
    bool structure_met = false;
    bool drives_met = false;
    bool targets_met = false;
    // With the contraction monitor on: Newton left its contraction region, so the root it would reach
    // need not be the one the start pose continues to. The caller restores and takes smaller steps.
    bool off_branch = false;
    double travelled = 0.0;  // sum of the accepted steps' norms (mm, rotations times the length scale)
    ResidualNorms norms;
};

// Deuflhard's error-oriented test: from a closed pose, each Newton step must be at most this share of
// the one before, so the steps sum to at most 4/3 of the first (the linearised response to the drive
// change) and the root reached is the one in the start's contraction ball.
constexpr double kMaxContraction = 0.25;
// A step (or a branch certificate's miss) below this share of the length scale is set by roundoff and
// conditioning, not by the distance to another branch.
constexpr double kJudgedStep = 1e-7;

// Holds every joint past a limit (passive ones; active ones too in inverse mode); true if any.
bool activate_violated_limits(const Model& model, State& state, double slack, bool include_driven);
bool any_limit_active(const State& state);
// Hold the limits recorded in `active`, or release them all with nullptr.
void set_limits_active(State& state, const std::vector<char>* active);

class PhaseSolver {
public:
    PhaseSolver(const Model& model, State& state, SolverWorkspace& ws, SolveReport& report);

    // iteration_limit 0: the settings' max_iterations. monitor_contraction: stop with off_branch as
    // soon as a step is clamped, rejected with a fresh factorization, or contracts less than kMaxContraction.
    PhaseResult run(Phase phase, int iteration_limit = 0, bool monitor_contraction = false);

    // Poses and joint states into ws.pass_start, for a pass kept only if it improves on its start;
    // restoring also drops the factorization, which belonged to the pass.
    void save_pass_start();
    void restore_pass_start();
    double tolerance() const { return tolerance_; }
    // How far past a limit (rad or mm) a joint may sit before it is held there: the tolerance in the
    // joint's own units.
    double limit_slack() const;
    // The normal equations of the rows last evaluated, factorized (damping raised until it succeeds).
    bool factorize(Phase phase);

    // The limits as an active set: runs `pass` (a PhaseResult()) again while it leaves joints past
    // their limits, each time holding those at them (the active joints too when include_driven), at
    // most once per joint and twice more; a pass that ends off its branch ends it at once.
    template <class Pass>
    PhaseResult with_active_limits(bool include_driven, Pass&& pass) {
        PhaseResult result;
        const int passes = 2 + static_cast<int>(state_.joint_states().size());  // each slot's limit taken at most once
        for (int p = 0; p < passes; ++p) {
            result = pass();
            if (result.off_branch) return result;
            if (!activate_violated_limits(model_, state_, limit_slack(), include_driven)) break;
            ws_.linearization.factored = false;
        }
        return result;
    }

private:
    bool met(const ResidualNorms& norms, const PhasePolicy& weights) const;
    double apply_increment();  // returns the scale the per-iteration caps applied (1: none)
    void restore_structure();
    void commit_values();

    const Model& model_;
    State& state_;
    SolverWorkspace& ws_;
    SolveReport& report_;
    double tolerance_;
};

}  // namespace kj
