// Damped Gauss-Newton on the stacked rows, reusing one factorization across iterations and steps
// (chord / modified Newton) while it keeps contracting. Drives are sub-stepped for branch continuity,
// passive limits are an active set, and unreachable drives give way to the chain, never the reverse.
#include "solver.hpp"

#include "../model/error.hpp"
#include "inverse.hpp"
#include "phase_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace kj {

namespace {

// Angular rows hold L times an angle (drive and limit rows) or L times the sine of an axis
// misalignment (a joint's axis rows together); the report gives both in degrees.
void fill_residuals_by_unit(const ResidualNorms& norms, double length_scale, SolveReport& report) {
    report.structural_position_mm = std::max(std::sqrt(norms.structural_position_sq), norms.limit_position);
    const double misalignment = portable::asin(std::min(1.0, std::sqrt(norms.structural_misalignment_sq) / length_scale));
    report.structural_angle_deg = std::max(misalignment, norms.limit_angle / length_scale) * kDegPerRad;
    report.drive_position_mm = norms.drive_position;
    report.drive_angle_deg = norms.drive_angle / length_scale * kDegPerRad;
}

constexpr double kSingularRcond = 1e-14;
// A predicted step is kept when Newton's total correction is at most this share of the predicted motion.
constexpr double kPredictionTrust = 0.5;
// ... or when it is below this share of the length scale: no two branches lie that close but at a
// singular pose, and where the drives turn the predicted motion itself is that small.
constexpr double kNegligibleMove = 1e-5;
// A sub-step Newton cannot show to be on its branch is halved, at most this many times in a row.
constexpr int kMaxSubstepHalvings = 6;

class StepSolver {
public:
    StepSolver(const Model& model, State& state, SolverWorkspace& ws, SolveReport& report)
        : model_(model), state_(state), ws_(ws), phase_(model, state, ws, report) {}

    // One sub-step towards ws.step_target. False if the chain could not be closed (pose restored).
    // `monitor`: the start is closed, and the step is refused (off_branch, everything restored) when
    // Newton leaves its contraction region, so that the caller can retry with a smaller step.
    PhaseResult run(bool monitor) {
        monitor_ = monitor;
        // The monitor's first step must be the exact Newton step at the closed start (the linearised
        // response to the drive change): a reused factorization's would not bound where the root lies.
        if (monitor && !ws_.linearization.exact_for(model_, state_, Phase::Tracking)) bump_rows();
        ws_.substep_start.save(state_);
        ws_.driven_chains.place(model_, state_, ws_.step_target);
        PhaseResult result = try_release_limits();
        if (!result.structure_met || !result.drives_met) result = solve_with_active_set();
        if (result.off_branch) {
            ws_.substep_start.restore(state_);
            bump_rows();
        }
        return result;
    }

private:
    PhaseResult track() { return phase_.run(Phase::Tracking, 0, monitor_); }

    // While limits hold joints, first see whether the drives now pull them back inside.
    PhaseResult try_release_limits() {
        PhaseResult none;
        if (!any_limit_active(state_)) return none;
        std::vector<char>& active = ws_.held_limits;
        for (size_t j = 0; j < active.size(); ++j) active[j] = state_.joint_states()[j].limit_active;
        set_limits_active(state_, nullptr);
        bump_rows();
        const PhaseResult released = track();
        if (released.structure_met && released.drives_met && !violates_limits()) return released;
        ws_.substep_start.restore_pose(state_);
        set_limits_active(state_, &active);
        bump_rows();
        return none;
    }

    PhaseResult solve_with_active_set() {
        PhaseResult result = phase_.with_active_limits(false, [&] {
            PhaseResult pass = track();
            if (pass.off_branch || (pass.structure_met && pass.drives_met)) return pass;
            // The drives conflict with the chain: start again from the last closed pose with compliant drives.
            ws_.substep_start.restore_pose(state_);
            pass = phase_.run(Phase::CompliantDrives);
            return pass.structure_met ? pass : phase_.run(Phase::Projection);
        });
        if (result.off_branch) return result;
        if (!result.structure_met) {
            ws_.substep_start.restore_pose(state_);
            result.norms = evaluate_rows(model_, state_, ws_, Phase::Tracking);
        }
        return result;
    }

