// Median and 99th percentile of per-step times, shared by the peer harnesses.
#pragma once

#include <algorithm>
#include <vector>

namespace kjbench {

inline void percentiles(std::vector<double> times, double& median, double& p99) {
    std::sort(times.begin(), times.end());
    median = times[times.size() / 2];
    p99 = times[std::min(times.size() - 1, static_cast<size_t>(0.99 * times.size()))];
}

}  // namespace kjbench
