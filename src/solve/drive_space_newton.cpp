// Where a target point moves slowly per unit of drive (a walker's foot, a
// slider near dead centre), soft holds on the active joints leave a share of
// the way that grows as the point's speed falls, and at a fold of the workspace
// any row stiff enough to reach the target also bends the chain. Working in the
// active joints' values instead keeps every trial on the chain: the point's
// rate per unit of each drive comes from the tracking factorization at a closed
// pose (the implicit function theorem: one solve per active joint), and each
// Gauss-Newton step is closed by a forward corrector.
#include "drive_space_newton.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace kj {

namespace {

constexpr int kMaxNewtonSteps = 40;  // at a fold each step halves the drive error: 40 reach 1e-12 of it
constexpr int kMaxStepHalvings = 8;
constexpr double kRelativeDamping = 1e-14;  // settles what the targets leave free without biasing the rest
// A rate below 1e-8 of the largest (squared here) is taken for rounding noise: a
// rate computed as a difference of two solves carries about 1e-11 of the largest.
constexpr double kNoiseRateSquared = 1e-16;

int stacked_target_rows(const State& state, const SolverWorkspace& ws) {
    int rows = 0;
    for (size_t t = 0; t < state.targets().size(); ++t) rows += ws.linearization.target_rows[t].count;
    return rows;
}

void stack_target_errors(const State& state, const SolverWorkspace& ws, Eigen::VectorXd& out) {
    int row = 0;
    for (size_t t = 0; t < state.targets().size(); ++t) {
        const TargetRows& rows = ws.linearization.target_rows[t];
        out.segment(row, rows.count) = rows.residual.head(rows.count);
        row += rows.count;
    }
}

// Column of the target rows' rate for the pose increment in ws.increment.
void target_rates(const State& state, const SolverWorkspace& ws, Eigen::Ref<Eigen::VectorXd> column) {
    int row = 0;
    for (size_t t = 0; t < state.targets().size(); ++t) {
        const TargetRows& rows = ws.linearization.target_rows[t];
        const auto motion = ws.increment.segment<6>(6 * rows.block);
        column.segment(row, rows.count) = (rows.jacobian * motion).head(rows.count);
        row += rows.count;
    }
}

class DriveSpaceNewton {
public:
    DriveSpaceNewton(const Model& model, State& state, SolverWorkspace& ws, PhaseSolver& phase)
        : model_(model), state_(state), ws_(ws), phase_(phase) {}

    void run() {
        active_.clear();
        const auto& states = state_.joint_states();
        for (size_t s = 0; s < states.size(); ++s) {
            if (states[s].driven) active_.push_back(static_cast<int>(s));
        }
        const double tolerance = phase_.tolerance();
        hold_active_joints_where_they_are();
        ResidualNorms norms = evaluate_rows(model_, state_, ws_, Phase::InverseCorrector);
        for (int step = 0; step < kMaxNewtonSteps && norms.target > tolerance && norms.structural <= tolerance; ++step) {
            if (!drive_rates()) return;
            if (!gauss_newton_step()) return;
            if (!take_step(norms)) return;
        }
    }

private:
    void hold_active_joints_where_they_are() {
        for (int j : active_) ws_.step_target[j] = state_.joint_states()[j].value;
    }

    // ws.drive_rates: the target rows' change per unit of each active joint, at
    // the current pose.
    bool drive_rates() {
        for (const TargetRows& rows : ws_.linearization.target_rows) {
            if (rows.block < 0) return false;  // a target on a fixed body does not move
        }
        evaluate_rows(model_, state_, ws_, Phase::InverseCorrector);
        assemble_normal_equations(model_, state_, ws_);
        if (!ws_.linearization.system->factorize(ws_.diagonal, ws_.off_diagonal, std::max(model_.settings().damping, 1e-12))) return false;
        ws_.linearization.factored = false;  // the phases' own factorization is gone
        const int rows = stacked_target_rows(state_, ws_);
        ws_.drive_rates.resize(rows, static_cast<Eigen::Index>(active_.size()));
        ws_.target_error.resize(rows);
        stack_target_errors(state_, ws_, ws_.target_error);
        // The closure correction at this pose, subtracted from each column: what is
        // left is linear in the drive change, so a unit change gives the exact
        // rate.
        assemble_gradient(model_, state_, ws_);
        ws_.linearization.system->solve(ws_.gradient, ws_.base_increment);
        for (size_t i = 0; i < active_.size(); ++i) {
            const int j = active_[i];
            const double value = ws_.step_target[j];
            ws_.step_target[j] = value + 1.0;
            evaluate_rows(model_, state_, ws_, Phase::InverseCorrector);
            assemble_gradient(model_, state_, ws_);
            ws_.linearization.system->solve(ws_.gradient, ws_.increment);
            ws_.increment = ws_.base_increment - ws_.increment;
            ws_.step_target[j] = value;
            target_rates(state_, ws_, ws_.drive_rates.col(static_cast<Eigen::Index>(i)));
        }
        evaluate_rows(model_, state_, ws_, Phase::InverseCorrector);
        return ws_.drive_rates.allFinite();
    }

