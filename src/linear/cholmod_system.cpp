// CHOLMOD behind BlockSystem. On our patterns simplicial beats supernodal, and building the matrix already permuted, then factoring with
// the natural ordering, avoids CHOLMOD's two permuted copies and their allocations on every factorization. CHOLMOD orders, analyses and
// factors first; later numeric factorizations reuse its factor's fixed pattern.
#include "block_system.hpp"
#include "fixed_pattern_ldl.hpp"

#include "../model/error.hpp"

#include <cholmod.h>

#include <algorithm>
#include <numeric>
#include <string>

namespace kj {
namespace {

// CHOLMOD reports through this instead of printing; the status is read back after each call.
void quiet_error_handler(int, const char*, int, const char*) {}

class CholmodSystem final : public BlockSystem {
public:
    explicit CholmodSystem(const BlockPattern& pattern) : pattern_(pattern), n_(6 * pattern.block_count) {
        cholmod_start(&common_);
        common_.print = 0;
        common_.error_handler = quiet_error_handler;
        common_.supernodal = CHOLMOD_SIMPLICIAL;
        common_.final_ll = false;
        try {
            build();
        } catch (...) {
            release();
            throw;
        }
    }

    ~CholmodSystem() override { release(); }

    bool factorize(const std::vector<Mat6>& diagonal, const std::vector<Mat6>& off_diagonal, double lambda) override {
        double* values = static_cast<double*>(matrix_->x);
        for (int b = 0; b < pattern_.block_count; ++b) {
            const int* slot = &diagonal_slots_[36 * b];
            for (int c = 0; c < 6; ++c) {
                for (int r = 0; r <= c; ++r) values[slot[6 * c + r]] = diagonal[b](r, c) + (r == c ? lambda : 0.0);
            }
        }
        for (size_t k = 0; k < off_diagonal.size(); ++k) {
            const int* slot = &off_diagonal_slots_[36 * k];
            for (int c = 0; c < 6; ++c) {
                for (int r = 0; r < 6; ++r) values[slot[6 * c + r]] = off_diagonal[k](r, c);
            }
        }
        // Once CHOLMOD has factored this pattern, its factor's structure is fixed: refactor its values.
        if (pattern_captured_) return refactor_.factorize(values, static_cast<double*>(factor_->x));
        const int ok = cholmod_factorize(matrix_, factor_, &common_);
        // LDL' stays simplicial and unit-diagonal, which solve() relies on.
        const bool factored = ok && common_.status == CHOLMOD_OK && factor_->minor == factor_->n && !factor_->is_ll && !factor_->is_super;
        if (factored && !pattern_captured_) {
            pattern_captured_ = refactor_.capture(n_, static_cast<const int*>(factor_->p), static_cast<const int*>(factor_->nz),
                                                  static_cast<const int*>(factor_->i), static_cast<const int*>(matrix_->p),
                                                  static_cast<const int*>(matrix_->i));
        }
        return factored;
    }

    // The triangular solves on the simplicial LDL' factor itself: cholmod_solve2 allocates an E
    // workspace on every call, even for simplicial factors. The factor's order is natural by
    // construction, so only our own permutation applies.
    void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) override {
        double* b = work_.data();
        for (int k = 0; k < n_; ++k) b[k] = rhs[permutation_[k]];
        const int* column_start = static_cast<const int*>(factor_->p);
        const int* column_count = static_cast<const int*>(factor_->nz);
        const int* row = static_cast<const int*>(factor_->i);
        const double* value = static_cast<const double*>(factor_->x);
        for (int j = 0; j < n_; ++j) {  // L y = b (unit diagonal)
            const int start = column_start[j], end = start + column_count[j];
            for (int p = start + 1; p < end; ++p) b[row[p]] -= value[p] * b[j];
        }
        for (int j = 0; j < n_; ++j) b[j] /= value[column_start[j]];  // D z = y
        for (int j = n_ - 1; j >= 0; --j) {                           // L^T x = z
            const int start = column_start[j], end = start + column_count[j];
            double sum = b[j];
            for (int p = start + 1; p < end; ++p) sum -= value[p] * b[row[p]];
            b[j] = sum;
        }
        for (int k = 0; k < n_; ++k) x[permutation_[k]] = b[k];
    }

    double reciprocal_condition() const override { return cholmod_rcond(factor_, const_cast<cholmod_common*>(&common_)); }

private:
    // Pattern of the upper triangle in original numbering, analysed once for a fill-reducing order;
    // then the permuted pattern, analysed with the natural order, becomes the matrix we refill.
    void build() {
        std::vector<std::pair<int, int>> entries;  // (row, col), row <= col, original numbering
        for (int b = 0; b < pattern_.block_count; ++b) {
            for (int c = 0; c < 6; ++c)
                for (int r = 0; r <= c; ++r) entries.emplace_back(6 * b + r, 6 * b + c);
        }
        for (const auto& [i, j] : pattern_.off_diagonal) {
            for (int c = 0; c < 6; ++c)
                for (int r = 0; r < 6; ++r) entries.emplace_back(6 * i + r, 6 * j + c);
        }
        permutation_ = fill_reducing_order(entries);
        std::vector<int> inverse(n_);
        for (int k = 0; k < n_; ++k) inverse[permutation_[k]] = k;

        // Permuted upper-triangle entries, sorted by column then row, and where each original entry lands.
        std::vector<std::pair<int, int>> permuted(entries.size());
        for (size_t e = 0; e < entries.size(); ++e) {
            int r = inverse[entries[e].first], c = inverse[entries[e].second];
            if (r > c) std::swap(r, c);
            permuted[e] = {c, r};
        }
        std::vector<int> order(entries.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](int x, int y) { return permuted[x] < permuted[y]; });

