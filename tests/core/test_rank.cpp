// Validation's rank: the sparse QR (Eigen's SparseQR, or SuiteSparseQR where the build opts in) and
// the dense column-pivoting QR agree with each other and with ranks made by construction.
#include "analysis/validation.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace kj {
namespace {

// Deterministic pseudo-random numbers (no standard distributions: the same on every platform).
struct Lcg {
    uint64_t state;
    double uniform() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    }
};

// A block-banded matrix like a chain's Jacobian (each row block touches two neighbouring 6-column
// blocks), with `dependent` of its rows replaced by combinations of two others: its rank is the row
// count less `dependent` while the independent rows stay independent, which the banded random blocks
// make overwhelmingly likely and the dense QR confirms.
std::vector<Eigen::Triplet<double>> chain_like(int blocks, int dependent, uint64_t seed, int* rows_out) {
    Lcg random{seed};
    const int rows_per_block = 5;
    const int rows = rows_per_block * (blocks - 1);
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(rows, 6 * blocks);
    for (int b = 0; b + 1 < blocks; ++b) {
        for (int r = 0; r < rows_per_block; ++r) {
            for (int c = 0; c < 12; ++c) dense(rows_per_block * b + r, 6 * b + c) = random.uniform() - 0.5;
        }
    }
    for (int d = 0; d < dependent; ++d) {
        const int target = static_cast<int>(random.uniform() * rows), source = (target + 1) % rows, other = (target + 7) % rows;
        dense.row(target) = 0.7 * dense.row(source) - 1.3 * dense.row(other);
    }
    std::vector<Eigen::Triplet<double>> entries;
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < dense.cols(); ++c) {
            if (dense(r, c) != 0.0) entries.emplace_back(r, c, dense(r, c));
        }
    }
    *rows_out = rows;
    return entries;
}

TEST(Rank, TheSparseAndDenseQrAgreeOnChainLikeMatrices) {
    for (const int blocks : {20, 120, 260}) {
        for (const int dependent : {0, 1, 7}) {
            int rows = 0;
            const std::vector<Eigen::Triplet<double>> entries = chain_like(blocks, dependent, 17u * blocks + dependent, &rows);
            const int cols = 6 * blocks;
            const int dense = dense_rank(rows, cols, entries);
            EXPECT_LE(dense, rows - dependent) << blocks << " blocks, " << dependent << " dependent rows";
            EXPECT_GE(dense, rows - 2 * dependent) << blocks << " blocks";  // a replaced row may have been a source
            EXPECT_EQ(sparse_rank(rows, cols, entries), dense) << blocks << " blocks, " << dependent << " dependent rows";
        }
    }
}

TEST(Rank, AZeroMatrixHasRankZeroOnBothPaths) {
    const std::vector<Eigen::Triplet<double>> none;
    EXPECT_EQ(dense_rank(30, 2000, none), 0);
    EXPECT_EQ(sparse_rank(30, 2000, none), 0);
}

}  // namespace
}  // namespace kj