    // ws.drive_step: the damped least-squares change of the active joints towards
    // the targets. Two kinds of joint are held where they are (their columns leave
    // the system), so that the others move the whole way, not the fraction a
    // shared step length allows:
    // - one whose rate is rounding noise (delta19's tcp_rot under a target on a
    //   rod: 1e-11 of the motor's), which the damping alone turns into a step of
    //   hundreds of turns;
    // - one at a limit that the descent pushes further out, which the corrector
    //   would clamp on every trial.
    // With no joint left free the pose is the closest the limits allow.
    bool gauss_newton_step() {
        ws_.drive_normal.noalias() = ws_.drive_rates.transpose() * ws_.drive_rates;
        const double largest = ws_.drive_normal.diagonal().maxCoeff();
        if (!(largest > 0.0)) return false;
        ws_.drive_step.noalias() = -(ws_.drive_rates.transpose() * ws_.target_error);
        bool any_free = false;
        for (size_t i = 0; i < active_.size(); ++i) {
            const auto k = static_cast<Eigen::Index>(i);
            const bool rate_is_noise = ws_.drive_normal(k, k) <= kNoiseRateSquared * largest;
            ws_.drive_normal(k, k) += kRelativeDamping * largest;
            if (!rate_is_noise && !pushed_against_limit(active_[i], ws_.drive_step(k))) {
                any_free = true;
                continue;
            }
            ws_.drive_normal.row(k).setZero();
            ws_.drive_normal.col(k).setZero();
            ws_.drive_normal(k, k) = 1.0;
            ws_.drive_step(k) = 0.0;
        }
        if (!any_free) return false;
        ws_.drive_step = ws_.drive_normal.ldlt().solve(ws_.drive_step);
        return ws_.drive_step.allFinite();
    }

    // Whether slot s sits at one of its limits and `descent` points beyond it.
    bool pushed_against_limit(int s, double descent) const {
        const CoordinateSlot& slot = model_.coordinate_slots()[s];
        if (!slot.use_limits) return false;
        const double slack = phase_.limit_slack();
        const double value = ws_.step_target[s];
        return (descent > 0.0 && value >= slot.upper - slack) || (descent < 0.0 && value <= slot.lower + slack);
    }

    // Closes the chain at the new drive values; keeps the trial only if the
    // targets came closer.
    bool take_step(ResidualNorms& norms) {
        phase_.save_pass_start();
        double fraction = 1.0;
        for (int halving = 0; halving <= kMaxStepHalvings; ++halving, fraction *= 0.5) {
            for (size_t i = 0; i < active_.size(); ++i) {
                const int j = active_[i];
                ws_.step_target[j] = clamped_into_limits(
                    model_.coordinate_slots()[j], ws_.pass_start.values[j] + fraction * ws_.drive_step(static_cast<Eigen::Index>(i)));
            }
            const PhaseResult trial = phase_.run(Phase::InverseCorrector);
            if (trial.structure_met && trial.drives_met && trial.norms.target < norms.target) {
                norms = trial.norms;
                hold_active_joints_where_they_are();
                return true;
            }
            phase_.restore_pass_start();
        }
        hold_active_joints_where_they_are();
        return false;
    }

    const Model& model_;
    State& state_;
    SolverWorkspace& ws_;
    PhaseSolver& phase_;
    std::vector<int>& active_ = ws_.active_joint_list;
};

}  // namespace

PhaseResult drive_space_newton(const Model& model, State& state, SolverWorkspace& ws, PhaseSolver& phase, Phase measure) {
    if (!state.targets().empty()) DriveSpaceNewton(model, state, ws, phase).run();
    PhaseResult result;
    result.norms = evaluate_rows(model, state, ws, measure);
    result.structure_met = result.norms.structural <= phase.tolerance();
    result.drives_met = result.norms.drive <= phase.tolerance();
    result.targets_met = result.norms.target <= phase.tolerance();
    return result;
}

}  // namespace kj
