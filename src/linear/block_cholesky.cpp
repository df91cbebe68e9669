// Block-sparse Cholesky on the 6x6 blocks the solver assembles. CHOLMOD's AMD orders the block
// graph once per topology; the symbolic factorization (L's blocks with their fill, and the list of
// block updates each column makes) is computed once too. A numeric factorization is then dense 6x6
// arithmetic with no index search: the scalar LDL' on the same pattern spends most of its time on
// indices (docs/performance.md, the three backends side by side).
#include "block_system.hpp"

#include "../model/error.hpp"

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace kj {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

void quiet_error_handler(int, const char*, int, const char*) {}

// AMD on the block graph (the diagonal and each off-diagonal pair), postordered: block_order[k] is
// the block eliminated k-th.
std::vector<int> amd_block_order(const BlockPattern& pattern) {
    const int n = pattern.block_count;
    cholmod_common common{};
    cholmod_start(&common);
    common.print = 0;
    common.error_handler = quiet_error_handler;
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_AMD;
    common.postorder = true;
    const size_t entries = static_cast<size_t>(n) + pattern.off_diagonal.size();
    cholmod_triplet* triplet = cholmod_allocate_triplet(n, n, entries, 1, CHOLMOD_PATTERN, &common);
    std::vector<int> order;
    if (triplet) {
        int* ti = static_cast<int*>(triplet->i);
        int* tj = static_cast<int*>(triplet->j);
        size_t e = 0;
        for (int b = 0; b < n; ++b, ++e) ti[e] = tj[e] = b;
        for (const auto& [i, j] : pattern.off_diagonal) {
            ti[e] = i;
            tj[e] = j;
            ++e;
        }
        triplet->nnz = entries;
        cholmod_sparse* graph = cholmod_triplet_to_sparse(triplet, entries, &common);
        cholmod_free_triplet(&triplet, &common);
        cholmod_factor* symbolic = graph ? cholmod_analyze(graph, &common) : nullptr;
        if (graph) cholmod_free_sparse(&graph, &common);
        if (symbolic) {
            const int* perm = static_cast<const int*>(symbolic->Perm);
            order.assign(perm, perm + n);
            cholmod_free_factor(&symbolic, &common);
        }
    }
    const int status = common.status;
    cholmod_finish(&common);
    if (static_cast<int>(order.size()) != n) {
        throw Error(ErrorCode::NumericFailure, "CHOLMOD could not order the block graph (status " + std::to_string(status) + ")");
    }
    return order;
}

// In place: the lower triangle of symmetric `a` becomes its Cholesky factor L (the upper is zeroed),
// and `inverse` becomes L^-1; false if a pivot is not positive and finite. Plain loops on the fixed
// 6x6 size, unrolled: rolled, their loop control cost as much as the arithmetic (callgrind).
bool cholesky_with_inverse(Mat6& a, Mat6& inverse) {
    inverse.setZero();
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        double d = a(j, j);
#pragma GCC unroll 6
        for (int k = 0; k < j; ++k) d -= a(j, k) * a(j, k);
        if (!(d > 0.0) || !std::isfinite(d)) return false;
        d = std::sqrt(d);
        const double reciprocal = 1.0 / d;  // one division per column: the rest multiply
        a(j, j) = d;
        inverse(j, j) = reciprocal;
#pragma GCC unroll 6
        for (int i = j + 1; i < 6; ++i) {
            double v = a(i, j);
#pragma GCC unroll 6
            for (int k = 0; k < j; ++k) v -= a(i, k) * a(j, k);
            a(i, j) = v * reciprocal;
            a(j, i) = 0.0;
        }
    }
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
#pragma GCC unroll 6
        for (int i = j + 1; i < 6; ++i) {
            double v = 0.0;
#pragma GCC unroll 6
            for (int k = j; k < i; ++k) v -= a(i, k) * inverse(k, j);
            inverse(i, j) = v * inverse(i, i);
        }
    }
    return true;
}

