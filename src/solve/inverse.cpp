// Inverse mode. The active joints become outputs: their drive rows turn into soft holds at their
// current values (re-anchored every round, a proximal iteration), which settle any freedom the
// targets leave open without biasing the answer. Targets that cannot be met give way to the chain
// and the limits, as unreachable drives do in a forward solve.
#include "inverse.hpp"

#include "../model/error.hpp"
#include "../model/state_guard.hpp"
#include "drive_space_newton.hpp"
#include "phase_solver.hpp"
#include "solver.hpp"
#include "solver_workspace.hpp"

#include <algorithm>
#include <cmath>

namespace kj {

namespace {

constexpr int kProximalRounds = 4;
// The first round takes one step and re-anchors its holds, rather than converge onto its biased
// minimum only to re-anchor there (docs/performance.md, the tracked step). The later rounds run to
// convergence, so a hard target still gets every iteration it needs.
constexpr int kFirstRoundIterations = 1;

class InverseSolver {
public:
    InverseSolver(const Model& model, State& state, SolverWorkspace& ws, SolveReport& report)
        : model_(model), state_(state), ws_(ws), phase_(model, state, ws_, report) {}

    InverseOutcome run() {
        InverseOutcome outcome;
        release_active_joint_limits();
        save_start();
        PhaseResult result = with_limits(Phase::InverseTargets, kProximalRounds);
        // Where the point moves slowly per unit of drive, the rounds' holds stop short of the target.
        if (result.structure_met && !result.targets_met) result = refine_in_drive_space();
        if (!result.structure_met) {
            // The rounds bent the chain: Newton on the active joints from the closed start keeps it whole.
            restore_start();
            result = refine_in_drive_space();
        }
        if (!result.structure_met || !result.targets_met) {
            // Start again from the closed pose, limits and damping as they were, with compliant targets.
            restore_start();
            result = with_limits(Phase::InverseCompliantTargets, 1);
            if (!result.structure_met) result = with_limits(Phase::InverseProjection, 1);
            // The compliant minimum is biased by its soft targets: from there, Newton on the active
            // joints reaches a target the chain allows, and keeps the pose when it is out of reach.
            if (result.structure_met && !result.targets_met) result = refine_in_drive_space();
        }
        if (!result.structure_met) {
            restore_start();
            result.norms = evaluate_rows(model_, state_, ws_, Phase::InverseProjection);
        }
        outcome.chain_closed = result.norms.structural <= phase_.tolerance();
        outcome.target_distance_mm = result.norms.target;
        outcome.reachable = outcome.chain_closed && result.norms.target <= phase_.tolerance() && !active_joint_at_limit();
        release_active_joint_limits();  // forward solves never hold a driven joint by a limit row
        return outcome;
    }

private:
    PhaseResult with_limits(Phase phase, int rounds) {
        return phase_.with_active_limits(true, [&] {
            PhaseResult result;
            for (int round = 0; round < rounds; ++round) {
                hold_active_joints_where_they_are();
                result = phase_.run(phase, round == 0 && rounds > 1 ? kFirstRoundIterations : 0);
                // Each round's soft holds bias the pose a little; re-anchoring them removes it.
                if (result.structure_met && result.targets_met) break;
            }
            return result;
        });
    }

    // Newton on the active joints, then the proximal rounds from where it ended: each of its trials is
    // closed only to the tolerance, which can leave the point just outside it at an ill-conditioned pose,
    // and from that close the rounds' holds no longer bias the result.
    PhaseResult refine_in_drive_space() {
        const PhaseResult newton = drive_space_newton(model_, state_, ws_, phase_, Phase::InverseProjection);
        if (!newton.structure_met || newton.targets_met) return newton;
        phase_.save_pass_start();
        ws_.linearization.factored = false;
        const PhaseResult polished = with_limits(Phase::InverseTargets, kProximalRounds);
        if (polished.structure_met && polished.norms.target < newton.norms.target) return polished;
        phase_.restore_pass_start();
        return newton;
    }

    void save_start() {
        ws_.solve_start.save(state_);
        ws_.lambda = model_.settings().damping;
        ws_.linearization.begin_solve(model_, state_);
    }

    void restore_start() {
        ws_.solve_start.restore(state_);
        ws_.lambda = model_.settings().damping;
        ws_.linearization.factored = false;
    }

