// Hashes of trajectories that must give the same bits on every platform (docs/platforms.md): delta19's
// 1000 forward steps, the 100-stage scissor and random closed chains. One line per case: the hash of
// its inputs (the assembled poses and the drive values, so that a difference in the test's own
// arithmetic is told apart from the library's), the hash of every pose after every step, and the last pose in hexadecimal.
// scripts/test.sh runs it on Linux x86_64, under Wine and under qemu, and compares the lines.
// Exit 1 if a step fails outright (an error status); a solve that does not converge is hashed as it is.
#include "kinematic_joints/kj.h"
#include "reference_mechanisms.h"

#include "../random/chain_mechanism.hpp"
#include "../random/random_chain.hpp"
#include "math/portable_math.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

namespace {

// FNV-1a over the bytes of each double (all three platforms are little-endian IEEE 754).
struct Hash {
    uint64_t value = 0xcbf29ce484222325ull;
    void add(double x) {
        unsigned char bytes[sizeof x];
        std::memcpy(bytes, &x, sizeof x);
        for (unsigned char b : bytes) value = (value ^ b) * 0x100000001b3ull;
    }
    void add(const kj_pose& p) {
        for (double x : {p.position.x, p.position.y, p.position.z, p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w}) add(x);
    }
};

bool failed = false;

void check(kj_status status, const char* what) {
    if (status != KJ_OK) {
        std::fprintf(stderr, "%s: %s\n", what, kj_last_error_message());
        failed = true;
    }
}

std::vector<kj_pose> poses(kj_mechanism_id m) {
    int32_t n = 0;
    check(kj_mechanism_get_body_poses(m, nullptr, 0, &n), "get_body_poses");
    std::vector<kj_pose> out(static_cast<size_t>(n));
    check(kj_mechanism_get_body_poses(m, out.data(), n, &n), "get_body_poses");
    return out;
}

// set_drives(k, inputs) sets step k's drive values and adds them to the input hash.
void run_case(const std::string& name, kj_mechanism_id m, int steps, const std::function<void(int, Hash&)>& set_drives) {
    Hash geometry, inputs, trajectory;
    for (const kj_pose& p : poses(m)) geometry.add(p);
    int converged = 0;
    std::vector<kj_pose> last;
    for (int k = 0; k < steps; ++k) {
        set_drives(k, inputs);
        kj_solve_report report{};
        report.struct_size = sizeof report;
        check(kj_mechanism_solve(m, &report), "solve");
        converged += report.converged ? 1 : 0;
        last = poses(m);
        for (const kj_pose& p : last) trajectory.add(p);
    }
    const kj_pose& end = last.back();
    std::printf("%-16s steps %4d converged %4d geometry %016llx drives %016llx poses %016llx last body %a %a %a %a %a %a %a\n",
                name.c_str(), steps, converged, static_cast<unsigned long long>(geometry.value),
                static_cast<unsigned long long>(inputs.value), static_cast<unsigned long long>(trajectory.value), end.position.x,
                end.position.y, end.position.z, end.rotation.x, end.rotation.y, end.rotation.z, end.rotation.w);
    check(kj_mechanism_destroy(m), "destroy");
}

kj_mechanism_id create() {
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    check(kj_mechanism_create(&m), "create");
    return m;
}

void delta19() {
    const kj_mechanism_id m = create();
    kjref_delta19 d;
    check(kjref_build_delta19(m, &d), "build delta19");
    run_case("delta19_forward", m, 1000, [&](int k, Hash& inputs) {
        // kjref_delta19_forward_step's trajectory, with the portable sine instead of the C runtime's.
        const double two_pi = 2.0 * std::numbers::pi;
        double motors[3];
        for (int i = 0; i < 3; ++i) motors[i] = 20.0 * kj::portable::sin_cos(two_pi * k / 200.0 + two_pi * i / 3.0).sin;
        const double tcp = 90.0 * kj::portable::sin_cos(two_pi * k / 400.0).sin;
        for (int i = 0; i < 3; ++i) {
            check(kj_joint_set_drive(m, d.motor[i], motors[i]), "set_drive");
            inputs.add(motors[i]);
        }
        check(kj_joint_set_drive(m, d.tcp_rot, tcp), "set_drive");
        inputs.add(tcp);
    });
}

// The span swings by 4% of its assembled length and back, in straight ramps (no libm in the input).
void scissor100() {
    const kj_mechanism_id m = create();
    kjref_scissor s;
    check(kjref_build_scissor(m, 100, &s), "build scissor");
    double span0 = 0.0;
    check(kj_joint_get_value(m, s.span_drive, &span0), "get_value");
    run_case("scissor_100", m, 200, [&](int k, Hash& inputs) {
        const int phase = k % 100;
        const double ramp = phase < 50 ? phase : 100 - phase;
        const double span = span0 * (1.0 - 0.0008 * ramp);
        check(kj_joint_set_drive(m, s.span_drive, span), "set_drive");
        inputs.add(span);
    });
}

// Random chains nobody designed, each drive moving at its own rate.
void random_chain(uint64_t seed) {
    const kjrandom::Chain chain = kjrandom::generate_chain(seed);
    const kj_mechanism_id m = kjrandom::build_mechanism(chain);
    if (m == KJ_NULL_MECHANISM) {
        failed = true;
        return;
    }
    run_case("random_" + std::to_string(seed), m, 60, [&](int k, Hash& inputs) {
        for (size_t d = 0; d < chain.drives.size(); ++d) {
            const double value = 0.1 * static_cast<double>(d + 1) * k;
            check(kj_joint_set_drive(m, chain.drives[d], value), "set_drive");
            inputs.add(value);
        }
    });
}

}  // namespace

// Usage: kj_trajectory_hashes [SEED ...] (random chains of these seeds instead of the usual ones).
int main(int argc, char** argv) {
    std::vector<uint64_t> seeds = {1, 2, 3, 4, 5, 6, 7, 8, 12};  // 12 leaves its reach: the failure path too
    if (argc > 1) seeds.clear();
    for (int i = 1; i < argc; ++i) seeds.push_back(std::strtoull(argv[i], nullptr, 10));
    delta19();
    scissor100();
    for (uint64_t seed : seeds) random_chain(seed);
    return failed ? 1 : 0;
}
