#include "constraint_singularity.hpp"

#include "idle_spin.hpp"
#include "solver_workspace.hpp"

#include <cmath>

namespace kj {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// The idle spins at the rows' pose, as unit columns of ws.idle_spins. The factorization's own pose
// may be another (the solve's last step before this one): its spins, along which it is all but
// singular, are then a little off these, and one back-substitution each turns them onto its own
// (A^-1 s is A's nearly null direction nearest s, to roundoff); then orthonormal.
void find_idle_spins(const Model& model, SolverWorkspace& ws) {
    ws.idle_spin_count = 0;
    for (size_t c = 0; c < ws.spin_candidates.size(); ++c) {
        Vec6 spin;
        const int body = ws.spin_candidates[c];
        if (!idle_spin(model, ws, body, ws.spin_candidate_joints[c], spin)) continue;
        auto column = ws.idle_spins.col(ws.idle_spin_count++);
        column.setZero();
        column.segment<6>(6 * ws.moving_index[body]) = spin.normalized();
    }
    const Linearization& lin = ws.linearization;
    for (int k = 0; k < ws.idle_spin_count; ++k) {
        auto column = ws.idle_spins.col(k);
        if (lin.factor_epoch != lin.rows_epoch) {
            ws.singular_direction = column;
            lin.system->solve(ws.singular_direction, ws.singular_step);
            column = ws.singular_step;
        }
        for (int earlier = 0; earlier < k; ++earlier) column -= ws.idle_spins.col(earlier).dot(column) * ws.idle_spins.col(earlier);
        column.normalize();
    }
}

// x with the idle spins taken out.
void deflate(const SolverWorkspace& ws, Eigen::VectorXd& x) {
    for (int k = 0; k < ws.idle_spin_count; ++k) x -= ws.idle_spins.col(k).dot(x) * ws.idle_spins.col(k);
}

}  // namespace

double estimate_constraint_singularity(const Model& model, SolverWorkspace& ws, int iterations) {
    const Linearization& lin = ws.linearization;
    if (ws.moving_bodies.empty() || !lin.factored || lin.phase != Phase::Tracking) return -1.0;
    find_idle_spins(model, ws);
    // From a fixed start, so that the measure is the same bits wherever it runs: x, then y = A^-1 x
    // for A = J^T W J + lambda I as factorized, whose Rayleigh quotient y.A y / y.y = y.x / y.y is
    // never below A's smallest eigenvalue (and comes nearer it the nearer the pose is to singular).
    Eigen::VectorXd& x = ws.singular_direction;
    Eigen::VectorXd& y = ws.singular_step;
    x.setOnes();
    deflate(ws, x);
    double quotient = -1.0;
    for (int k = 0; k < iterations; ++k) {
        const double norm = x.norm();
        if (!(norm > 0.0) || !std::isfinite(norm)) return -1.0;
        x /= norm;
        lin.system->solve(x, y);
        deflate(ws, y);
        const double squared = y.squaredNorm();
        if (!(squared > 0.0) || !std::isfinite(squared)) return -1.0;
        quotient = y.dot(x) / squared;
        x.swap(y);
    }
    // The direction, in x, to unit length; the damping the factorization added taken back out.
    x /= x.norm();
    return std::sqrt(std::max(0.0, quotient - lin.lambda));
}

const SolveReport& solve_report_singularity(const Model& model, State& state, Workspaces& workspaces) {
    SolveReport& report = state.mutable_report();
    if (std::isnan(report.constraint_singularity)) {
        report.constraint_singularity =
            state.epoch() == report.solved_epoch
                ? estimate_constraint_singularity(model, workspaces.forward(model, state), kSolveSingularityIterations)
                : kSingularityNotMeasured;
    }
    return report;
}

}  // namespace kj
