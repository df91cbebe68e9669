#include "block_system.hpp"

#include <Eigen/Cholesky>

namespace kj {
namespace {

class DenseSystem final : public BlockSystem {
public:
    explicit DenseSystem(const BlockPattern& pattern)
        : pattern_(pattern), matrix_(6 * pattern.block_count, 6 * pattern.block_count), llt_(6 * pattern.block_count) {}

    bool factorize(const std::vector<Mat6>& diagonal, const std::vector<Mat6>& off_diagonal, double lambda) override {
        matrix_.setZero();
        for (int b = 0; b < pattern_.block_count; ++b) matrix_.block<6, 6>(6 * b, 6 * b) = diagonal[b];
        for (size_t k = 0; k < pattern_.off_diagonal.size(); ++k) {
            const auto [i, j] = pattern_.off_diagonal[k];
            matrix_.block<6, 6>(6 * i, 6 * j) = off_diagonal[k];
        }
        matrix_.diagonal().array() += lambda;
        llt_.compute(matrix_);  // reads the upper triangle only
        return llt_.info() == Eigen::Success;
    }

    void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) override {
        x = rhs;
        llt_.solveInPlace(x);
    }

    double reciprocal_condition() const override {
        const auto d = llt_.matrixLLT().diagonal();
        if (d.size() == 0) return 1.0;
        const double ratio = d.minCoeff() / d.maxCoeff();
        return ratio * ratio;
    }

private:
    BlockPattern pattern_;
    Eigen::MatrixXd matrix_;
    Eigen::LLT<Eigen::MatrixXd, Eigen::Upper> llt_;
};

}  // namespace

std::unique_ptr<BlockSystem> make_dense_system(const BlockPattern& pattern) { return std::make_unique<DenseSystem>(pattern); }

}  // namespace kj
