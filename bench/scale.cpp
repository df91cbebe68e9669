// The step of big mechanisms and their memory: scissor_N built, solved once from its built pose,
// assembled from a scrambled pose, then stepped along kj_bench's scissor trajectory; the process's
// peak resident size read after each phase. One size per process, so that peaks do not mix:
//   kj_scale STAGES [STEPS [LENGTH_SCALE_MM [TOLERANCE_MM]]]   prints "scissor_N bodies B joints J | phase peak_MiB ... | step median_us
//   p99_us"
// (docs/performance.md, "Big mechanisms").
#include "reference_mechanisms.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

void check(kj_status status, const char* what) {
    if (status != KJ_OK) {
        std::fprintf(stderr, "%s: %s\n", what, kj_last_error_message());
        std::exit(1);
    }
}

// VmHWM: the peak resident set size so far, MiB.
double peak_mib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
    }
    return -1.0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: kj_scale STAGES [STEPS [LENGTH_SCALE_MM [TOLERANCE_MM]]]\n");
        return 2;
    }
    const int stages = std::atoi(argv[1]), steps = argc > 2 ? std::atoi(argv[2]) : 20;
    std::printf("scissor_%d", stages);
    const double start = peak_mib();
    kj_mechanism_id m;
    check(kj_mechanism_create(&m), "create");
    kjref_scissor sc;
    check(kjref_build_scissor(m, stages, &sc), "build");
    if (argc > 3) {  // the solver's length scale (0: the mechanism's size, the default)
        kj_solver_settings settings;
        check(kj_mechanism_get_solver_settings(m, &settings), "settings");
        settings.length_scale_mm = std::atof(argv[3]);
        if (argc > 4) settings.tolerance_mm = std::atof(argv[4]);
        check(kj_mechanism_set_solver_settings(m, &settings), "length scale");
    }
    int32_t bodies = 0, joints = 0;
    check(kj_mechanism_body_count(m, &bodies), "bodies");
    check(kj_mechanism_joint_count(m, &joints), "joints");
    std::printf(" bodies %d joints %d | start %.1f built %.1f", bodies, joints, start, peak_mib());
    kj_solve_report report{};
    report.struct_size = sizeof report;
    check(kj_mechanism_solve(m, &report), "first solve");
    std::printf(" solved %.1f", peak_mib());
    std::vector<double> times;
    for (int k = 0; k < steps + 2; ++k) {
        const double angle = (30.0 + 5.0 * std::sin(2 * M_PI * k / 200)) * M_PI / 180.0;
        const auto t0 = std::chrono::steady_clock::now();
        check(kj_joint_set_drive(m, sc.span_drive, KJREF_SCISSOR_BAR * std::cos(angle)), "drive");
        check(kj_mechanism_solve(m, &report), "step");
        const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
        if (!report.converged) {
            std::fprintf(stderr, "scissor_%d step %d did not converge\n", stages, k);
            return 1;
        }
        if (k >= 2) times.push_back(us);
    }
    std::sort(times.begin(), times.end());
    std::printf(" stepped %.1f | step %.1f %.1f | last step: %d iterations, %d factorizations, singularity measure %.3g\n", peak_mib(),
                times[times.size() / 2], times[std::min(times.size() - 1, static_cast<size_t>(0.99 * static_cast<double>(times.size())))],
                report.iterations, report.factorizations, report.singularity_measure);
    kj_mechanism_destroy(m);
    return 0;
}