    bool violates_limits() const {
        const auto& slots = model_.coordinate_slots();
        for (size_t s = 0; s < slots.size(); ++s) {
            const JointState& joint_state = state_.joint_states()[s];
            if (!joint_state.driven && !within_limits(slots[s], joint_state.value, limit_slack())) return true;
        }
        return false;
    }

    double limit_slack() const { return phase_.limit_slack(); }

    void bump_rows() { ws_.linearization.factored = false; }

    const Model& model_;
    State& state_;
    SolverWorkspace& ws_;
    PhaseSolver phase_;
    bool monitor_ = false;
};

// Every driven slot's sub-step target at its final (clamped) drive target.
void targets_at_drive_targets(const State& state, SolverWorkspace& ws) {
    const auto& states = state.joint_states();
    for (size_t s = 0; s < states.size(); ++s) {
        if (states[s].driven) ws.step_target[s] = states[s].drive_target;
    }
}

// Clamp each drive request into its limits and report how many were clamped.
int clamp_drive_targets(const Model& model, State& state) {
    int clamped = 0;
    const auto& slots = model.coordinate_slots();
    for (size_t s = 0; s < slots.size(); ++s) {
        const JointState& joint_state = state.joint_states()[s];
        if (!joint_state.driven) continue;
        const double target = clamped_into_limits(slots[s], joint_state.drive_request);
        const bool clamp = target != joint_state.drive_request;
        clamped += clamp ? 1 : 0;
        // Written only when it changes: the state, and so its linearization, stays current otherwise.
        if (clamp == joint_state.drive_clamped && target == joint_state.drive_target) continue;
        JointState& changed = state.mutable_joint_states()[s];
        changed.drive_clamped = clamp;
        changed.drive_target = target;
    }
    return clamped;
}

// Distance of the current pose from `poses`, in the solver's step norm (mm, rotations times L).
double pose_distance(const std::vector<Pose>& poses, const State& state, double length_scale) {
    double sum = 0.0;
    for (size_t b = 0; b < poses.size(); ++b) {
        const Pose& now = state.poses()[b];
        // Twice the quaternions' chord is the rotation angle to second order, without trigonometry.
        const double side = now.rotation.coeffs().dot(poses[b].rotation.coeffs()) < 0.0 ? -1.0 : 1.0;
        const double angle_sq = 4.0 * (now.rotation.coeffs() - side * poses[b].rotation.coeffs()).squaredNorm();
        sum += (now.position - poses[b].position).squaredNorm() + length_scale * length_scale * angle_sq;
    }
    return std::sqrt(sum);
}

int substep_count(const Model& model, const State& state, SolverWorkspace& ws) {
    const SolverSettings& s = model.settings();
    const double step_mm = s.max_drive_step_mm > 0.0 ? s.max_drive_step_mm : 0.05 * ws.length_scale;
    double count = 1.0;
    const auto& slots = model.coordinate_slots();
    for (size_t slot = 0; slot < slots.size(); ++slot) {
        const JointState& joint_state = state.joint_states()[slot];
        if (!joint_state.driven) continue;
        const double change = std::abs(joint_state.drive_target - joint_state.value);
        const double step = slots[slot].quantity == Quantity::Angle ? s.max_drive_step_rad() : step_mm;
        count = std::max(count, std::ceil(change / step));
    }
    if (count > s.max_substeps) ws.budget_spent = true;  // matters only if the solve then falls short
    return static_cast<int>(std::min<double>(count, s.max_substeps));
}

// Once the drives cannot follow: the closest pose to the final targets the chain allows. From a
// continued branch (`continuing`), a pose that meets them lies past this branch's fold, on another
// branch: the closest pose of this sub-step is kept instead. Returns the rows at the final targets.
ResidualNorms closest_pose_towards_targets(const Model& model, State& state, SolverWorkspace& ws, StepSolver& step, bool continuing) {
    PhaseSolver phase(model, state, ws, state.mutable_report());
    phase.save_pass_start();
    targets_at_drive_targets(state, ws);
    const PhaseResult closest = step.run(false);
    if (!continuing || !(closest.structure_met && closest.drives_met)) return closest.norms;
    phase.restore_pass_start();
    return evaluate_rows(model, state, ws, Phase::Tracking);
}

// The branch certificate of a step that did not start from its last closed pose: one Newton step from
// the accepted pose back to the drive values the last pose met (the rows at the accepted pose, the
// factorization Newton ended with) must land on that pose, within the share of the step that
// Deuflhard's test allows a contracting Newton (kMaxContraction / (1 - kMaxContraction)): the last
// pose is then the root Newton reaches from here, so the two lie on one branch. From another branch
// the step lands on that branch's own pose at the old drive values, a branch gap away. Both are
// measured by how much they move the rows (|J v| through the normal matrix), not the bodies: a
// motion no row sees (an idle spin, which the solve leaves where the start put it) is on no branch.
// The accepted pose's rows are closed, so the step's right-hand side is the drive rows' change alone.
// It reads only the rows and the last factorization, so a wrong prediction costs a retry, never a root.
bool continues_from(State& state, SolverWorkspace& ws, const std::vector<Pose>& start_poses, const std::vector<double>& start_values) {
    if (!ws.linearization.factored || ws.linearization.phase != Phase::Tracking) return false;
    assemble_drive_change_gradient(ws, start_values);
    ws.linearization.system->solve(ws.gradient, ws.increment);  // minus the Newton step d; N d = g
    if (!ws.increment.allFinite()) return false;
    const double back_sq = ws.increment.dot(ws.gradient);
    // The step lands at x - d, so it misses x0 by x0 - x + d: |J (x0 - x + d)|^2 =
    // |J (x0 - x)|^2 + 2 (x0 - x) . g + d . g, the gradient's storage holding x0 - x once its dot
    // product is taken.
    const double L = ws.length_scale;
    double cross = 0.0;
    for (size_t k = 0; k < ws.moving_bodies.size(); ++k) {
        const int body = ws.moving_bodies[k];
        const Pose& now = state.poses()[body];
        const Pose& start = start_poses[body];
        auto apart = ws.gradient.segment<6>(6 * static_cast<Eigen::Index>(k));
        Eigen::Matrix<double, 6, 1> difference;
        difference << start.position - now.position, L * quat_log(start.rotation * now.rotation.conjugate());
        cross += difference.dot(apart);
        apart = difference;
    }
    const double miss_sq = std::max(0.0, normal_quadratic_form(ws, ws.gradient) + 2.0 * cross + back_sq);
    constexpr double kContractionBall = kMaxContraction / (1.0 - kMaxContraction);
    return std::sqrt(miss_sq) <= kContractionBall * std::sqrt(std::max(0.0, back_sq)) + kJudgedStep * L;
}

// A single-step solve started from the motion predictor's pose. Only a clean success is kept: the
// drives met with the chain closed and no passive limit crossed. Anything else restores the last
// closed pose, so the regular path (and its fallbacks) starts from where it always would.
bool solve_predicted(const Model& model, State& state, SolverWorkspace& ws, SolveReport& report, ResidualNorms& norms) {
    if (!state.targets().empty()) return false;  // a tracked solve's forward pass starts where the inverse left it
    targets_at_drive_targets(state, ws);
    PhaseSolver phase(model, state, ws, report);
    ws.substep_start.save_pose(state);
    if (!ws.predictor.predict(model, state)) return false;
    ws.driven_chains.place(model, state, ws.step_target);
    // The predicted pose is close enough for Newton to converge fast from a fresh factorization;
    // the previous step's factorization contracts only about 30x per step from there (measured).
    ws.linearization.factored = false;
    const double predicted_move = pose_distance(ws.substep_start.poses, state, ws.length_scale);
    const PhaseResult result = phase.run(Phase::Tracking, 0, true);
    const double slack = ws.tolerance(model.settings()) / ws.length_scale;
    // The predictor may only make a step cheaper, never choose its root: Newton must contract from the
    // prediction, and the correction must be small beside the predicted motion, so that the root is
    // the one the last closed pose continues to (a solve from there with small sub-steps reaches it).
    bool clean = !result.off_branch && result.travelled <= kPredictionTrust * predicted_move + kNegligibleMove * ws.length_scale;
    clean = clean && result.structure_met && result.drives_met && continues_from(state, ws, ws.substep_start.poses, ws.solve_start.values);
    for (size_t s = 0; s < model.coordinate_slots().size(); ++s) {
        const JointState& joint_state = state.joint_states()[s];
        clean = clean && (joint_state.driven || within_limits(model.coordinate_slots()[s], joint_state.value, slack));
    }
    if (!clean) {
        ws.substep_start.restore_pose(state);
        MotionPredictor::forget(state);
        return false;
    }
    ++report.substeps;
    norms = result.norms;
    return true;
}

// The last closed pose of a tracked solve with its joint states and drives, kept in ws.solve_start
// for a retry and for the certificate; restoring also forgets the history.
void save_tracked_start(const State& state, SolverWorkspace& ws) { ws.solve_start.save(state); }

void restore_tracked_start(State& state, SolverWorkspace& ws) {
    ws.solve_start.restore(state);
    MotionPredictor::forget(state);
}

// The inverse phase of a tracked solve, from the predicted pose when the targets keep moving the same
// way (`predicted` says so). Only a reachable result is kept; otherwise the pose and joint states are
// put back and the inverse runs from the last closed pose as always.
InverseOutcome solve_tracked_inverse(const Model& model, State& state, Workspaces& workspaces, SolveReport& report, bool& predicted) {
    SolverWorkspace& ws = workspaces.forward(model, state);
    save_tracked_start(state, ws);
    predicted = false;
    if (ws.predictor.predict(model, state)) {
        // As in a forward step: a fresh factorization at the predicted pose converges there in one
        // Newton step, where the last step's factorization needed two chord steps and a refactor.
        workspaces.inverse(model, state).linearization.factored = false;
        const InverseOutcome outcome = solve_inverse_in_place(model, state, workspaces, report);
        if (outcome.reachable && outcome.chain_closed) {
            predicted = true;
            return outcome;
        }
        restore_tracked_start(state, ws);
    }
    return solve_inverse_in_place(model, state, workspaces, report);
}

// See current_linearization; false when no factorization succeeded (the damping ran out).
bool make_linearization_current(const Model& model, State& state, SolverWorkspace& ws, SolveReport& report, bool& made,
                                Phase phase = Phase::Tracking) {
    made = false;
    if (ws.linearization.exact_for(model, state, phase) && ws.linearization.lambda == model.settings().damping) return true;
    made = true;
    targets_at_drive_targets(state, ws);
    evaluate_rows(model, state, ws, phase);
    ws.lambda = model.settings().damping;
    return PhaseSolver(model, state, ws, report).factorize(phase);
}

// The branch certificate of a tracked step that started from a prediction, at the pose its forward
// solve closed: the linearization of that state (the forward solve may have needed no iteration, and
// then made it for its singularity measure).
bool tracked_step_continues(const Model& model, State& state, SolverWorkspace& ws, SolveReport& report) {
    bool made = false;
    if (!make_linearization_current(model, state, ws, report, made)) return false;
    // The forward solve took the values for its own start: the tracked start's are in its states.
    Checkpoint& start = ws.solve_start;
    for (size_t s = 0; s < start.states.size(); ++s) start.values[s] = start.states[s].value;
    return continues_from(state, ws, start.poses, start.values);
}

}  // namespace

