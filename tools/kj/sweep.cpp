#include "cli_support.hpp"
#include "commands.hpp"
#include "mechanism_file.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace kjcli {

int sweep(const std::string& path, const std::string& keyframe, const std::string& drive, const StartOptions& start,
          const std::string& format) {
    LoadedMechanism loaded(path, keyframe);
    const kj_mechanism_id m = loaded.id();
    apply_tolerance(m, start);
    const size_t eq = drive.find('=');
    const size_t c1 = drive.find(':', eq), c2 = c1 == std::string::npos ? c1 : drive.find(':', c1 + 1);
    if (eq == std::string::npos || c2 == std::string::npos) throw Failure(kUsage, "--drive " + drive + ": expected NAME=FROM:TO:STEP");
    const int32_t joint = joint_named(m, drive.substr(0, eq));
    const double from = number(drive.substr(eq + 1, c1 - eq - 1), "FROM"), to = number(drive.substr(c1 + 1, c2 - c1 - 1), "TO");
    const double step = std::abs(number(drive.substr(c2 + 1), "STEP"));
    if (step == 0.0) throw Failure(kUsage, "--drive " + drive + ": STEP must not be 0");
    const long steps = static_cast<long>(std::floor(std::abs(to - from) / step + 1e-9)) + 1;
    if (steps > 100000000) throw Failure(kUsage, "--drive " + drive + ": more than 1e8 steps");
    const double direction = to >= from ? 1.0 : -1.0;
    const int32_t joints = count_of(m, true);
    const bool progress = isatty(STDERR_FILENO) && steps > 200;

    if (format == "csv") {
        std::printf("step,drive,clamped_to,converged,residual_mm,iterations");
        for (int32_t j = 0; j < joints; ++j) std::printf(",%s", name_of(m, j, true).c_str());
        std::printf("\n");
    } else if (format == "table") {
        std::printf("%8s %14s %12s %14s %6s\n", "step", "drive", "result", "residual_mm", "iters");
    }
    std::vector<double> values(joints);
    long unconverged = 0, clamped_steps = 0;
    for (long k = 0; k < steps; ++k) {
        const double value = from + direction * step * static_cast<double>(k);
        check(kj_joint_set_drive(m, joint, value), "drive");
        kj_solve_report r;
        if (k == 0)
            r = first_solve(m, start);
        else
            check(kj_mechanism_solve(m, &r), "solve");
        unconverged += r.converged ? 0 : 1;
        kj_joint_state driven{};
        check(kj_joint_get_state(m, joint, &driven), "joint state");
        const bool clamped = driven.drive_clamped != 0;
        clamped_steps += clamped ? 1 : 0;
        int32_t n = 0;
        check(kj_mechanism_get_joint_values(m, values.data(), joints, &n), "joint values");
        if (format == "csv") {
            std::printf("%ld,%.17g,", k, value);
            if (clamped) std::printf("%.17g", driven.drive_target);
            std::printf(",%d,%.6e,%d", r.converged, r.residual_mm, r.iterations);
            for (double v : values) std::printf(",%.17g", v);
            std::printf("\n");
        } else if (format == "json") {
            std::printf("{\"step\": %ld, \"drive\": %.17g, ", k, value);
            if (clamped) std::printf("\"clamped_to\": %.17g, ", driven.drive_target);
            std::printf("\"report\": %s, \"joint_values\": [", report_json(r).c_str());
            for (int32_t j = 0; j < joints; ++j) std::printf("%s%.17g", j ? ", " : "", values[j]);
            std::printf("]}\n");
        } else {
            std::printf("%8ld %14.6f %12s %14.3e %6d%s\n", k, value, kj_termination_string(r.termination), r.residual_mm, r.iterations,
                        clamped ? ("  clamped to " + number_text(driven.drive_target)).c_str() : "");
        }
        if (progress && (k % 50 == 0 || k + 1 == steps)) {
            const int width = 40, done = static_cast<int>(width * (k + 1) / steps);
            std::fprintf(stderr, "\r[%s%s] %ld/%ld", std::string(done, '#').c_str(), std::string(width - done, ' ').c_str(), k + 1, steps);
            if (k + 1 == steps) std::fprintf(stderr, "\n");
        }
    }
    if (unconverged > 0) std::fprintf(stderr, "kj: %ld of %ld steps did not converge\n", unconverged, steps);
    if (clamped_steps > 0) {
        std::fprintf(stderr, "kj: in %ld of %ld steps the drive lay beyond the joint's limits and was clamped to them\n", clamped_steps,
                     steps);
    }
    return unconverged > 0 ? kNotConverged : kOk;
}

}  // namespace kjcli
