#include "fixed_pattern_ldl.hpp"

#include <cmath>

namespace kj {

bool FixedPatternLdl::capture(int n, const int* l_start, const int* l_count, const int* l_row, const int* a_start, const int* a_row) {
    n_ = n;
    l_start_.assign(l_start, l_start + n);
    l_end_.resize(n);
    int total = 0;
    for (int j = 0; j < n; ++j) {
        l_end_[j] = l_start[j] + l_count[j];
        total = std::max(total, l_end_[j]);
        if (l_count[j] < 1 || l_row[l_start[j]] != j) return false;  // the diagonal comes first
        for (int p = l_start[j] + 1; p < l_end_[j]; ++p) {
            if (l_row[p] <= l_row[p - 1]) return false;  // rows ascending
        }
    }
    l_row_.assign(l_row, l_row + total);

    // Row lists of L's strict lower part, ordered by column.
    std::vector<int> per_row(n + 1, 0);
    for (int k = 0; k < n; ++k) {
        for (int p = l_start_[k] + 1; p < l_end_[k]; ++p) ++per_row[l_row_[p] + 1];
    }
    for (int j = 0; j < n; ++j) per_row[j + 1] += per_row[j];
    row_start_ = per_row;
    row_entry_.assign(per_row[n], 0);
    row_column_.assign(per_row[n], 0);
    std::vector<int> fill(per_row.begin(), per_row.end() - 1);
    for (int k = 0; k < n; ++k) {
        for (int p = l_start_[k] + 1; p < l_end_[k]; ++p) {
            const int slot = fill[l_row_[p]]++;
            row_entry_[slot] = p;
            row_column_[slot] = k;
        }
    }

    // A's lower triangle by columns, from its upper triangle by columns (a transpose of positions).
    std::vector<int> per_column(n + 1, 0);
    for (int c = 0; c < n; ++c) {
        for (int q = a_start[c]; q < a_start[c + 1]; ++q) ++per_column[a_row[q] + 1];
    }
    for (int j = 0; j < n; ++j) per_column[j + 1] += per_column[j];
    lower_start_ = per_column;
    lower_row_.assign(per_column[n], 0);
    lower_value_.assign(per_column[n], 0);
    std::vector<int> next(per_column.begin(), per_column.end() - 1);
    for (int c = 0; c < n; ++c) {
        for (int q = a_start[c]; q < a_start[c + 1]; ++q) {
            const int slot = next[a_row[q]]++;  // entry (r, c), r <= c, is (c, r) of column r below the diagonal
            lower_row_[slot] = c;
            lower_value_[slot] = q;
        }
    }
    work_.assign(n, 0.0);
    return true;
}

bool FixedPatternLdl::factorize(const double* a_values, double* l_values) {
    double* w = work_.data();
    for (int j = 0; j < n_; ++j) {
        for (int q = lower_start_[j]; q < lower_start_[j + 1]; ++q) w[lower_row_[q]] = a_values[lower_value_[q]];
        // Left-looking: subtract every earlier column k with L(j, k) != 0, from row j down.
        for (int e = row_start_[j]; e < row_start_[j + 1]; ++e) {
            const int k = row_column_[e], p = row_entry_[e];
            const double scaled = l_values[p] * l_values[l_start_[k]];  // L(j, k) D(k)
            for (int i = p; i < l_end_[k]; ++i) w[l_row_[i]] -= l_values[i] * scaled;
        }
        const double d = w[j];
        w[j] = 0.0;
        if (!(d > 0.0) || !std::isfinite(d)) {
            for (int p = l_start_[j] + 1; p < l_end_[j]; ++p) w[l_row_[p]] = 0.0;
            return false;
        }
        l_values[l_start_[j]] = d;
        for (int p = l_start_[j] + 1; p < l_end_[j]; ++p) {
            l_values[p] = w[l_row_[p]] / d;
            w[l_row_[p]] = 0.0;
        }
    }
    return true;
}

}  // namespace kj
