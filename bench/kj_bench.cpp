// kj_bench: per-step cost of the reference cases. A readable table by default, or with --json one
// JSON object per line. --quick runs short trajectories (CI); --large adds scissor_3000; --backends
// repeats the mechanism cases on CHOLMOD's and the dense backend, beside the default block Cholesky. The peers
// (MuJoCo, Simbody; bench/peers/) run on the same delta19 trajectory when they were built in.
#include "coupled_mechanisms.hpp"
#include "kinematic_joints/kj.h"
#include "peers/peer_result.hpp"
#include "reference_mechanisms.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

struct CaseResult {
    std::string name;
    double median_us = 0, p99_us = 0, iterations_mean = 0, factorizations_mean = 0, max_residual_mm = 0;
    int steps = 0;
    int threads = 1;
    bool peer = false;
    double motor_error_deg = 0;  // peers: largest driven-joint error (ours meets the drives exactly)
};

CaseResult from_peer(const kjbench::PeerResult& p) {
    CaseResult r;
    r.name = p.name;
    r.median_us = p.median_us;
    r.p99_us = p.p99_us;
    r.max_residual_mm = p.max_residual_mm;
    r.steps = p.steps;
    r.peer = true;
    r.motor_error_deg = p.max_motor_error_deg;
    return r;
}

// Peers beside delta19_forward: how much slower, and how much larger their loop-closure residual is.
void print_peer_ratios(const std::vector<CaseResult>& results) {
    const CaseResult& ours = results.front();
    for (const CaseResult& r : results) {
        if (!r.peer) continue;
        std::printf("%-26s %7.1fx the time of delta19_forward, residual %.1e x ours, motor error %.2e deg\n", r.name.c_str(),
                    r.median_us / ours.median_us, r.max_residual_mm / std::max(ours.max_residual_mm, 1e-300), r.motor_error_deg);
    }
}

