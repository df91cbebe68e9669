// A coupling's row: value_b - ratio * value_a - offset, scaled into mm like b's drive row, on the
// moving blocks of the two joints' up to four bodies (docs/solver-design.md, "Couplings").
#pragma once

#include "../linear/block_system.hpp"
#include "../model/joint_values.hpp"

#include <map>
#include <vector>

namespace kj {

class SolverWorkspace;
struct ResidualNorms;

struct CouplingRow {
    static constexpr int kMaxBlocks = 4;
    static constexpr int kMaxPairs = kMaxBlocks * (kMaxBlocks - 1) / 2;
    // Per topology: the distinct moving blocks the row touches, and for each of the two joints' bodies
    // (a's A, a's B, b's A, b's B) its place in that list, or -1 for the world or a fixed body.
    int block_count = 0;
    int block[kMaxBlocks] = {-1, -1, -1, -1};
    int place_of_body[4] = {-1, -1, -1, -1};
    // Per pair (i < k) of places: the off-diagonal slot, stored as (lower block, higher block).
    int pair_slot[kMaxPairs] = {};
    bool pair_transposed[kMaxPairs] = {};
    // Per evaluation.
    double residual = 0.0;
    Eigen::Matrix<double, 1, 6> jacobian[kMaxBlocks];
};

// Per topology: each coupling's blocks, their off-diagonal slots added to the pattern.
std::vector<CouplingRow> coupling_pattern(const Model& model, const std::vector<int>& moving_index, BlockPattern& pattern,
                                          std::map<std::pair<int, int>, int>& pair_slot);

// Every coupling's row at the evaluated joint rows (evaluate_rows calls it after the joints').
void evaluate_coupling_rows(const Model& model, SolverWorkspace& ws, ResidualNorms& norms);

// J^T J and J^T r of the coupling rows (weight 1, as structural rows).
void add_coupling_normal_blocks(SolverWorkspace& ws);
void add_coupling_gradient(SolverWorkspace& ws);

}  // namespace kj
