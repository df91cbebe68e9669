#include "velocity.hpp"

#include "../model/error.hpp"
#include "../model/mechanism.hpp"
#include "../solve/evaluation.hpp"
#include "../solve/solver.hpp"
#include "../solve/solver_workspace.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace kj {

namespace {

// Enough for a factorization of these rows at a pose within a solve's last step of this one (the
// error shrinks by the two matrices' relative difference per step); a stale one is replaced.
constexpr int kMaxRefinements = 6;
// The share of the largest rate a row may miss by and the rates still count as met.
constexpr double kMetShare = 1e-9;
// A chain this far open is not at a pose whose velocities mean anything.
constexpr double kOpenChainFactor = 100.0;

using Vec6 = Eigen::Matrix<double, 6, 1>;

Vec6 block_of(const Eigen::VectorXd& v, int block) { return block < 0 ? Vec6::Zero() : Vec6(v.segment<6>(6 * block)); }

// The goal of every joint row's rate: the drive rows' from the slots' rates (row scale times the
// rate), zero for the structural and limit rows.
void set_row_goals(SolverWorkspace& ws) {
    const auto& rows = ws.linearization.rows;
    for (size_t j = 0; j < rows.size(); ++j) {
        Eigen::Matrix<double, kMaxJointRows, 1>& goal = ws.motion_row_goal[j];
        goal.setZero();
        for (int e = 0; e < rows[j].extra_count; ++e) {
            if (rows[j].extra[e] == ExtraRow::Drive)
                goal(rows[j].structural + e) = rows[j].extra_scale[e] * ws.motion_slot_rate[rows[j].extra_slot[e]];
        }
    }
}

// gradient = J^T W (b - J v) over the joints' rows, the couplings' (goal 0) and the floating groups'
// held roots (goal 0); returns the largest miss |b - J v| of a weighted row.
double misses_gradient(const SolverWorkspace& ws, const Eigen::VectorXd& v, Eigen::VectorXd& gradient) {
    gradient.setZero();
    double largest = 0.0;
    const Linearization& lin = ws.linearization;
    for (size_t j = 0; j < lin.rows.size(); ++j) {
        const JointRows& rows = lin.rows[j];
        if (rows.block.count == 0) continue;
        const int a = ws.joint_block_a[j], b = ws.joint_block_b[j];
        Eigen::Matrix<double, kMaxJointRows, 1> miss = ws.motion_row_goal[j];
        if (a >= 0) miss.noalias() -= rows.block.jac_a * v.segment<6>(6 * a);
        if (b >= 0) miss.noalias() -= rows.block.jac_b * v.segment<6>(6 * b);
        for (int k = 0; k < rows.block.count; ++k) largest = std::max(largest, std::abs(miss(k)));
        const Eigen::Matrix<double, kMaxJointRows, 1> weighted = rows.weight.cwiseProduct(miss);
        if (a >= 0) gradient.segment<6>(6 * a).noalias() += rows.block.jac_a.transpose() * weighted;
        if (b >= 0) gradient.segment<6>(6 * b).noalias() += rows.block.jac_b.transpose() * weighted;
    }
    for (const CouplingRow& row : lin.coupling_rows) {
        double miss = 0.0;
        for (int k = 0; k < row.block_count; ++k) miss -= row.jacobian[k].dot(v.segment<6>(6 * row.block[k]));
        largest = std::max(largest, std::abs(miss));
        for (int k = 0; k < row.block_count; ++k) gradient.segment<6>(6 * row.block[k]).noalias() += row.jacobian[k].transpose() * miss;
    }
    // A floating group's rigid motion is held by one row per coordinate of its first body.
    for (int block : ws.floating_root_blocks) gradient.segment<6>(6 * block) -= v.segment<6>(6 * block);
    return largest;
}

// The largest structural or coupling row at the evaluated pose, mm.
double open_chain_mm(const Linearization& lin) {
    double open = 0.0;
    for (const JointRows& rows : lin.rows) {
        for (int k = 0; k < rows.structural; ++k) open = std::max(open, std::abs(rows.block.residual(k)));
    }
    for (const CouplingRow& row : lin.coupling_rows) open = std::max(open, std::abs(row.residual));
    return open;
}

// v refined from zero through the factorization at hand; true when the steps ran out of change.
bool refine(SolverWorkspace& ws, VelocityOutcome& out) {
    Eigen::VectorXd& v = ws.motion_velocity;
    v.setZero();
    for (out.refinements = 0; out.refinements < kMaxRefinements; ++out.refinements) {
        misses_gradient(ws, v, ws.motion_gradient);
        ws.linearization.system->solve(ws.motion_gradient, ws.motion_step);
        if (!ws.motion_step.allFinite()) return false;
        v += ws.motion_step;
        const double size = v.lpNorm<Eigen::Infinity>();
        if (ws.motion_step.lpNorm<Eigen::Infinity>() <= 1e-14 * size) return true;
        if (size == 0.0) return true;  // every goal zero: the bodies stand still
    }
    return false;
}

// Active slots asked to move past the limit they are held at (a drive clamped to a bound, or an
// active joint held at one in inverse mode).
int count_limited(const Model& model, const State& state, const std::vector<double>& slot_rate) {
    int limited = 0;
    const auto& joint_states = state.joint_states();
    for (size_t s = 0; s < joint_states.size(); ++s) {
        const JointState& joint_state = joint_states[s];
        const CoordinateSlot& slot = model.coordinate_slots()[s];
        const bool held = joint_state.driven && (joint_state.drive_clamped || joint_state.limit_active);
        if (!held || !slot.use_limits || slot_rate[s] == 0.0) continue;
        const double at = joint_state.limit_active ? joint_state.limit_bound : joint_state.drive_target;
        const bool at_upper = std::abs(at - slot.upper) <= std::abs(at - slot.lower);
        if ((at_upper && slot_rate[s] > 0.0) || (!at_upper && slot_rate[s] < 0.0)) ++limited;
    }
    return limited;
}

void store_velocities(const Model& model, State& state, const SolverWorkspace& ws) {
    Velocities& out = state.mutable_velocities();
    const Eigen::VectorXd& v = ws.motion_velocity;
    out.bodies.resize(model.bodies().size());
    for (size_t b = 0; b < out.bodies.size(); ++b) {
        const Vec6 twist = block_of(v, ws.moving_index[b]);
        out.bodies[b] << twist.head<3>(), twist.tail<3>() / ws.length_scale;
    }
    const auto& slots = model.coordinate_slots();
    out.slot_rates.assign(slots.size(), 0.0);
    for (size_t s = 0; s < slots.size(); ++s) {
        if (!slots[s].drivable) continue;
        const int joint = slots[s].joint;
        const JointValueRow& row = ws.linearization.slot_row(static_cast<int>(s));
        const double rate = row.jac_a.dot(block_of(v, ws.joint_block_a[joint])) + row.jac_b.dot(block_of(v, ws.joint_block_b[joint]));
        out.slot_rates[s] = rate / row.row_scale;
    }
    out.of_epoch = state.epoch();
}

}  // namespace