    void hold_active_joints_where_they_are() {
        const auto& states = state_.joint_states();
        for (size_t s = 0; s < states.size(); ++s) {
            if (states[s].driven) ws_.step_target[s] = states[s].value;
        }
    }

    void release_active_joint_limits() {
        const auto held = [](const JointState& joint_state) { return joint_state.driven && joint_state.limit_active; };
        const auto& states = state_.joint_states();
        if (std::none_of(states.begin(), states.end(), held)) return;  // the state, and its linearization, unchanged
        for (JointState& joint_state : state_.mutable_joint_states()) {
            if (held(joint_state)) joint_state.limit_active = false;
        }
        ws_.linearization.factored = false;
    }

    bool active_joint_at_limit() const {
        const auto& slots = model_.coordinate_slots();
        for (size_t s = 0; s < slots.size(); ++s) {
            const CoordinateSlot& slot = slots[s];
            const JointState& joint_state = state_.joint_states()[s];
            if (!joint_state.driven || !slot.use_limits) continue;
            if (joint_state.limit_active) return true;
            const double slack = limit_slack();
            if (joint_state.value <= slot.lower + slack || joint_state.value >= slot.upper - slack) return true;
        }
        return false;
    }

    double limit_slack() const { return phase_.limit_slack(); }

    const Model& model_;
    State& state_;
    SolverWorkspace& ws_;
    PhaseSolver phase_;
};

void require_inverse_inputs(const State& state) {
    if (!has_active_joint(state)) {
        throw Error(ErrorCode::InvalidState, "the mechanism has no active (driven) joint for inverse mode to move; set a drive first");
    }
    if (state.targets().empty()) throw Error(ErrorCode::InvalidState, "no target is set");
}

}  // namespace

std::vector<int> active_slots(const State& state) {
    std::vector<int> out;
    const auto& states = state.joint_states();
    for (size_t s = 0; s < states.size(); ++s) {
        if (states[s].driven) out.push_back(static_cast<int>(s));
    }
    return out;
}

bool has_active_joint(const State& state) {
    const auto& states = state.joint_states();
    return std::any_of(states.begin(), states.end(), [](const JointState& s) { return s.driven; });
}

InverseOutcome solve_inverse_in_place(const Model& model, State& state, Workspaces& workspaces, SolveReport& report) {
    require_inverse_inputs(state);
    return InverseSolver(model, state, workspaces.inverse(model, state), report).run();
}

InverseOutcome query_inverse(const Model& model, State& state, Workspaces& workspaces, const Target& target, std::vector<double>& values) {
    model.check_target(target);
    if (!has_active_joint(state)) {
        throw Error(ErrorCode::InvalidState, "the mechanism has no active (driven) joint for inverse mode to move; set a drive first");
    }
    // Everything an inverse solve touches is the State (the targets too): put back, whatever happens.
    const StateGuard guard(state);
    std::vector<Target> targets{target};
    state.mutable_targets(true).swap(targets);
    SolveReport scratch;
    const InverseOutcome outcome = InverseSolver(model, state, workspaces.inverse(model, state), scratch).run();
    values.clear();
    for (int s : active_slots(state)) values.push_back(state.joint_states()[s].value);
    return outcome;
}

const SolveReport& drive_to_position(const Model& model, State& state, Workspaces& workspaces, const Target& target) {
    model.check_target(target);
    if (!has_active_joint(state)) throw Error(ErrorCode::InvalidState, "the mechanism has no active (driven) joint; set a drive first");
    // The one target stands in for any tracked ones during this call; a failure changes nothing.
    StateGuard guard(state);
    std::vector<Target> targets{target};
    state.mutable_targets(true).swap(targets);
    solve(model, state, workspaces);
    state.mutable_targets(true).swap(targets);  // the tracked targets back, the drives where the target put them
    guard.keep();
    return state.report();
}

void adopt_active_values_as_drives(const Model& model, State& state) {
    const auto& slots = model.coordinate_slots();
    for (size_t s = 0; s < slots.size(); ++s) {
        JointState& joint_state = state.mutable_joint_states()[s];
        if (!joint_state.driven) continue;
        joint_state.drive_request = joint_state.value;
        joint_state.drive_request_as_given = joint_state.value * caller_unit(slots[s].quantity);
    }
}

}  // namespace kj
