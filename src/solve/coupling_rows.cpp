#include "coupling_rows.hpp"

#include "evaluation.hpp"

#include <cmath>

namespace kj {

namespace {

// The place pairs (i < k) in the order pair_slot lists them.
constexpr int kPairFirst[CouplingRow::kMaxPairs] = {0, 0, 0, 1, 1, 2};
constexpr int kPairSecond[CouplingRow::kMaxPairs] = {1, 2, 3, 2, 3, 3};

}  // namespace

std::vector<CouplingRow> coupling_pattern(const Model& model, const std::vector<int>& moving_index, BlockPattern& pattern,
                                          std::map<std::pair<int, int>, int>& pair_slot) {
    std::vector<CouplingRow> rows(model.couplings().size());
    for (size_t c = 0; c < rows.size(); ++c) {
        const Coupling& coupling = model.couplings()[c];
        const Joint& a = model.joints()[coupling.spec.joint_a];
        const Joint& b = model.joints()[coupling.spec.joint_b];
        const int bodies[4] = {a.spec.body_a, a.spec.body_b, b.spec.body_a, b.spec.body_b};
        CouplingRow& row = rows[c];
        for (int k = 0; k < 4; ++k) {
            const int block = bodies[k] == kGround ? -1 : moving_index[bodies[k]];
            if (block < 0) continue;
            int place = 0;
            while (place < row.block_count && row.block[place] != block) ++place;
            if (place == row.block_count) row.block[row.block_count++] = block;
            row.place_of_body[k] = place;
        }
        for (int p = 0; p < CouplingRow::kMaxPairs; ++p) {
            if (kPairSecond[p] >= row.block_count) continue;
            const int first = row.block[kPairFirst[p]], second = row.block[kPairSecond[p]];
            const std::pair<int, int> key{std::min(first, second), std::max(first, second)};
            auto [it, inserted] = pair_slot.emplace(key, static_cast<int>(pattern.off_diagonal.size()));
            if (inserted) pattern.off_diagonal.push_back(key);
            row.pair_slot[p] = it->second;
            row.pair_transposed[p] = first > second;
        }
    }
    return rows;
}

void evaluate_coupling_rows(const Model& model, SolverWorkspace& ws, ResidualNorms& norms) {
    const auto& couplings = model.couplings();
    for (size_t c = 0; c < couplings.size(); ++c) {
        const Coupling& coupling = couplings[c];
        const JointValueRow& a = ws.linearization.slot_row(coupling.slot_a);
        const JointValueRow& b = ws.linearization.slot_row(coupling.slot_b);
        CouplingRow& row = ws.linearization.coupling_rows[c];
        // In mm as b's drive row is: b's row scale times the miss in b's value.
        const double scale = b.row_scale;
        row.residual = scale * (ws.linearization.slot_values[coupling.slot_b] -
                                coupling.ratio * ws.linearization.slot_values[coupling.slot_a] - coupling.offset);
        for (int k = 0; k < row.block_count; ++k) row.jacobian[k].setZero();
        // The rows' Jacobians are of row_scale times the value.
        const double weight_of_a = -coupling.ratio * scale / a.row_scale;
        const Eigen::Matrix<double, 1, 6>* parts[4] = {&a.jac_a, &a.jac_b, &b.jac_a, &b.jac_b};
        for (int k = 0; k < 4; ++k) {
            const int place = row.place_of_body[k];
            if (place >= 0) row.jacobian[place].noalias() += (k < 2 ? weight_of_a : 1.0) * *parts[k];
        }
        const double r = std::abs(row.residual);
        const bool angle = model.coordinate_slots()[coupling.slot_b].quantity == Quantity::Angle;
        double& squares = angle ? norms.structural_misalignment_sq : norms.structural_position_sq;
        squares = std::max(squares, r * r);
        norms.cost += r * r;
        if (r > norms.structural) {
            norms.structural = r;
            norms.worst_joint = coupling.spec.joint_b;
        }
    }
}

void add_coupling_normal_blocks(SolverWorkspace& ws) {
    for (const CouplingRow& row : ws.linearization.coupling_rows) {
        for (int k = 0; k < row.block_count; ++k) ws.diagonal[row.block[k]].noalias() += row.jacobian[k].transpose() * row.jacobian[k];
        for (int p = 0; p < CouplingRow::kMaxPairs; ++p) {
            if (kPairSecond[p] >= row.block_count) continue;
            const auto& first = row.jacobian[kPairFirst[p]];
            const auto& second = row.jacobian[kPairSecond[p]];
            Mat6& off = ws.off_diagonal[row.pair_slot[p]];
            if (row.pair_transposed[p])
                off.noalias() += second.transpose() * first;
            else
                off.noalias() += first.transpose() * second;
        }
    }
}

void add_coupling_gradient(SolverWorkspace& ws) {
    for (const CouplingRow& row : ws.linearization.coupling_rows) {
        for (int k = 0; k < row.block_count; ++k)
            ws.gradient.segment<6>(6 * row.block[k]).noalias() += row.jacobian[k].transpose() * row.residual;
    }
}

}  // namespace kj