// a * b^T column by column: each column of the result is a sum of a's columns, 6-vectors in packets.
inline Mat6 product_transposed(const Mat6& a, const Mat6& b) {
    Mat6 result;
    for (int j = 0; j < 6; ++j) {
        Vec6 column = a.col(0) * b(j, 0);
        for (int k = 1; k < 6; ++k) column += a.col(k) * b(j, k);
        result.col(j) = column;
    }
    return result;
}

inline void subtract_product_transposed(Mat6& c, const Mat6& a, const Mat6& b) {
    for (int j = 0; j < 6; ++j) {
        Vec6 column = a.col(0) * b(j, 0);
        for (int k = 1; k < 6; ++k) column += a.col(k) * b(j, k);
        c.col(j) -= column;
    }
}

class BlockCholeskySystem final : public BlockSystem {
public:
    explicit BlockCholeskySystem(const BlockPattern& pattern) : n_(pattern.block_count) {
        order_ = n_ > 0 ? amd_block_order(pattern) : std::vector<int>{};
        position_.assign(n_, 0);
        for (int k = 0; k < n_; ++k) position_[order_[k]] = k;
        analyse(pattern);
        work_.setZero(6 * n_);
    }

    bool factorize(const std::vector<Mat6>& diagonal, const std::vector<Mat6>& off_diagonal, double lambda) override {
        for (int k = 0; k < n_; ++k) {
            blocks_[k] = diagonal[order_[k]].selfadjointView<Eigen::Upper>();
            blocks_[k].diagonal().array() += lambda;
        }
        for (size_t s = n_; s < blocks_.size(); ++s) blocks_[s].setZero();
        for (size_t e = 0; e < off_diagonal.size(); ++e) {
            const Placement& p = placement_[e];
            if (p.transposed)
                blocks_[p.slot] = off_diagonal[e].transpose();
            else
                blocks_[p.slot] = off_diagonal[e];
        }
        double smallest = HUGE_VAL, largest = 0.0;
        for (int k = 0; k < n_; ++k) {
            Mat6& inverse = inverse_diagonal_[k];
            if (!cholesky_with_inverse(blocks_[k], inverse)) return false;
            smallest = std::min(smallest, blocks_[k].diagonal().minCoeff());
            largest = std::max(largest, blocks_[k].diagonal().maxCoeff());
            for (int s = column_start_[k]; s < column_start_[k + 1]; ++s)
                blocks_[s] = product_transposed(blocks_[s], inverse);  // L_ik = S_ik L_kk^-T
            for (int u = update_start_[k]; u < update_start_[k + 1]; ++u) {
                const Update& up = updates_[u];
                subtract_product_transposed(blocks_[up.target], blocks_[up.left], blocks_[up.right]);
            }
        }
        const double ratio = n_ > 0 ? smallest / largest : 1.0;
        rcond_ = ratio * ratio;  // as CHOLMOD estimates it: (min / max of L's diagonal)^2
        return true;
    }

    void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) override {
        for (int k = 0; k < n_; ++k) work_.segment<6>(6 * k) = rhs.segment<6>(6 * order_[k]);
        for (int k = 0; k < n_; ++k) {  // L y = b
            const Vec6 y = inverse_diagonal_[k] * work_.segment<6>(6 * k);
            work_.segment<6>(6 * k) = y;
            for (int s = column_start_[k]; s < column_start_[k + 1]; ++s) work_.segment<6>(6 * row_[s]).noalias() -= blocks_[s] * y;
        }
        for (int k = n_ - 1; k >= 0; --k) {  // L^T x = y
            Vec6 y = work_.segment<6>(6 * k);
            for (int s = column_start_[k]; s < column_start_[k + 1]; ++s)
                y.noalias() -= blocks_[s].transpose() * work_.segment<6>(6 * row_[s]);
            work_.segment<6>(6 * k).noalias() = inverse_diagonal_[k].transpose() * y;
        }
        for (int k = 0; k < n_; ++k) x.segment<6>(6 * order_[k]) = work_.segment<6>(6 * k);
    }

    double reciprocal_condition() const override { return rcond_; }