#define BENCH_CHECK(call)                                                            \
    do {                                                                             \
        if ((call) != KJ_OK) {                                                       \
            std::fprintf(stderr, "%s failed: %s\n", #call, kj_last_error_message()); \
            std::exit(1);                                                            \
        }                                                                            \
    } while (0)

// --backends: every mechanism case again on each linear backend (KJ_LINEAR_BACKEND_*).
int32_t g_backend = KJ_LINEAR_BACKEND_BLOCK_CHOLESKY;

void apply_backend(kj_mechanism_id m) {
    if (g_backend == KJ_LINEAR_BACKEND_BLOCK_CHOLESKY) return;  // the default, as every other case runs
    kj_solver_settings s;
    kj_solver_settings_init(&s, sizeof s);
    BENCH_CHECK(kj_mechanism_get_solver_settings(m, &s));
    s.linear_backend = g_backend;
    BENCH_CHECK(kj_mechanism_set_solver_settings(m, &s));
}

std::string backend_suffix() {
    return g_backend == KJ_LINEAR_BACKEND_CHOLMOD ? "_cholmod" : g_backend == KJ_LINEAR_BACKEND_DENSE ? "_dense" : "";
}

// Times `step(k)` (which sets the inputs and solves) over `steps` steps after `warmup` untimed ones.
CaseResult run_case(const std::string& name, kj_mechanism_id m, int warmup, int steps, const std::function<void(int)>& step) {
    std::vector<double> times;
    CaseResult r;
    r.name = name;
    r.steps = steps;
    long iterations = 0, factorizations = 0;
    for (int k = 0; k < warmup + steps; ++k) {
        const auto start = std::chrono::steady_clock::now();
        step(k);
        const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
        if (k < warmup) continue;
        kj_solve_report report;
        BENCH_CHECK(kj_mechanism_get_solve_report(m, &report));
        times.push_back(us);
        iterations += report.iterations;
        factorizations += report.factorizations;
        r.max_residual_mm = std::max(r.max_residual_mm, report.residual_mm);
    }
    std::sort(times.begin(), times.end());
    r.median_us = times[times.size() / 2];
    r.p99_us = times[std::min(times.size() - 1, static_cast<size_t>(0.99 * times.size()))];
    r.iterations_mean = static_cast<double>(iterations) / steps;
    r.factorizations_mean = static_cast<double>(factorizations) / steps;
    return r;
}

// A fresh delta19 for one case; `step(m, d, k)` sets step k's inputs and solves.
CaseResult delta19_case(const std::string& name, int warmup, int steps,
                        const std::function<void(kj_mechanism_id, const kjref_delta19&, int)>& step) {
    kj_mechanism_id m;
    kjref_delta19 d;
    BENCH_CHECK(kj_mechanism_create(&m));
    BENCH_CHECK(kjref_build_delta19(m, &d));
    apply_backend(m);
    CaseResult r = run_case(name + backend_suffix(), m, warmup, steps, [&](int k) { step(m, d, k); });
    kj_mechanism_destroy(m);
    return r;
}

void forward_step(kj_mechanism_id m, const kjref_delta19& d, int k) {
    kjref_delta19_drive_step(m, &d, k, 0.0, nullptr);
    kj_mechanism_solve(m, nullptr);
}

// The forward step and then the velocities of its pose for the motors' and the tool's rates (the
// trajectory's own rates are immaterial to the cost): the velocity solve's cost is this case's time
// minus delta19_forward's.
void forward_step_with_velocities(kj_mechanism_id m, const kjref_delta19& d, int k) {
    forward_step(m, d, k);
    const double rates[4] = {20.0 * std::sin(0.01 * k), -15.0, 5.0, 30.0};
    BENCH_CHECK(kj_mechanism_solve_velocities(m, rates, 4, nullptr));
}

// The velocities and then the accelerations of the step's pose: the acceleration solve's cost is this
// case's time minus delta19_velocities'.
void forward_step_with_motion(kj_mechanism_id m, const kjref_delta19& d, int k) {
    forward_step_with_velocities(m, d, k);
    const double accelerations[4] = {-40.0, 25.0 * std::cos(0.01 * k), 10.0, -60.0};
    BENCH_CHECK(kj_mechanism_solve_accelerations(m, accelerations, 4, nullptr));
}

// The platform's origin tracks the inverse trajectory of docs/reference-mechanisms.md (a tracked target).
void inverse_step(kj_mechanism_id m, const kjref_delta19& d, int k) {
    const kj_vec3 origin{0, 0, 0};
    const kj_vec3 target{150 * std::cos(2 * M_PI * k / 200), 150 * std::sin(2 * M_PI * k / 200),
                         d.platform_z + 100 * std::sin(2 * M_PI * k / 100)};
    kj_mechanism_set_target(m, d.platform, origin, target);
    kj_mechanism_solve(m, nullptr);
}

// A reference mechanism driven along a smooth trajectory: `build` makes it, `drive(m, k)` sets step k.
CaseResult mechanism_case(const std::string& name, int warmup, int steps, const std::function<int32_t(kj_mechanism_id)>& build,
                          const std::function<void(kj_mechanism_id, int32_t, int)>& drive) {
    kj_mechanism_id m;
    BENCH_CHECK(kj_mechanism_create(&m));
    const int32_t joint = build(m);
    apply_backend(m);
    CaseResult r = run_case(name + backend_suffix(), m, warmup, steps, [&](int k) {
        drive(m, joint, k);
        kj_mechanism_solve(m, nullptr);
    });
    kj_mechanism_destroy(m);
    return r;
}

CaseResult fourbar_case(int warmup, int steps) {
    return mechanism_case(
        "fourbar", warmup, steps,
        [](kj_mechanism_id m) {
            kjref_fourbar f;
            BENCH_CHECK(kjref_build_fourbar(m, 1, &f));
            return f.ground_crank;
        },
        [](kj_mechanism_id m, int32_t crank, int k) { kj_joint_set_drive(m, crank, 60.0 + 1.8 * k); });  // one turn per 200 steps
}

CaseResult gripper_case(int warmup, int steps) {
    return mechanism_case(
        "gripper", warmup, steps,
        [](kj_mechanism_id m) {
            kjref_gripper g;
            BENCH_CHECK(kjref_build_gripper(m, &g));
            return g.plunger_slide;
        },
        [](kj_mechanism_id m, int32_t plunger, int k) { kj_joint_set_drive(m, plunger, 25.0 + 15.0 * std::sin(2 * M_PI * k / 200)); });
}

// scissor_N: the bottom span swings the bar angle between 25 and 35 deg, one cycle per 200 steps.
CaseResult scissor_case(int stages, int warmup, int steps) {
    return mechanism_case(
        "scissor_" + std::to_string(stages), warmup, steps,
        [stages](kj_mechanism_id m) {
            kjref_scissor sc;
            BENCH_CHECK(kjref_build_scissor(m, stages, &sc));
            return sc.span_drive;
        },
        [](kj_mechanism_id m, int32_t span, int k) {
            const double angle = (30.0 + 5.0 * std::sin(2 * M_PI * k / 200)) * M_PI / 180.0;
            kj_joint_set_drive(m, span, KJREF_SCISSOR_BAR * std::cos(angle));
        });
}

// The new joint types and couplings: a screw jack cranked one turn per 200 steps, a gear train's
// motor likewise, and the 2F-85's right driver closing and opening (0 .. 40 deg) with the left one
// coupled to it.
CaseResult screw_jack_case(int warmup, int steps) {
    return mechanism_case("screw_jack", warmup, steps, kjbench::build_screw_jack,
                          [](kj_mechanism_id m, int32_t crank, int k) { kj_joint_set_drive(m, crank, 1.8 * k); });
}

CaseResult gear_train_case(int warmup, int steps) {
    return mechanism_case("gear_train", warmup, steps, kjbench::build_gear_train,
                          [](kj_mechanism_id m, int32_t motor, int k) { kj_joint_set_drive(m, motor, 1.8 * k); });
}

CaseResult robotiq_2f85_case(int warmup, int steps) {
    return mechanism_case(
        "robotiq_2f85", warmup, steps, [](kj_mechanism_id m) { return kjbench::build_robotiq_2f85(m, KJ_MODELS_DIR); },
        [](kj_mechanism_id m, int32_t driver, int k) { kj_joint_set_drive(m, driver, 20.0 - 20.0 * std::cos(2 * M_PI * k / 200)); });
}

// 100 delta19 copies, copy j's trajectory phase-shifted by 2 pi j / 100, solved by one kj_solve_batch
// per step. Reports are per batch: iterations and factorizations summed over the copies.
CaseResult batch100(int warmup, int steps, int threads) {
    constexpr int kCopies = 100;
    std::vector<kj_mechanism_id> ids(kCopies);
    std::vector<kjref_delta19> d(kCopies);
    std::vector<kj_solve_report> reports(kCopies);
    // The first report's size is the array's stride; 0 would mean 0.1.0's shorter reports, packed.
    for (kj_solve_report& rep : reports) rep.struct_size = sizeof rep;
    for (int j = 0; j < kCopies; ++j) {
        BENCH_CHECK(kj_mechanism_create(&ids[j]));
        BENCH_CHECK(kjref_build_delta19(ids[j], &d[j]));
    }
    std::vector<double> times;
    CaseResult r;
    r.name = "batch100_delta19";
    r.steps = steps;
    long iterations = 0, factorizations = 0;
    for (int k = 0; k < warmup + steps; ++k) {
        for (int j = 0; j < kCopies; ++j) {
            double q[3], tcp;
            kjref_delta19_forward_step(k, 2 * M_PI * j / kCopies, q, &tcp);
            for (int i = 0; i < 3; ++i) kj_joint_set_drive(ids[j], d[j].motor[i], q[i]);
            kj_joint_set_drive(ids[j], d[j].tcp_rot, tcp);
        }
        const auto start = std::chrono::steady_clock::now();
        BENCH_CHECK(kj_solve_batch(ids.data(), kCopies, threads, reports.data()));
        const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
        if (k < warmup) continue;
        times.push_back(us);
        for (const kj_solve_report& rep : reports) {
            iterations += rep.iterations;
            factorizations += rep.factorizations;
            r.max_residual_mm = std::max(r.max_residual_mm, rep.residual_mm);
        }
    }
    std::sort(times.begin(), times.end());
    r.median_us = times[times.size() / 2];
    r.p99_us = times[std::min(times.size() - 1, static_cast<size_t>(0.99 * times.size()))];
    r.iterations_mean = static_cast<double>(iterations) / steps;
    r.factorizations_mean = static_cast<double>(factorizations) / steps;
    r.threads = threads;
    for (kj_mechanism_id id : ids) kj_mechanism_destroy(id);
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    bool json = false, quick = false, large = false, backends = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--json") == 0)
            json = true;
        else if (std::strcmp(argv[i], "--quick") == 0)
            quick = true;
        else if (std::strcmp(argv[i], "--large") == 0)
            large = true;
        else if (std::strcmp(argv[i], "--backends") == 0)
            backends = true;
        else {
            std::fprintf(stderr, "usage: kj_bench [--json] [--quick] [--large] [--backends]\n");
            return 2;
        }
    }
    const int warmup = quick ? 20 : 200, steps = quick ? 200 : 2000;
    std::vector<CaseResult> results = {delta19_case("delta19_forward", warmup, steps, forward_step),
                                       delta19_case("delta19_velocities", warmup, steps, forward_step_with_velocities),
                                       delta19_case("delta19_motion", warmup, steps, forward_step_with_motion),
                                       delta19_case("delta19_inverse", warmup, steps, inverse_step),
                                       fourbar_case(warmup, steps),
                                       gripper_case(warmup, steps),
                                       scissor_case(1, warmup, steps),
                                       scissor_case(10, warmup, steps),
                                       scissor_case(100, warmup / 4, steps / 4),
                                       batch100(warmup / 4, steps / 4, 1),
                                       batch100(warmup / 4, steps / 4, 2)};
    results.push_back(scissor_case(1000, quick ? 2 : 10, quick ? 8 : 100));
    results.push_back(screw_jack_case(warmup, steps));
    results.push_back(gear_train_case(warmup, steps));
    results.push_back(robotiq_2f85_case(warmup, steps));
    if (large) results.push_back(scissor_case(3000, 2, quick ? 3 : 20));
    if (backends) {
        results.push_back(scissor_case(30, warmup / 4, steps / 4));
        for (int32_t backend : {KJ_LINEAR_BACKEND_CHOLMOD, KJ_LINEAR_BACKEND_DENSE}) {
            g_backend = backend;
            results.push_back(delta19_case("delta19_forward", warmup, steps, forward_step));
            results.push_back(delta19_case("delta19_inverse", warmup, steps, inverse_step));
            results.push_back(fourbar_case(warmup, steps));
            results.push_back(gripper_case(warmup, steps));
            results.push_back(scissor_case(1, warmup, steps));
            results.push_back(scissor_case(10, warmup, steps));
            results.push_back(scissor_case(30, warmup / 4, steps / 4));
            const bool dense = backend == KJ_LINEAR_BACKEND_DENSE;  // n^3: 34 ms a step at scissor_100
            results.push_back(scissor_case(100, 2, dense ? (quick ? 3 : 20) : steps / 4));
            if (!dense) results.push_back(scissor_case(1000, quick ? 2 : 10, quick ? 8 : 100));
        }
        g_backend = KJ_LINEAR_BACKEND_BLOCK_CHOLESKY;
    }
#ifdef KJ_BENCH_MUJOCO
    results.push_back(from_peer(kjbench::mujoco_delta19(warmup, steps)));
#endif
#ifdef KJ_BENCH_SIMBODY
    results.push_back(from_peer(kjbench::simbody_delta19_project(warmup, steps)));
    results.push_back(from_peer(kjbench::simbody_delta19_assembler(warmup / 4, steps / 4)));
#endif
    if (!json)
        std::printf("%-18s %10s %10s %8s %8s %16s %8s\n", "case", "median_us", "p99_us", "iters", "factors", "max_residual_mm", "threads");
    for (const CaseResult& r : results) {
        if (json) {
            std::printf(
                "{\"case\":\"%s\",\"median_us\":%.3f,\"p99_us\":%.3f,\"iterations_mean\":%.3f,\"factorizations_mean\":%.3f,"
                "\"max_residual_mm\":%.3e,\"threads\":%d",
                r.name.c_str(), r.median_us, r.p99_us, r.iterations_mean, r.factorizations_mean, r.max_residual_mm, r.threads);
            if (r.peer) {
                const CaseResult& ours = results.front();
                std::printf(",\"motor_error_deg\":%.3e,\"time_ratio_to_ours\":%.2f", r.motor_error_deg, r.median_us / ours.median_us);
            }
            std::printf("}\n");
        } else {
            std::printf("%-18s %10.2f %10.2f %8.2f %8.2f %16.3e %8d\n", r.name.c_str(), r.median_us, r.p99_us, r.iterations_mean,
                        r.factorizations_mean, r.max_residual_mm, r.threads);
        }
    }
    if (!json) print_peer_ratios(results);
    return 0;
}
