#include "constraint_singularity.hpp"

#include "idle_spin.hpp"
#include "solver_workspace.hpp"

#include <cmath>

namespace kj {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// |W^1/2 J x|^2 over the rows at hand (joints, couplings, the floating roots' rows).
double rows_norm_sq(const SolverWorkspace& ws, const Eigen::VectorXd& x) {
    double sum = 0.0;
    const Linearization& lin = ws.linearization;
    for (size_t j = 0; j < lin.rows.size(); ++j) {
        const JointRows& rows = lin.rows[j];
        if (rows.block.count == 0) continue;
        Eigen::Matrix<double, kMaxJointRows, 1> rate = Eigen::Matrix<double, kMaxJointRows, 1>::Zero();
        const int a = ws.joint_block_a[j], b = ws.joint_block_b[j];
        if (a >= 0) rate.noalias() += rows.block.jac_a * x.segment<6>(6 * a);
        if (b >= 0) rate.noalias() += rows.block.jac_b * x.segment<6>(6 * b);
        sum += rows.weight.dot(rate.cwiseAbs2());
    }
    for (const CouplingRow& row : lin.coupling_rows) {
        double rate = 0.0;
        for (int k = 0; k < row.block_count; ++k) rate += row.jacobian[k].dot(x.segment<6>(6 * row.block[k]));
        sum += rate * rate;
    }
    for (int block : ws.floating_root_blocks) sum += x.segment<6>(6 * block).squaredNorm();
    return sum;
}

void find_idle_spins(const Model& model, SolverWorkspace& ws) {
    ws.idle_spins.clear();  // capacity: every candidate (per topology)
    for (size_t c = 0; c < ws.spin_candidates.size(); ++c) {
        Vec6 spin;
        const int body = ws.spin_candidates[c];
        if (idle_spin(model, ws, body, ws.spin_candidate_joints[c], spin))
            ws.idle_spins.emplace_back(ws.moving_index[body], spin.normalized());
    }
}

// x with the idle spins taken out, to unit length; false where nothing is left.
bool deflate(const SolverWorkspace& ws, Eigen::VectorXd& x) {
    for (const auto& [block, spin] : ws.idle_spins) x.segment<6>(6 * block) -= spin * spin.dot(x.segment<6>(6 * block));
    const double norm = x.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) return false;
    x /= norm;
    return true;
}

}  // namespace

double estimate_constraint_singularity(const Model& model, SolverWorkspace& ws, int iterations) {
    const Linearization& lin = ws.linearization;
    if (ws.moving_bodies.empty() || !lin.factored || lin.phase != Phase::Tracking || lin.rows_phase != Phase::Tracking) return -1.0;
    find_idle_spins(model, ws);
    Eigen::VectorXd& x = ws.singular_direction;
    // A fixed start, so that the measure is the same bits wherever it runs.
    x.setOnes();
    if (!deflate(ws, x)) return -1.0;
    for (int k = 0; k < iterations; ++k) {
        lin.system->solve(x, ws.singular_step);
        x.swap(ws.singular_step);
        if (!deflate(ws, x)) return -1.0;
    }
    // The Rayleigh quotient of the rows at hand: never below their smallest singular value squared.
    return std::sqrt(rows_norm_sq(ws, x));
}

}  // namespace kj
