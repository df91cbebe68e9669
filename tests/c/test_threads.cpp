// The threading contract: distinct mechanisms may be used from different threads at once. Four engine
// threads create, solve and destroy mechanisms of their own while a fifth runs batches; every result
// must equal the same work done on one thread. Run under ThreadSanitizer by scripts/test.sh.
#include "kinematic_joints/kj.h"
#include "reference_mechanisms.h"

#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

namespace {

// Runs `steps` forward steps on a fresh delta19 with phase `phase`; returns the platform's final pose.
kj_pose run_delta(double phase, int steps) {
    kj_mechanism_id m;
    kjref_delta19 d;
    kj_pose pose{};
    if (kj_mechanism_create(&m) != KJ_OK || kjref_build_delta19(m, &d) != KJ_OK) return pose;
    for (int k = 0; k < steps; ++k) {
        double q[3], tcp;
        kjref_delta19_forward_step(k, phase, q, &tcp);
        for (int i = 0; i < 3; ++i) kj_joint_set_drive(m, d.motor[i], q[i]);
        kj_joint_set_drive(m, d.tcp_rot, tcp);
        kj_mechanism_solve(m, nullptr);
    }
    kj_body_get_pose(m, d.platform, &pose);
    kj_mechanism_destroy(m);
    return pose;
}

}  // namespace

int main() {
    constexpr int kThreads = 4, kPerThread = 3, kSteps = 40;
    std::vector<kj_pose> expected(kThreads * kPerThread), got(kThreads * kPerThread);
    for (int i = 0; i < kThreads * kPerThread; ++i) expected[i] = run_delta(0.1 * i, kSteps);

    // A batch running beside the engine threads, on mechanisms of its own.
    kj_mechanism_id fleet[6];
    kjref_delta19 fleet_d[6];
    for (int j = 0; j < 6; ++j) {
        kj_mechanism_create(&fleet[j]);
        kjref_build_delta19(fleet[j], &fleet_d[j]);
    }
    int batch_failures = 0;
    std::thread batcher([&] {
        for (int k = 0; k < kSteps; ++k) {
            for (int j = 0; j < 6; ++j) kj_joint_set_drive(fleet[j], fleet_d[j].motor[0], 0.5 * k);
            batch_failures += kj_solve_batch(fleet, 6, 2, nullptr) == KJ_OK ? 0 : 1;
        }
    });
    std::vector<std::thread> engine;
    for (int t = 0; t < kThreads; ++t) {
        engine.emplace_back([&, t] {
            for (int i = 0; i < kPerThread; ++i) got[t * kPerThread + i] = run_delta(0.1 * (t * kPerThread + i), kSteps);
        });
    }
    for (std::thread& t : engine) t.join();
    batcher.join();
    for (int j = 0; j < 6; ++j) kj_mechanism_destroy(fleet[j]);

    int passed = 0, failed = 0;
    const bool identical = std::memcmp(expected.data(), got.data(), sizeof(kj_pose) * expected.size()) == 0;
    (identical ? passed : failed)++;
    (batch_failures == 0 ? passed : failed)++;
    if (!identical) std::fprintf(stderr, "threaded results differ from single-threaded ones\n");
    if (batch_failures) std::fprintf(stderr, "%d batches failed\n", batch_failures);
    std::printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