VelocityOutcome solve_velocities(const Model& model, State& state, Workspaces& workspaces, const double* rates, size_t count) {
    const auto& joint_states = state.joint_states();
    const size_t active = static_cast<size_t>(
        std::count_if(joint_states.begin(), joint_states.end(), [](const JointState& joint_state) { return joint_state.driven; }));
    if (count != active) {
        throw Error(ErrorCode::InvalidArgument, "rate_count = " + std::to_string(count) + ", but the mechanism has " +
                                                    std::to_string(active) + " active coordinates (kj_mechanism_active_joint_count)");
    }
    for (size_t k = 0; k < count; ++k) {
        if (!std::isfinite(rates[k]) || std::abs(rates[k]) > kMaxMagnitude)
            throw Error(ErrorCode::InvalidArgument, "drive_rates[" + std::to_string(k) + "] = " + std::to_string(rates[k]) +
                                                        " is not a finite rate within +-1e9 per second");
    }
    if (state.report().termination == Termination::NoSolve)
        throw Error(ErrorCode::InvalidState, "no solve has run yet: velocities are of a solved pose (kj_mechanism_solve first)");
    SolverWorkspace& ws = workspaces.forward(model, state);
    VelocityOutcome out;
    Velocities& stored = state.mutable_velocities();
    if (ws.moving_bodies.empty()) {
        stored.bodies.assign(model.bodies().size(), Vec6::Zero());
        stored.slot_rates.assign(model.coordinate_slots().size(), 0.0);
        stored.of_epoch = state.epoch();
        out.met = count == 0;
        return out;
    }
    Linearization& lin = ws.linearization;
    const bool rows_at_hand = lin.rows_epoch == state.epoch() && lin.rows_phase == Phase::Tracking;
    if (!rows_at_hand) evaluate_rows(model, state, ws, Phase::Tracking);
    const double open = open_chain_mm(lin);
    if (open > kOpenChainFactor * ws.tolerance(model.settings())) {
        throw Error(ErrorCode::InvalidState, "the chain is open at this pose (a row misses by " + std::to_string(open) +
                                                 " mm): velocities are of a closed pose (solve first)");
    }
    ws.motion_row_goal.resize(lin.rows.size());  // once per topology
    ws.motion_slot_rate.resize(model.coordinate_slots().size());
    // Per slot in core units: the active slots are the driven ones in slot order, the k-th takes rates[k].
    for (size_t s = 0, k = 0; s < joint_states.size(); ++s)
        ws.motion_slot_rate[s] = joint_states[s].driven ? rates[k++] / caller_unit(model.coordinate_slots()[s].quantity) : 0.0;
    ws.motion_velocity.resize(6 * static_cast<Eigen::Index>(ws.moving_bodies.size()));
    ws.motion_gradient.resizeLike(ws.motion_velocity);
    ws.motion_step.resizeLike(ws.motion_velocity);

    // A factorization of these rows (the same rows, from the solve that left this pose or from a
    // read-out of it) serves as it is; the refinement makes the answer the rows' own.
    const bool usable = lin.factored && lin.phase == Phase::Tracking && lin.rows_version == rows_version(model, state);
    bool converged = false;
    if (usable) {
        set_row_goals(ws);
        converged = refine(ws, out);
    }
    if (!converged) {
        out.factorized = !lin.factorization_is_current(state) || lin.phase != Phase::Tracking;
        current_linearization(model, state, workspaces);
        set_row_goals(ws);
        refine(ws, out);
    }
    double goal_size = 0.0;
    for (const auto& goal : ws.motion_row_goal) goal_size = std::max(goal_size, goal.lpNorm<Eigen::Infinity>());
    out.residual = misses_gradient(ws, ws.motion_velocity, ws.motion_gradient);
    out.limited_count = count_limited(model, state, ws.motion_slot_rate);
    out.met = out.residual <= kMetShare * goal_size && out.limited_count == 0;
    if (out.residual > kMetShare * goal_size) {
        // The chain cannot meet these rates (drives that conflict, a joint held at its limit): the
        // joints and the held limits hold, and the drives give.
        current_linearization(model, state, workspaces, nullptr, Phase::CompliantRates);
        out.factorized = true;
        set_row_goals(ws);
        refine(ws, out);
        out.residual = misses_gradient(ws, ws.motion_velocity, ws.motion_gradient);
    }
    store_velocities(model, state, ws);
    return out;
}

}  // namespace kj
