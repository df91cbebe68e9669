#include "phase_solver.hpp"

#include <algorithm>
#include <cmath>

namespace kj {

namespace {

constexpr double kMaxRotationPerIteration = 0.35;     // rad: keeps each iterate in its basin
constexpr double kMaxTranslationPerIteration = 0.35;  // times the length scale
constexpr double kRefactorContraction = 0.03;         // refactor unless an iteration shrinks the residual 30x (measured best on delta19)
constexpr double kMaxLambda = 1e8;
// Contraction is judged on steps above kJudgedStep of the length scale and kTailShare of the first
// step: below them roundoff and conditioning set the ratio. Such steps cannot carry the pose to
// another branch on their own, and the travel bound below keeps many of them from wandering there.
constexpr double kTailShare = 1e-3;
// With each step at most kMaxContraction of the one before, the steps sum to below this many first steps.
constexpr double kTravelBound = 1.0 / (1.0 - kMaxContraction);

// A phase whose last step still cut its residual to this share or less was closing in.
constexpr double kStillClosingIn = 0.5;

}  // namespace

PhaseSolver::PhaseSolver(const Model& model, State& state, SolverWorkspace& ws, SolveReport& report)
    : model_(model), state_(state), ws_(ws), report_(report), tolerance_(ws.tolerance(model.settings())) {}

PhaseResult PhaseSolver::run(Phase phase, int iteration_limit, bool monitor_contraction) {
    const PhasePolicy& weights = policy(phase);
    PhaseResult result;
    double last_step = -1.0, last_fresh_step = -1.0, first_step = -1.0;  // accepted steps' norms
    ResidualNorms norms = evaluate_rows(model_, state_, ws_, phase);
    const int max_iterations =
        iteration_limit > 0 ? std::min(iteration_limit, model_.settings().max_iterations) : model_.settings().max_iterations;
    bool refactor = !ws_.linearization.factored || ws_.linearization.phase != phase ||
                    ws_.linearization.rows_version != kj::rows_version(model_, state_) ||
                    (weights.include_targets && ws_.linearization.targets_version != state_.targets_version());
    // The last accepted step's residual over the one before it (1 until one is accepted).
    double last_contraction = 1.0;
    int iteration = 0;
    for (; iteration < max_iterations; ++iteration) {
        if (met(norms, weights)) break;
        bool fresh = false;
        if (refactor) {
            if (!factorize(phase)) break;
            fresh = true;
            refactor = false;
        }
        assemble_gradient(model_, state_, ws_);
        ws_.linearization.system->solve(ws_.gradient, ws_.increment);
        ws_.increment = -ws_.increment;  // in place: no temporary on the per-step path
        if (!ws_.increment.allFinite()) {
            ws_.linearization.factored = false;
            break;
        }
        const double step = ws_.increment.norm();
        // A reused factorization's step misjudges the distance to the root, so a fresh step is judged
        // against the last fresh one (the first against the first step); a reused one that fails is
        // first recomputed with a fresh one.
        const double judged_against = !fresh ? last_step : last_fresh_step >= 0.0 ? last_fresh_step : first_step;
        const bool judged = step > kJudgedStep * ws_.length_scale && step > kTailShare * first_step;
        const bool wanders = first_step > 0.0 && result.travelled + step > kTravelBound * first_step + kJudgedStep * ws_.length_scale;
        if (monitor_contraction && judged_against >= 0.0 && ((judged && step > kMaxContraction * judged_against) || wanders)) {
            if (!fresh) {
                refactor = true;
                continue;
            }
            result.off_branch = true;
            break;
        }
        ws_.trial.save_pose(state_);
        const double scale = apply_increment();
        ++report_.iterations;
        if (monitor_contraction && scale < 1.0) {
            result.off_branch = true;
            break;
        }
        if (weights.restore_structure) {
            restore_structure();
            refactor = true;
        }
        const ResidualNorms trial = evaluate_rows(model_, state_, ws_, phase);
        if (std::isfinite(trial.cost) && trial.cost < norms.cost) {
            commit_values();
            last_step = step;
            if (fresh) last_fresh_step = step;
            if (first_step < 0.0) first_step = step;
            result.travelled += step;
            const double contraction = std::sqrt(trial.cost / norms.cost);
            last_contraction = contraction;
            const double improvement = norms.cost - trial.cost;
            norms = trial;
            // Proximal rounds: after a fresh factorization, let the chord step show whether anything is
            // left to gain before paying for another (the round's minimum is not zero: the holds).
            if (contraction > kRefactorContraction && !(fresh && weights.stall_without_refactor)) refactor = true;
            if (fresh && ws_.lambda > model_.settings().damping) ws_.lambda = std::max(model_.settings().damping, ws_.lambda * 0.1);
            if (weights.limits_within_phase && activate_violated_limits(model_, state_, limit_slack(), true)) {
                norms = evaluate_rows(model_, state_, ws_, phase);  // new rows: the next step pulls the joint back to its limit
                refactor = true;
                ws_.linearization.factored = false;
                continue;
            }
            // A fresh factorization that barely helps: this is the minimum of the phase.
            if ((fresh || weights.stall_without_refactor) && improvement <= weights.stall_ratio * (norms.cost + improvement)) break;
        } else {
            ws_.trial.restore_pose(state_);
            // Rejected by roundoff alone: the minimum of the phase, not a reason to damp harder.
            if (fresh && std::isfinite(trial.cost) && trial.cost - norms.cost <= weights.stall_ratio * norms.cost) {
                norms = evaluate_rows(model_, state_, ws_, phase);
                break;
            }
            if (fresh && monitor_contraction) {
                result.off_branch = true;
                break;
            }
            if (fresh) {
                ws_.lambda = std::max(ws_.lambda * 10.0, 1e-12);
                if (ws_.lambda > kMaxLambda) break;
            }
            refactor = true;
            norms = evaluate_rows(model_, state_, ws_, phase);
        }
    }
    // Stopped by the settings' budget, not by a stall, while the residual still fell fast: the budget
    // (not the mechanism) is why this phase ends unmet.
    if (iteration == max_iterations && max_iterations == model_.settings().max_iterations && !met(norms, weights) &&
        last_contraction <= kStillClosingIn)
        ws_.budget_spent = true;
    result.norms = norms;
    result.structure_met = norms.structural <= tolerance_;
    result.drives_met = norms.drive <= tolerance_;
    result.targets_met = norms.target <= tolerance_;
    return result;
}

double PhaseSolver::limit_slack() const { return tolerance_ / ws_.length_scale; }

void PhaseSolver::save_pass_start() { ws_.pass_start.save(state_); }

void PhaseSolver::restore_pass_start() {
    ws_.pass_start.restore(state_);
    ws_.linearization.factored = false;
}

bool PhaseSolver::met(const ResidualNorms& norms, const PhasePolicy& weights) const {
    return norms.structural <= tolerance_ && (!weights.drives_required || norms.drive <= tolerance_) &&
           (!weights.targets_required || norms.target <= tolerance_);
}

bool PhaseSolver::factorize(Phase phase) {
    assemble_normal_equations(model_, state_, ws_);
    ws_.lambda = std::max(ws_.lambda, model_.settings().damping);  // settings may have raised the floor
    while (!ws_.linearization.system->factorize(ws_.diagonal, ws_.off_diagonal, ws_.lambda)) {
        ws_.lambda = std::max(ws_.lambda * 10.0, 1e-12);
        if (ws_.lambda > kMaxLambda) {
            ws_.linearization.factored = false;
            return false;
        }
    }
    ++report_.factorizations;
    Linearization& made = ws_.linearization;
    made.factored = true;
    made.phase = phase;
    made.rows_version = kj::rows_version(model_, state_);
    made.targets_version = state_.targets_version();
    made.lambda = ws_.lambda;
    made.factor_epoch = made.rows_epoch;
    if (phase == Phase::Tracking) made.tracking_rcond = made.system->reciprocal_condition();
    return true;
}

double PhaseSolver::apply_increment() {
    const double L = ws_.length_scale;
    double largest_rotation = 0.0, largest_translation = 0.0;
    const int blocks = static_cast<int>(ws_.moving_bodies.size());
    for (int k = 0; k < blocks; ++k) {
        largest_translation = std::max(largest_translation, ws_.increment.segment<3>(6 * k).norm());
        largest_rotation = std::max(largest_rotation, ws_.increment.segment<3>(6 * k + 3).norm() / L);
    }
    double scale = 1.0;
    if (largest_rotation > kMaxRotationPerIteration) scale = kMaxRotationPerIteration / largest_rotation;
    if (largest_translation * scale > kMaxTranslationPerIteration * L) scale = kMaxTranslationPerIteration * L / largest_translation;
    std::vector<Pose>& poses = state_.mutable_poses();
    for (int k = 0; k < blocks; ++k) {
        Pose& pose = poses[ws_.moving_bodies[k]];
        pose.position += scale * ws_.increment.segment<3>(6 * k);
        pose.rotation = (quat_exp((scale / L) * ws_.increment.segment<3>(6 * k + 3)) * pose.rotation).normalized();
    }
    return scale;
}

// Gauss-Newton on the joint rows alone: one fresh factorization of them, then chord steps. The phase's
// own factorization is gone afterwards, so the caller refactors.
void PhaseSolver::restore_structure() {
    constexpr int kRestorationSteps = 10;
    ws_.linearization.factored = false;
    for (int k = 0; k < kRestorationSteps; ++k) {
        const ResidualNorms norms = evaluate_rows(model_, state_, ws_, Phase::Projection);
        if (norms.structural <= tolerance_) break;
        {
            assemble_normal_equations(model_, state_, ws_);
            if (!ws_.linearization.system->factorize(ws_.diagonal, ws_.off_diagonal, std::max(model_.settings().damping, 1e-12))) break;
            ++report_.factorizations;
        }
        assemble_gradient(model_, state_, ws_);
        ws_.linearization.system->solve(ws_.gradient, ws_.increment);
        ws_.increment = -ws_.increment;
        if (!ws_.increment.allFinite()) break;
        apply_increment();
    }
}

// Joint values follow the accepted pose, so revolutes stay continuous across turns.
// The values written are the ones the rows were evaluated with: rows of the state before are rows of
// the state after (read-outs reuse them).
void PhaseSolver::commit_values() {
    Linearization& lin = ws_.linearization;
    const bool rows_current = lin.rows_epoch == state_.epoch();
    std::vector<JointState>& states = state_.mutable_joint_states();
    const auto& slots = model_.coordinate_slots();
    for (size_t slot = 0; slot < states.size(); ++slot) {
        if (slots[slot].drivable) states[slot].value = lin.slot_values[slot];
    }
    if (rows_current) lin.rows_epoch = state_.epoch();
}

bool activate_violated_limits(const Model& model, State& state, double slack, bool include_driven) {
    bool changed = false;
    const auto& slots = model.coordinate_slots();
    for (size_t s = 0; s < slots.size(); ++s) {
        const CoordinateSlot& slot = slots[s];
        const JointState& now = state.joint_states()[s];
        if (!slot.use_limits || now.limit_active || (now.driven && !include_driven)) continue;
        if (within_limits(slot, now.value, slack)) continue;
        JointState& joint_state = state.mutable_joint_states()[s];  // written only when it changes
        joint_state.limit_active = true;
        joint_state.limit_bound = joint_state.value > slot.upper ? slot.upper : slot.lower;
        changed = true;
    }
    return changed;
}

bool any_limit_active(const State& state) {
    const auto& states = state.joint_states();
    return std::any_of(states.begin(), states.end(), [](const JointState& s) { return s.limit_active; });
}

void set_limits_active(State& state, const std::vector<char>* active) {
    std::vector<JointState>& states = state.mutable_joint_states();
    for (size_t j = 0; j < states.size(); ++j) states[j].limit_active = active != nullptr && (*active)[j] != 0;
}

}  // namespace kj
