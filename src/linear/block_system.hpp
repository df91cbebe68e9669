// The one interface the solver has to linear algebra: a symmetric positive definite system whose
// sparsity is a fixed pattern of 6x6 blocks (one per moving body and one per jointed pair).
#pragma once

#include <Eigen/Core>

#include <memory>
#include <utility>
#include <vector>

namespace kj {

using Mat6 = Eigen::Matrix<double, 6, 6>;

struct BlockPattern {
    int block_count = 0;                            // moving bodies
    std::vector<std::pair<int, int>> off_diagonal;  // (i, j), i < j, each once
};

class BlockSystem {
public:
    virtual ~BlockSystem() = default;
    // Factor [diag | upper off-diagonal blocks] + lambda * I. False if not positive definite.
    virtual bool factorize(const std::vector<Mat6>& diagonal, const std::vector<Mat6>& off_diagonal, double lambda) = 0;
    // x = A^-1 rhs with the last factorization; allocates nothing.
    virtual void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) = 0;
    // Rough reciprocal condition number of the last factorization.
    virtual double reciprocal_condition() const = 0;
};

// Block-sparse Cholesky on the 6x6 blocks in CHOLMOD's AMD order of the block graph: the solver's backend.
std::unique_ptr<BlockSystem> make_block_cholesky_system(const BlockPattern& pattern);
// CHOLMOD simplicial LDL', analysed once for the pattern, the matrix built in its fill-reducing order.
std::unique_ptr<BlockSystem> make_cholmod_system(const BlockPattern& pattern);
// Eigen dense LLT: for tiny mechanisms and as an independent cross-check.
std::unique_ptr<BlockSystem> make_dense_system(const BlockPattern& pattern);

}  // namespace kj
