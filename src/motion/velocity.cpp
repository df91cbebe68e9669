#include "velocity.hpp"

#include "../model/error.hpp"
#include "../model/input_checks.hpp"
#include "../model/mechanism.hpp"
#include "../solve/evaluation.hpp"
#include "../solve/solver.hpp"
#include "../solve/solver_workspace.hpp"

#include <Eigen/Eigenvalues>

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
// Misses (and steps) this small beside the largest rate (the velocity) are roundoff: refining ends.
constexpr double kRoundoffShare = 1e-13;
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

// The misses b - J v of the joints' rows, the couplings' (goal 0) and the floating groups' held
// roots (goal 0) into the workspace; returns the largest of a weighted row.
double row_misses(SolverWorkspace& ws, const Eigen::VectorXd& v) {
    double largest = 0.0;
    const Linearization& lin = ws.linearization;
    for (size_t j = 0; j < lin.rows.size(); ++j) {
        const JointRows& rows = lin.rows[j];
        Eigen::Matrix<double, kMaxJointRows, 1>& miss = ws.motion_row_miss[j];
        miss = ws.motion_row_goal[j];
        if (rows.block.count == 0) continue;
        const int a = ws.joint_block_a[j], b = ws.joint_block_b[j];
        if (a >= 0) miss.noalias() -= rows.block.jac_a * v.segment<6>(6 * a);
        if (b >= 0) miss.noalias() -= rows.block.jac_b * v.segment<6>(6 * b);
        for (int k = 0; k < rows.block.count; ++k) largest = std::max(largest, std::abs(miss(k)));
    }
    for (size_t c = 0; c < lin.coupling_rows.size(); ++c) {
        const CouplingRow& row = lin.coupling_rows[c];
        double miss = 0.0;
        for (int k = 0; k < row.block_count; ++k) miss -= row.jacobian[k].dot(v.segment<6>(6 * row.block[k]));
        ws.motion_coupling_miss[c] = miss;
        largest = std::max(largest, std::abs(miss));
    }
    return largest;
}

// gradient = J^T W (the misses row_misses left) for the velocity v they were taken at.
void misses_gradient(SolverWorkspace& ws, const Eigen::VectorXd& v, Eigen::VectorXd& gradient) {
    gradient.setZero();
    const Linearization& lin = ws.linearization;
    for (size_t j = 0; j < lin.rows.size(); ++j) {
        const JointRows& rows = lin.rows[j];
        if (rows.block.count == 0) continue;
        const int a = ws.joint_block_a[j], b = ws.joint_block_b[j];
        const Eigen::Matrix<double, kMaxJointRows, 1> weighted = rows.weight.cwiseProduct(ws.motion_row_miss[j]);
        if (a >= 0) gradient.segment<6>(6 * a).noalias() += rows.block.jac_a.transpose() * weighted;
        if (b >= 0) gradient.segment<6>(6 * b).noalias() += rows.block.jac_b.transpose() * weighted;
    }
    for (size_t c = 0; c < lin.coupling_rows.size(); ++c) {
        const CouplingRow& row = lin.coupling_rows[c];
        for (int k = 0; k < row.block_count; ++k)
            gradient.segment<6>(6 * row.block[k]).noalias() += row.jacobian[k].transpose() * ws.motion_coupling_miss[c];
    }
    // A floating group's rigid motion is held by one row per coordinate of its first body.
    for (int block : ws.floating_root_blocks) gradient.segment<6>(6 * block) -= v.segment<6>(6 * block);
}

