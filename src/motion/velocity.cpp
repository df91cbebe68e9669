#include "velocity.hpp"

#include "../model/error.hpp"
#include "../model/input_checks.hpp"
#include "../solve/solver_workspace.hpp"
#include "motion_rows.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

namespace kj {

namespace {

// The goal of every row's rate: the drive rows' from the slots' rates (row scale times the rate),
// zero for the structural, limit and coupling rows.
void set_rate_goals(SolverWorkspace& ws) {
    const auto& rows = ws.linearization.rows;
    for (size_t j = 0; j < rows.size(); ++j) {
        Eigen::Matrix<double, kMaxJointRows, 1>& goal = ws.motion_row_goal[j];
        goal.setZero();
        for (int e = 0; e < rows[j].extra_count; ++e) {
            if (rows[j].extra[e] == ExtraRow::Drive)
                goal(rows[j].structural + e) = rows[j].extra_scale[e] * ws.motion_slot_goal[rows[j].extra_slot[e]];
        }
    }
    std::fill(ws.motion_coupling_goal.begin(), ws.motion_coupling_goal.end(), 0.0);
}

void solve_slot_rates(const Model& model, State& state, Workspaces& workspaces, SolverWorkspace& ws, MotionOutcome& out) {
    set_rate_goals(ws);
    solve_row_goals(model, state, workspaces, ws, out);
    out.limited_count = count_limited(model, state, ws.motion_slot_goal);
    out.met = out.met && out.limited_count == 0;
}

void store_velocities(const Model& model, State& state, const SolverWorkspace& ws) {
    Velocities& out = state.mutable_velocities();
    const Eigen::VectorXd& v = ws.motion_solution;
    out.bodies.resize(model.bodies().size());
    for (size_t b = 0; b < out.bodies.size(); ++b) {
        const Vec6 twist = ws.moving_bodies.empty() ? Vec6::Zero() : block_rates(v, ws.moving_index[b]);
        out.bodies[b] << twist.head<3>(), twist.tail<3>() / ws.length_scale;
    }
    const auto& slots = model.coordinate_slots();
    out.slot_rates.assign(slots.size(), 0.0);
    for (size_t s = 0; s < slots.size() && !ws.moving_bodies.empty(); ++s) {
        if (!slots[s].drivable) continue;
        const int slot = static_cast<int>(s);
        out.slot_rates[s] = slot_row_rate(model, ws, v, slot) / ws.linearization.slot_row(slot).row_scale;
    }
    out.of_epoch = state.epoch();
    state.mutable_accelerations().of_epoch = ~std::uint64_t{0};  // of other velocities
}

}  // namespace

MotionOutcome solve_velocities(const Model& model, State& state, Workspaces& workspaces, const double* rates, size_t count) {
    check_active_values(state, rates, count, "drive_rates");
    SolverWorkspace& ws = prepare_motion(model, state, workspaces);
    MotionOutcome out;
    if (ws.moving_bodies.empty()) {
        out.met = count == 0;
    } else {
        set_slot_goals(model, state, ws, rates);
        solve_slot_rates(model, state, workspaces, ws, out);
    }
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
    SolverWorkspace& ws = prepare_motion(model, state, workspaces);
    const int block = ws.moving_bodies.empty() ? -1 : ws.moving_index[body];
    const Vec3 arm = local_point ? Vec3(state.poses()[body].rotation * *local_point) : Vec3::Zero();
    const auto& joint_states = state.joint_states();
    size_t column = 0;
    for (size_t s = 0; s < joint_states.size(); ++s) {
        if (!joint_states[s].driven) continue;
        Vec6 twist = Vec6::Zero();  // per unit rate of this slot, caller units
        if (block >= 0) {
            std::fill(ws.motion_slot_goal.begin(), ws.motion_slot_goal.end(), 0.0);
            ws.motion_slot_goal[s] = 1.0 / caller_unit(model.coordinate_slots()[s].quantity);
            MotionOutcome outcome;
            solve_slot_rates(model, state, workspaces, ws, outcome);
            const Vec6 scaled = ws.motion_solution.segment<6>(6 * block);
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
    result.reachable = result.miss <= kMotionMetShare * std::max(velocity.norm(), 1e-300) || velocity.norm() == 0.0;
    return result;
}

}  // namespace kj