private:
    struct Placement {
        int slot = 0;
        bool transposed = false;  // the pattern's (i, j) block lands in L as (j, i)
    };
    struct Update {
        int target, left, right;  // blocks_[target] -= blocks_[left] * blocks_[right]^T
    };

    // Symbolic block elimination in the AMD order: column k of L holds the blocks below it that A has
    // plus the fill its elimination-tree children pass up.
    void analyse(const BlockPattern& pattern) {
        std::vector<std::vector<int>> rows(n_), children(n_);
        for (const auto& [i, j] : pattern.off_diagonal) {
            const int a = position_[i], b = position_[j];
            rows[std::min(a, b)].push_back(std::max(a, b));
        }
        for (int k = 0; k < n_; ++k) {
            std::vector<int>& column = rows[k];
            for (int child : children[k]) {
                for (int r : rows[child]) {
                    if (r > k) column.push_back(r);
                }
            }
            std::sort(column.begin(), column.end());
            column.erase(std::unique(column.begin(), column.end()), column.end());
            if (!column.empty()) children[column.front()].push_back(k);
        }
        column_start_.assign(n_ + 1, n_);
        for (int k = 0; k < n_; ++k) column_start_[k + 1] = column_start_[k] + static_cast<int>(rows[k].size());
        row_.assign(column_start_[n_], 0);
        for (int k = 0; k < n_; ++k) std::copy(rows[k].begin(), rows[k].end(), row_.begin() + column_start_[k]);
        blocks_.assign(column_start_[n_], Mat6::Zero());
        inverse_diagonal_.assign(n_, Mat6::Zero());

        const auto slot_of = [&](int r, int c) {
            if (r == c) return c;
            const auto at = std::lower_bound(rows[c].begin(), rows[c].end(), r);
            if (at == rows[c].end() || *at != r) throw Error(ErrorCode::NumericFailure, "block symbolic factorization is missing fill");
            return column_start_[c] + static_cast<int>(at - rows[c].begin());
        };
        placement_.resize(pattern.off_diagonal.size());
        for (size_t e = 0; e < pattern.off_diagonal.size(); ++e) {
            const int a = position_[pattern.off_diagonal[e].first], b = position_[pattern.off_diagonal[e].second];
            placement_[e] = Placement{slot_of(std::max(a, b), std::min(a, b)), a < b};
        }
        update_start_.assign(n_ + 1, 0);
        for (int k = 0; k < n_; ++k) {
            const std::vector<int>& column = rows[k];
            for (size_t q = 0; q < column.size(); ++q) {
                for (size_t p = q; p < column.size(); ++p) {
                    updates_.push_back(Update{slot_of(column[p], column[q]), column_start_[k] + static_cast<int>(p),
                                              column_start_[k] + static_cast<int>(q)});
                }
            }
            update_start_[k + 1] = static_cast<int>(updates_.size());
        }
    }

    int n_;
    std::vector<int> order_, position_;
    std::vector<int> column_start_, row_;  // off-diagonal blocks of column k: slots column_start_[k] .. column_start_[k+1]
    std::vector<Mat6> blocks_;             // slots [0, n): the diagonal blocks, then the off-diagonal ones
    std::vector<Mat6> inverse_diagonal_;   // L_kk^-1 (lower triangular)
    std::vector<Placement> placement_;     // per pattern off-diagonal block
    std::vector<int> update_start_;
    std::vector<Update> updates_;
    Eigen::VectorXd work_;
    double rcond_ = 1.0;
};

}  // namespace

std::unique_ptr<BlockSystem> make_block_cholesky_system(const BlockPattern& pattern) {
    return std::make_unique<BlockCholeskySystem>(pattern);
}

}  // namespace kj