const Linearization& current_linearization(const Model& model, State& state, Workspaces& workspaces, bool* made, Phase phase) {
    SolverWorkspace& ws = workspaces.forward(model, state);
    if (ws.moving_bodies.empty()) throw Error(ErrorCode::InvalidState, "the mechanism has no moving body to linearize");
    SolveReport scratch;
    bool made_here = false;
    if (!make_linearization_current(model, state, ws, scratch, made_here, phase)) {
        throw Error(ErrorCode::NumericFailure, "the constraint rows could not be factorized at this pose, even damped");
    }
    if (made != nullptr) *made = made_here;
    return ws.linearization;
}

const SolveReport& solve_forward(const Model& model, State& state, Workspaces& workspaces) {
    const auto start = std::chrono::steady_clock::now();
    SolverWorkspace& ws = workspaces.forward(model, state);
    SolveReport report;
    report.clamped_drive_count = clamp_drive_targets(model, state);
    // Each solve starts at the damping floor: the damping a failed solve escalated to (up to 1e8)
    // would otherwise make the next solves' steps tiny and call reachable drives unreachable.
    ws.lambda = model.settings().damping;
    ws.linearization.begin_solve(model, state);
    ws.budget_spent = false;

    ResidualNorms norms;
    bool chain_closed = true;
    if (ws.moving_bodies.empty()) {
        norms = evaluate_rows(model, state, ws, Phase::Tracking);
        chain_closed = norms.structural <= ws.tolerance(model.settings());
    } else {
        const int substeps = substep_count(model, state, ws);
        const bool substeps_clamped = ws.budget_spent;
        std::vector<double>& start_values = ws.solve_start.values;
        for (size_t s = 0; s < start_values.size(); ++s) start_values[s] = state.joint_states()[s].value;
        StepSolver step(model, state, ws, report);
        bool final_rows_evaluated = false;
        if (substeps == 1 && solve_predicted(model, state, ws, report, norms)) {
            final_rows_evaluated = true;
        } else {
            ws.budget_spent = substeps_clamped;  // a prediction that did not hold says nothing of the budget
        }
        // Continuation in t from 0 (the start values) to 1 (the targets). From a closed start every
        // sub-step is monitored; one Newton cannot show on its branch is redone at half the size.
        const double nominal = 1.0 / substeps;
        const double floor = std::max(nominal / (1 << kMaxSubstepHalvings), 1.0 / model.settings().max_substeps);
        bool closed =
            !final_rows_evaluated && evaluate_rows(model, state, ws, Phase::Projection).structural <= ws.tolerance(model.settings());
        double t = 0.0, size = nominal;
        while (!final_rows_evaluated && t < 1.0) {
            const double t_next = 1.0 - t <= size * (1.0 + 1e-9) ? 1.0 : t + size;
            for (size_t s = 0; s < start_values.size(); ++s) {
                const JointState& joint_state = state.joint_states()[s];
                if (!joint_state.driven) continue;
                ws.step_target[s] =
                    t_next == 1.0 ? joint_state.drive_target : start_values[s] + t_next * (joint_state.drive_target - start_values[s]);
            }
            // At the floor the step is solved unmonitored, with the fallbacks for unreachable drives:
            // near a singular pose (a tangency, a toggle) Newton contracts only linearly, as the test
            // cannot tell from leaving the branch.
            const PhaseResult result = step.run(closed && size > floor * (1.0 + 1e-9));
            if (result.off_branch) {
                ++report.rejected_substeps;
                size = std::max(floor, 0.5 * size);
                continue;
            }
            ++report.substeps;
            t = t_next;
            norms = result.norms;
            final_rows_evaluated = t == 1.0;
            if (!result.structure_met) {
                chain_closed = false;
                break;
            }
            // Once the drives cannot follow, later sub-steps cannot do better: stop at the closest pose.
            if (!result.drives_met && t < 1.0) {
                norms = closest_pose_towards_targets(model, state, ws, step, closed);
                chain_closed = norms.structural <= ws.tolerance(model.settings());
                final_rows_evaluated = true;
                break;
            }
            closed = true;
            size = std::min(nominal, 2.0 * size);  // a step that held lets the next one grow back
        }
        // The report measures the final targets, not a sub-step's.
        if (!final_rows_evaluated) {
            targets_at_drive_targets(state, ws);
            norms = evaluate_rows(model, state, ws, Phase::Tracking);
        }
    }

    const double tolerance = ws.tolerance(model.settings());
    report.structural_residual_mm = norms.structural;
    report.drive_residual_mm = norms.drive;
    report.residual_mm = std::max(norms.structural, norms.drive);
    fill_residuals_by_unit(norms, ws.length_scale, report);
    report.worst_joint = norms.worst_joint;
    // Measured by this solve's last factorization of its tracking rows, or, where it needed none (it
    // started closed), by the linearization of the state it leaves, never by an earlier solve's.
    bool made = false;
    if (std::isnan(ws.linearization.tracking_rcond) && !ws.moving_bodies.empty())
        make_linearization_current(model, state, ws, report, made);
    const double rcond = ws.linearization.tracking_rcond;
    const bool measured = !std::isnan(rcond);
    report.singularity_measure = measured ? std::sqrt(std::max(0.0, rcond)) : kSingularityNotMeasured;
    // The constraint measure costs a back-substitution: made only when the report is read.
    report.constraint_singularity = std::numeric_limits<double>::quiet_NaN();
    for (const JointState& joint_state : state.joint_states()) report.active_limit_count += joint_state.limit_active ? 1 : 0;
    const bool finite = std::isfinite(norms.structural) && std::isfinite(norms.drive) && std::isfinite(tolerance);
    report.converged = finite && chain_closed && norms.structural <= tolerance && norms.drive <= tolerance;
    if (report.converged) {
        report.termination = Termination::Converged;
    } else if (!finite || !chain_closed || norms.structural > tolerance) {
        report.termination = Termination::Failed;
    } else if (ws.budget_spent) {
        report.termination = Termination::BudgetSpent;  // the chain holds: the drives were still coming
    } else {
        report.termination = measured && rcond < kSingularRcond ? Termination::Singular : Termination::Unreachable;
    }
    MotionPredictor::record(model, state, report.converged);
    report.solve_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    report.solved_epoch = state.epoch();
    state.mutable_report() = report;
    return state.mutable_report();
}

