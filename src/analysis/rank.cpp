// Numerical rank for the validation report. Dense column-pivoting QR while it is cheap; beyond that a
// rank-revealing sparse QR: Eigen's SparseQR (MPL-2.0) by default, SuiteSparseQR (GPL) where the build
// opts in with KJ_WITH_SPQR (validation time only, never per step).
#include "validation.hpp"

#include "../model/error.hpp"

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseQR>
#if KJ_WITH_SPQR
#include <SuiteSparseQR_C.h>
#endif

#include <algorithm>

namespace kj {

namespace {

constexpr int kDenseRankLimit = 1500;  // columns
constexpr double kRelativeRankTolerance = 1e-9;

// A sparse QR reveals dependent columns, not dependent rows: a wide matrix (fewer rows than 6 per
// body) is factored as its transpose, of the same rank. Factored as given, a wide chain-like matrix
// with one row a combination of two others counted its full row count, in Eigen's SparseQR and in
// SuiteSparseQR alike (Rank.TheSparseAndDenseQrAgreeOnChainLikeMatrices).
struct TallTriplets {
    int rows = 0, cols = 0;
    std::vector<Eigen::Triplet<double>> entries;
};

TallTriplets oriented_tall(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries) {
    TallTriplets tall{rows, cols, entries};
    if (rows >= cols) return tall;
    std::swap(tall.rows, tall.cols);
    for (auto& t : tall.entries) t = Eigen::Triplet<double>(t.col(), t.row(), t.value());
    return tall;
}

}  // namespace

int dense_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries) {
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(rows, cols);
    for (const auto& t : entries) dense(t.row(), t.col()) += t.value();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(dense);
    const double largest = qr.maxPivot();
    qr.setThreshold(kRelativeRankTolerance);
    return largest == 0.0 ? 0 : static_cast<int>(qr.rank());
}

#if KJ_WITH_SPQR
int sparse_rank(int rows_given, int cols_given, const std::vector<Eigen::Triplet<double>>& entries_given) {
    const TallTriplets tall = oriented_tall(rows_given, cols_given, entries_given);
    const int rows = tall.rows, cols = tall.cols;
    const std::vector<Eigen::Triplet<double>>& entries = tall.entries;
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
// Eigen's SparseQR with COLAMD ordering; a column whose remaining norm falls below the same tolerance
// SuiteSparseQR is given counts as dependent.
int sparse_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries) {
    const TallTriplets tall = oriented_tall(rows, cols, entries);
    Eigen::SparseMatrix<double> a(tall.rows, tall.cols);
    a.setFromTriplets(tall.entries.begin(), tall.entries.end());
    a.makeCompressed();
    double largest = 0.0;
    for (const auto& t : tall.entries) largest = std::max(largest, std::abs(t.value()));
    if (largest == 0.0) return 0;
    Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> qr;
    qr.setPivotThreshold(kRelativeRankTolerance * largest * std::max(rows, cols));
    qr.compute(a);
    if (qr.info() != Eigen::Success) throw Error(ErrorCode::NumericFailure, "the sparse QR failed to factor the constraint Jacobian");
    return static_cast<int>(qr.rank());
}
#endif

int numerical_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries) {
    if (rows == 0 || cols == 0) return 0;
    return cols <= kDenseRankLimit ? dense_rank(rows, cols, entries) : sparse_rank(rows, cols, entries);
}

}  // namespace kj
