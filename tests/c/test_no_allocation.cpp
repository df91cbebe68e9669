// The per-step path allocates nothing: malloc and operator new, interposed here for the whole process
// (the library and CHOLMOD included), count the allocations made during 1000 forward solves,
// 1000 tracked inverse solves and 100 batches, after a warm-up that builds the workspaces.
// Not in sanitizer builds: ASan intercepts malloc itself.
#include "kinematic_joints/kj.h"
#include "reference_mechanisms.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void __libc_free(void*);
}

static std::atomic<long> allocations{0};

extern "C" void* malloc(size_t n) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_malloc(n);
}
extern "C" void* calloc(size_t n, size_t size) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, size_t n) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_realloc(p, n);
}
extern "C" void free(void* p) { __libc_free(p); }

void* operator new(size_t n) {
    void* p = malloc(n);
    if (!p) throw std::bad_alloc();
    return p;
}
void* operator new[](size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, size_t) noexcept { free(p); }
void operator delete[](void* p, size_t) noexcept { free(p); }

static int passed = 0, failed = 0;

static void expect_none(const char* what, long count) {
    if (count == 0) {
        ++passed;
    } else {
        ++failed;
        std::fprintf(stderr, "%s: %ld allocations\n", what, count);
    }
}

static void drive_forward(kj_mechanism_id m, const kjref_delta19& d, int k) {
    double q[3], tcp;
    kjref_delta19_forward_step(k, 0.0, q, &tcp);
    for (int i = 0; i < 3; ++i) kj_joint_set_drive(m, d.motor[i], q[i]);
    kj_joint_set_drive(m, d.tcp_rot, tcp);
}

int main() {
    kj_mechanism_id forward, inverse, fleet[8];
    kjref_delta19 df, di, dfleet[8];
    kj_mechanism_create(&forward);
    kj_mechanism_create(&inverse);
    kjref_build_delta19(forward, &df);
    kjref_build_delta19(inverse, &di);
    for (int j = 0; j < 8; ++j) {
        kj_mechanism_create(&fleet[j]);
        kjref_build_delta19(fleet[j], &dfleet[j]);
    }
    const kj_vec3 origin{0, 0, 0};
    auto target_at = [&](int k) {
        return kj_vec3{150 * std::cos(2 * M_PI * k / 200), 150 * std::sin(2 * M_PI * k / 200),
                       di.platform_z + 100 * std::sin(2 * M_PI * k / 100)};
    };
    kj_solve_report report;
    int unconverged = 0;
    const double rates[4] = {20.0, -15.0, 5.0, 30.0};            // deg/s: the motors' and the tool's
    const double accelerations[4] = {-40.0, 25.0, 10.0, -60.0};  // deg/s^2
    // Warm-up: workspaces, the pool's threads and the batch buffers come into being here.
    for (int k = 0; k < 50; ++k) {
        drive_forward(forward, df, k);
        kj_mechanism_solve(forward, nullptr);
        kj_mechanism_solve_velocities(forward, rates, 4, nullptr);
        kj_mechanism_solve_accelerations(forward, accelerations, 4, nullptr);
        kj_mechanism_set_target(inverse, di.platform, origin, target_at(k));
        kj_mechanism_solve(inverse, nullptr);
        for (int j = 0; j < 8; ++j) drive_forward(fleet[j], dfleet[j], k);
        kj_solve_batch(fleet, 8, 2, nullptr);
    }

    allocations = 0;
    for (int k = 50; k < 1050; ++k) {
        drive_forward(forward, df, k);
        kj_mechanism_solve(forward, &report);
        unconverged += report.converged ? 0 : 1;
    }
    expect_none("1000 forward solves", allocations.load());

    allocations = 0;
    kj_velocity_report velocities;
    velocities.struct_size = sizeof velocities;
    kj_twist twists[32];
    int32_t twist_count = 0;
    for (int k = 1050; k < 2050; ++k) {
        drive_forward(forward, df, k);
        kj_mechanism_solve(forward, &report);
        kj_mechanism_solve_velocities(forward, rates, 4, &velocities);
        kj_mechanism_get_body_velocities(forward, twists, 32, &twist_count);
        kj_mechanism_solve_accelerations(forward, accelerations, 4, &velocities);
        kj_mechanism_get_body_accelerations(forward, twists, 32, &twist_count);
        unconverged += report.converged && velocities.met ? 0 : 1;
    }
    expect_none("1000 forward solves, each with its velocities and accelerations", allocations.load());

    allocations = 0;
    for (int k = 50; k < 1050; ++k) {
        kj_mechanism_set_target(inverse, di.platform, origin, target_at(k));
        kj_mechanism_solve(inverse, &report);
        unconverged += report.reachable ? 0 : 1;
    }
    expect_none("1000 tracked inverse solves", allocations.load());

    allocations = 0;
    kj_solve_report reports[8];
    reports[0].struct_size = sizeof reports[0];
    for (int k = 50; k < 150; ++k) {
        for (int j = 0; j < 8; ++j) drive_forward(fleet[j], dfleet[j], k);
        kj_solve_batch(fleet, 8, 2, reports);
        for (int j = 0; j < 8; ++j) unconverged += reports[j].converged ? 0 : 1;
    }
    expect_none("100 batches of 8 on 2 threads", allocations.load());
    if (unconverged == 0)
        ++passed;
    else {
        ++failed;
        std::fprintf(stderr, "%d solves did not converge\n", unconverged);
    }

    std::printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