// J^T W b at v = 0: only the drive rows have a goal.
void goal_gradient(const SolverWorkspace& ws, Eigen::VectorXd& gradient) {
    gradient.setZero();
    const Linearization& lin = ws.linearization;
    for (size_t j = 0; j < lin.rows.size(); ++j) {
        const JointRows& rows = lin.rows[j];
        const int a = ws.joint_block_a[j], b = ws.joint_block_b[j];
        for (int e = 0; e < rows.extra_count; ++e) {
            const int k = rows.structural + e;
            const double weighted = rows.weight(k) * ws.motion_row_goal[j](k);
            if (weighted == 0.0) continue;
            if (a >= 0) gradient.segment<6>(6 * a).noalias() += weighted * rows.block.jac_a.row(k).transpose();
            if (b >= 0) gradient.segment<6>(6 * b).noalias() += weighted * rows.block.jac_b.row(k).transpose();
        }
    }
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

// v from zero through the factorization at hand, refined against the rows until they are met to
// roundoff, or until the steps stop changing v (rates the rows cannot meet: their least-squares
// answer); false when neither happens within kMaxRefinements (a factorization of another pose).
bool refine(SolverWorkspace& ws, double goal_size, VelocityOutcome& out) {
    Eigen::VectorXd& v = ws.motion_velocity;
    v.setZero();
    goal_gradient(ws, ws.motion_gradient);
    for (out.refinements = 0; out.refinements < kMaxRefinements;) {
        ws.linearization.system->solve(ws.motion_gradient, ws.motion_step);
        ++out.refinements;
        if (!ws.motion_step.allFinite()) return false;
        v += ws.motion_step;
        out.residual = row_misses(ws, v);
        if (out.residual <= kRoundoffShare * goal_size) return true;
        if (ws.motion_step.lpNorm<Eigen::Infinity>() <= kRoundoffShare * v.lpNorm<Eigen::Infinity>()) return true;
        misses_gradient(ws, v, ws.motion_gradient);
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

// Refuses a pose without a solve or with an open chain, and sizes the scratch; the forward
// workspace, with this pose's tracking rows evaluated.
SolverWorkspace& prepare(const Model& model, State& state, Workspaces& workspaces) {
    if (state.report().termination == Termination::NoSolve)
        throw Error(ErrorCode::InvalidState, "no solve has run yet: velocities are of a solved pose (kj_mechanism_solve first)");
    SolverWorkspace& ws = workspaces.forward(model, state);
    if (ws.moving_bodies.empty()) return ws;
    Linearization& lin = ws.linearization;
    const bool rows_at_hand = lin.rows_epoch == state.epoch() && lin.rows_phase == Phase::Tracking;
    if (!rows_at_hand) evaluate_rows(model, state, ws, Phase::Tracking);
    const double open = open_chain_mm(lin);
    if (open > kOpenChainFactor * ws.tolerance(model.settings())) {
        throw Error(ErrorCode::InvalidState, "the chain is open at this pose (a row misses by " + std::to_string(open) +
                                                 " mm): velocities are of a closed pose (solve first)");
    }
    ws.motion_row_goal.resize(lin.rows.size());  // once per topology
    ws.motion_row_miss.resize(lin.rows.size());
    ws.motion_coupling_miss.resize(lin.coupling_rows.size());
    ws.motion_slot_rate.resize(model.coordinate_slots().size());
    ws.motion_velocity.resize(6 * static_cast<Eigen::Index>(ws.moving_bodies.size()));
    ws.motion_gradient.resizeLike(ws.motion_velocity);
    ws.motion_step.resizeLike(ws.motion_velocity);
    return ws;
}

// ws.motion_velocity for the slots' rates in ws.motion_slot_rate (core units).
void solve_slot_rates(const Model& model, State& state, Workspaces& workspaces, SolverWorkspace& ws, VelocityOutcome& out) {
    Linearization& lin = ws.linearization;
    // A factorization of these rows (the same rows, from the solve that left this pose or from a
    // read-out of it) serves as it is; the refinement makes the answer the rows' own.
    const bool usable = lin.factored && lin.phase == Phase::Tracking && lin.rows_version == rows_version(model, state);
    set_row_goals(ws);
    double goal_size = 0.0;
    for (const auto& goal : ws.motion_row_goal) goal_size = std::max(goal_size, goal.lpNorm<Eigen::Infinity>());
    if (!usable || !refine(ws, goal_size, out)) {
        out.factorized = !lin.factorization_is_current(state) || lin.phase != Phase::Tracking;
        current_linearization(model, state, workspaces);
        refine(ws, goal_size, out);
    }
    out.limited_count = count_limited(model, state, ws.motion_slot_rate);
    out.met = out.residual <= kMetShare * goal_size && out.limited_count == 0;
    if (out.residual > kMetShare * goal_size) {
        // The chain cannot meet these rates (drives that conflict, a joint held at its limit): the
        // joints and the held limits hold, and the drives give.
        current_linearization(model, state, workspaces, nullptr, Phase::CompliantRates);
        out.factorized = true;
        refine(ws, goal_size, out);
    }
}

size_t active_count(const State& state) {
    const auto& joint_states = state.joint_states();
    return static_cast<size_t>(
        std::count_if(joint_states.begin(), joint_states.end(), [](const JointState& joint_state) { return joint_state.driven; }));
}

}  // namespace

VelocityOutcome solve_velocities(const Model& model, State& state, Workspaces& workspaces, const double* rates, size_t count) {
    const size_t active = active_count(state);
    if (count != active) {
        throw Error(ErrorCode::InvalidArgument, "rate_count = " + std::to_string(count) + ", but the mechanism has " +
                                                    std::to_string(active) + " active coordinates (kj_mechanism_active_joint_count)");
    }
    for (size_t k = 0; k < count; ++k) {
        if (!std::isfinite(rates[k]) || std::abs(rates[k]) > kMaxMagnitude)
            throw Error(ErrorCode::InvalidArgument, "drive_rates[" + std::to_string(k) + "] = " + std::to_string(rates[k]) +
                                                        " is not a finite rate within +-1e9 per second");
    }
    SolverWorkspace& ws = prepare(model, state, workspaces);
    VelocityOutcome out;
    if (ws.moving_bodies.empty()) {
        Velocities& stored = state.mutable_velocities();
        stored.bodies.assign(model.bodies().size(), Vec6::Zero());
        stored.slot_rates.assign(model.coordinate_slots().size(), 0.0);
        stored.of_epoch = state.epoch();
        out.met = count == 0;
        return out;
    }
    // Per slot in core units: the active slots are the driven ones in slot order, the k-th takes rates[k].
    const auto& joint_states = state.joint_states();
    for (size_t s = 0, k = 0; s < joint_states.size(); ++s)
        ws.motion_slot_rate[s] = joint_states[s].driven ? rates[k++] / caller_unit(model.coordinate_slots()[s].quantity) : 0.0;
    solve_slot_rates(model, state, workspaces, ws, out);
    store_velocities(model, state, ws);
    return out;
}

size_t drive_jacobian(const Model& model, State& state, Workspaces& workspaces, int body, const Vec3* local_point, double* out,
                      size_t capacity) {
    model.require_body(body, "body");
    const size_t columns = active_count(state);
    const size_t rows = local_point ? 3 : 6;
    if (capacity < rows * columns) {
        throw Error(ErrorCode::InvalidArgument, "capacity = " + std::to_string(capacity) + " holds less than the " + std::to_string(rows) +
                                                    " x " + std::to_string(columns) + " Jacobian");
    }
    SolverWorkspace& ws = prepare(model, state, workspaces);
    const int block = ws.moving_bodies.empty() ? -1 : ws.moving_index[body];
    const Vec3 arm = local_point ? Vec3(state.poses()[body].rotation * *local_point) : Vec3::Zero();
    const auto& joint_states = state.joint_states();
    size_t column = 0;
    for (size_t s = 0; s < joint_states.size(); ++s) {
        if (!joint_states[s].driven) continue;
        Vec6 twist = Vec6::Zero();  // per unit rate of this slot, caller units
        if (block >= 0) {
            std::fill(ws.motion_slot_rate.begin(), ws.motion_slot_rate.end(), 0.0);
            ws.motion_slot_rate[s] = 1.0 / caller_unit(model.coordinate_slots()[s].quantity);
            VelocityOutcome outcome;
            solve_slot_rates(model, state, workspaces, ws, outcome);
            const Vec6 scaled = ws.motion_velocity.segment<6>(6 * block);
            twist << scaled.head<3>(), scaled.tail<3>() / ws.length_scale * kDegPerRad;
        }
        if (local_point) {
            const Vec3 point = twist.head<3>() + (twist.tail<3>() / kDegPerRad).cross(arm);
            for (int r = 0; r < 3; ++r) out[r * columns + column] = point(r);
        } else {
            for (int r = 0; r < 6; ++r) out[r * columns + column] = twist(r);
        }
        ++column;
    }
    return columns;
}

PointRates drive_rates_for_point_velocity(const Model& model, State& state, Workspaces& workspaces, int body, const Vec3& local_point,
                                          const Vec3& velocity, double* out_rates, size_t capacity) {
    if (!all_finite(local_point) || !all_finite(velocity) || velocity.lpNorm<Eigen::Infinity>() > kMaxMagnitude)
        throw Error(ErrorCode::InvalidArgument, "local_point and velocity must be finite (velocity within +-1e9 mm/s)");
    const size_t columns = active_count(state);
    if (capacity < columns) {
        throw Error(ErrorCode::InvalidArgument, "capacity = " + std::to_string(capacity) + " holds less than the " +
                                                    std::to_string(columns) + " active coordinates' rates");
    }
    std::vector<double>& jacobian = workspaces.forward(model, state).motion_jacobian;
    jacobian.resize(3 * columns);  // grows with the active coordinates only
    drive_jacobian(model, state, workspaces, body, &local_point, jacobian.data(), jacobian.size());
    const Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>> point(jacobian.data(), 3,
                                                                                            static_cast<Eigen::Index>(columns));
    // The least-squares rates of least norm: P^T (P P^T)^+ v, the 3 x 3 pseudo-inverse from its
    // eigenvalues, those below 1e-12 of the largest taken as zero (directions the drives cannot move
    // the point in).
    const Eigen::Matrix3d gram = point * point.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(gram);
    const Vec3 values = eigen.eigenvalues();
    const double cutoff = 1e-12 * values.maxCoeff();
    Vec3 along = eigen.eigenvectors().transpose() * velocity;
    for (int k = 0; k < 3; ++k) along(k) = values(k) > cutoff && values(k) > 0.0 ? along(k) / values(k) : 0.0;
    const Vec3 dual = eigen.eigenvectors() * along;
    Eigen::Map<Eigen::VectorXd> rates(out_rates, static_cast<Eigen::Index>(columns));
    rates.noalias() = point.transpose() * dual;
    PointRates result;
    result.miss = (point * rates - velocity).norm();
    result.reachable = result.miss <= kMetShare * std::max(velocity.norm(), 1e-300) || velocity.norm() == 0.0;
    return result;
}

}  // namespace kj
