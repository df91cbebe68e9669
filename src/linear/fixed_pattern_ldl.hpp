// Numeric LDL' refactorization on a factor pattern CHOLMOD has already computed. CHOLMOD's
// simplicial factorization recomputes the pattern on every call: on delta19 it spends 141k
// instructions on 12k flops. With the pattern fixed per topology, a left-looking pass does the flops
// and little else, writing into CHOLMOD's own factor so its solves and rcond still apply.
#pragma once

#include <vector>

namespace kj {

class FixedPatternLdl {
public:
    // L in CHOLMOD's simplicial layout (column j at column_start[j], column_count[j] entries, the
    // diagonal first, rows ascending); A as the upper triangle in CSC. False if L's rows are not
    // sorted (the kernel relies on it): the caller keeps factoring with CHOLMOD.
    bool capture(int n, const int* l_start, const int* l_count, const int* l_row, const int* a_start, const int* a_row);
    // LDL' of A (values in A's CSC order) into L's values; false if a pivot is not positive and finite.
    bool factorize(const double* a_values, double* l_values);

private:
    int n_ = 0;
    std::vector<int> l_start_, l_end_, l_row_;
    std::vector<int> row_start_, row_entry_;                  // per row j: positions in L of the entries L(j, k), k < j
    std::vector<int> row_column_;                             // and their columns k
    std::vector<int> lower_start_, lower_row_, lower_value_;  // column j of A's lower triangle: (row, position in A)
    std::vector<double> work_;
};

}  // namespace kj
