// Numerical rank for the validation report. Dense column-pivoting QR while it is cheap; beyond that
// SuiteSparseQR's rank-revealing sparse QR (validation time only, never per step).
#include "validation.hpp"

#include "../model/error.hpp"

#include <Eigen/Dense>
#if KJ_WITH_SPQR
#include <SuiteSparseQR_C.h>
#endif

#include <algorithm>

namespace kj {

namespace {

constexpr int kDenseRankLimit = 1500;  // columns
constexpr double kRelativeRankTolerance = 1e-9;

int dense_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries) {
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(rows, cols);
    for (const auto& t : entries) dense(t.row(), t.col()) += t.value();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(dense);
    const double largest = qr.maxPivot();
    qr.setThreshold(kRelativeRankTolerance);
    return largest == 0.0 ? 0 : static_cast<int>(qr.rank());
}

#if KJ_WITH_SPQR
int sparse_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries) {
    cholmod_common common;
    cholmod_l_start(&common);
    common.print = 0;
    cholmod_triplet* t = cholmod_l_allocate_triplet(rows, cols, entries.size(), 0, CHOLMOD_REAL, &common);
    long rank = -1;
    if (t != nullptr) {
        auto* ti = static_cast<SuiteSparse_long*>(t->i);
        auto* tj = static_cast<SuiteSparse_long*>(t->j);
        auto* tx = static_cast<double*>(t->x);
        double largest = 0.0;
        for (size_t e = 0; e < entries.size(); ++e) {
            ti[e] = entries[e].row();
            tj[e] = entries[e].col();
            tx[e] = entries[e].value();
            largest = std::max(largest, std::abs(entries[e].value()));
        }
        t->nnz = entries.size();
        cholmod_sparse* a = cholmod_l_triplet_to_sparse(t, entries.size(), &common);
        cholmod_l_free_triplet(&t, &common);
        if (a != nullptr) {
            cholmod_sparse *q = nullptr, *r = nullptr;
            SuiteSparse_long* e = nullptr;
            rank = SuiteSparseQR_C_QR(SPQR_ORDERING_DEFAULT, kRelativeRankTolerance * largest * std::max(rows, cols), 0, a, &q, &r, &e,
                                      &common);
            if (q) cholmod_l_free_sparse(&q, &common);
            if (r) cholmod_l_free_sparse(&r, &common);
            if (e) cholmod_l_free(cols, sizeof(SuiteSparse_long), e, &common);
            cholmod_l_free_sparse(&a, &common);
        }
    }
    cholmod_l_finish(&common);
    if (rank < 0) throw Error(ErrorCode::NumericFailure, "SuiteSparseQR failed to factor the constraint Jacobian");
    return static_cast<int>(rank);
}
#else
// Built without SuiteSparseQR (GPL): large mechanisms take the dense path too, only slower.
int sparse_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries) { return dense_rank(rows, cols, entries); }
#endif

}  // namespace

int numerical_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries) {
    if (rows == 0 || cols == 0) return 0;
    return cols <= kDenseRankLimit ? dense_rank(rows, cols, entries) : sparse_rank(rows, cols, entries);
}

}  // namespace kj