        matrix_ = cholmod_allocate_sparse(n_, n_, entries.size(), true, true, 1, CHOLMOD_REAL, &common_);
        check(matrix_ != nullptr, "cholmod_allocate_sparse");
        int* column_start = static_cast<int*>(matrix_->p);
        int* row_index = static_cast<int*>(matrix_->i);
        std::fill(column_start, column_start + n_ + 1, 0);
        std::vector<int> position(entries.size());
        for (size_t k = 0; k < order.size(); ++k) {
            const auto [c, r] = permuted[order[k]];
            row_index[k] = r;
            ++column_start[c + 1];
            position[order[k]] = static_cast<int>(k);
        }
        for (int c = 0; c < n_; ++c) column_start[c + 1] += column_start[c];
        std::fill(static_cast<double*>(matrix_->x), static_cast<double*>(matrix_->x) + entries.size(), 0.0);

        diagonal_slots_.assign(36 * pattern_.block_count, -1);
        off_diagonal_slots_.assign(36 * pattern_.off_diagonal.size(), -1);
        size_t e = 0;
        for (int b = 0; b < pattern_.block_count; ++b) {
            for (int c = 0; c < 6; ++c)
                for (int r = 0; r <= c; ++r) diagonal_slots_[36 * b + 6 * c + r] = position[e++];
        }
        for (size_t k = 0; k < pattern_.off_diagonal.size(); ++k) {
            for (int c = 0; c < 6; ++c)
                for (int r = 0; r < 6; ++r) off_diagonal_slots_[36 * k + 6 * c + r] = position[e++];
        }

        common_.nmethods = 1;
        common_.method[0].ordering = CHOLMOD_NATURAL;
        common_.postorder = false;
        factor_ = cholmod_analyze(matrix_, &common_);
        check(factor_ != nullptr, "cholmod_analyze");
        check(factor_->ordering == CHOLMOD_NATURAL && !factor_->is_super, "cholmod_analyze (natural simplicial order)");
        work_.assign(n_, 0.0);
    }

    std::vector<int> fill_reducing_order(const std::vector<std::pair<int, int>>& entries) {
        cholmod_triplet* triplet = cholmod_allocate_triplet(n_, n_, entries.size(), 1, CHOLMOD_PATTERN, &common_);
        check(triplet != nullptr, "cholmod_allocate_triplet");
        int* ti = static_cast<int*>(triplet->i);
        int* tj = static_cast<int*>(triplet->j);
        for (size_t e = 0; e < entries.size(); ++e) {
            ti[e] = entries[e].first;
            tj[e] = entries[e].second;
        }
        triplet->nnz = entries.size();
        cholmod_sparse* pattern = cholmod_triplet_to_sparse(triplet, entries.size(), &common_);
        cholmod_free_triplet(&triplet, &common_);
        check(pattern != nullptr, "cholmod_triplet_to_sparse");
        common_.nmethods = 1;
        common_.method[0].ordering = CHOLMOD_AMD;
        common_.postorder = true;
        cholmod_factor* symbolic = cholmod_analyze(pattern, &common_);
        cholmod_free_sparse(&pattern, &common_);
        check(symbolic != nullptr, "cholmod_analyze (ordering)");
        const int* perm = static_cast<const int*>(symbolic->Perm);
        std::vector<int> order(perm, perm + n_);
        cholmod_free_factor(&symbolic, &common_);
        return order;
    }

    void check(bool ok, const char* call) {
        if (!ok)
            throw Error(ErrorCode::NumericFailure, std::string(call) + " failed with CHOLMOD status " + std::to_string(common_.status));
    }

    void release() {
        if (matrix_) cholmod_free_sparse(&matrix_, &common_);
        if (factor_) cholmod_free_factor(&factor_, &common_);
        cholmod_finish(&common_);
    }

    BlockPattern pattern_;
    int n_;
    cholmod_common common_{};
    cholmod_sparse* matrix_ = nullptr;
    cholmod_factor* factor_ = nullptr;
    std::vector<double> work_;      // the right-hand side, solved in place
    std::vector<int> permutation_;  // permuted index k holds original unknown permutation_[k]
    std::vector<int> diagonal_slots_;
    std::vector<int> off_diagonal_slots_;
    FixedPatternLdl refactor_;
    bool pattern_captured_ = false;
};

}  // namespace

std::unique_ptr<BlockSystem> make_cholmod_system(const BlockPattern& pattern) { return std::make_unique<CholmodSystem>(pattern); }

}  // namespace kj