const SolveReport& solve(const Model& model, State& state, Workspaces& workspaces) {
    if (state.targets().empty() || !has_active_joint(state)) {
        solve_forward(model, state, workspaces);
        SolveReport& report = state.mutable_report();
        report.reachable = report.converged;
        report.target_count = 0;
        report.target_distance_mm = 0.0;
        return report;
    }
    // Tracking: the targets move the drives first, then a forward solve confirms the pose.
    const auto start = std::chrono::steady_clock::now();
    SolveReport inverse_report;
    bool predicted = false;
    InverseOutcome outcome = solve_tracked_inverse(model, state, workspaces, inverse_report, predicted);
    adopt_active_values_as_drives(model, state);
    solve_forward(model, state, workspaces);
    SolverWorkspace& ws = workspaces.forward(model, state);
    if (predicted && state.report().converged && !tracked_step_continues(model, state, ws, inverse_report)) {
        // Off the last pose's branch: the whole tracked step again from the last pose, unpredicted.
        restore_tracked_start(state, ws);
        ws.linearization.factored = false;
        outcome = solve_inverse_in_place(model, state, workspaces, inverse_report);
        adopt_active_values_as_drives(model, state);
        solve_forward(model, state, workspaces);
    }
    SolveReport& report = state.mutable_report();
    if (!(outcome.reachable && report.converged)) MotionPredictor::forget(state);  // only met targets make history
    report.iterations += inverse_report.iterations;
    report.factorizations += inverse_report.factorizations;
    report.reachable = outcome.reachable && report.converged;
    report.target_count = static_cast<int>(state.targets().size());
    report.target_distance_mm = outcome.target_distance_mm;
    report.solve_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return report;
}

}  // namespace kj
