// State snapshots (docs/snapshots.md): a mechanism that saves its state, wanders off (other drives,
// tracked targets, an assembly, inverse queries, drives switched off and on, velocities) and restores
// it continues bit for bit as a twin that never left; a snapshot that is not this mechanism's, or is
// cut or damaged, is refused and changes nothing.
#include "../random/chain_mechanism.hpp"
#include "models.hpp"
#include "motion_support.hpp"
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace kjtest;

namespace {

std::vector<unsigned char> save_state(kj_mechanism_id m) {
    size_t needed = 0;
    EXPECT_EQ(kj_mechanism_save_state(m, nullptr, 0, &needed), KJ_ERROR_CAPACITY);
    std::vector<unsigned char> bytes(needed);
    EXPECT_EQ(kj_mechanism_save_state(m, bytes.data(), bytes.size(), &needed), KJ_OK) << kj_last_error_message();
    EXPECT_EQ(needed, bytes.size());
    return bytes;
}

std::vector<double> joint_values(kj_mechanism_id m) {
    int32_t count = 0;
    kj_mechanism_get_joint_values(m, nullptr, 0, &count);
    std::vector<double> values(count);
    kj_mechanism_get_joint_values(m, values.data(), count, &count);
    return values;
}

bool same_values(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The reports of two solves, bit for bit in every field but the time taken.
bool same_reports(kj_solve_report a, kj_solve_report b) {
    a.solve_time_ms = b.solve_time_ms = 0.0;
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Both mechanisms take `steps` steps of `step`, which must give the same bits at each.
void expect_twins(kj_mechanism_id m, kj_mechanism_id twin, int first, int steps, const std::function<void(kj_mechanism_id, int)>& step,
                  const std::string& what) {
    for (int k = first; k < first + steps; ++k) {
        step(m, k);
        step(twin, k);
        kj_solve_report a{}, b{};
        a.struct_size = b.struct_size = sizeof a;
        ASSERT_EQ(kj_mechanism_get_solve_report(m, &a), KJ_OK);
        ASSERT_EQ(kj_mechanism_get_solve_report(twin, &b), KJ_OK);
        ASSERT_TRUE(same_reports(a, b)) << what << ": the reports part at step " << k;
        ASSERT_TRUE(same_bits(all_poses(m), all_poses(twin))) << what << ": the poses part at step " << k;
        ASSERT_TRUE(same_values(joint_values(m), joint_values(twin))) << what << ": the joint values part at step " << k;
    }
}

// The wandering between the snapshot and the restore: ~100 solves of every kind the state sees.
void wander(kj_mechanism_id m, const std::vector<int32_t>& drives, int32_t link, uint64_t seed) {
    kjrandom::Random random(seed);
    for (int k = 0; k < 40; ++k) {
        for (int32_t joint : drives) kj_joint_set_drive(m, joint, random.uniform(-30.0, 30.0));
        kj_mechanism_solve(m, nullptr);
    }
    kj_pose pose{};
    kj_body_get_pose(m, link, &pose);
    for (int k = 0; k < 20; ++k) {
        const kj_vec3 aim{pose.position.x + 2.0 * std::sin(0.3 * k), pose.position.y + 2.0 * std::cos(0.2 * k), pose.position.z};
        kj_mechanism_set_target(m, link, kj_vec3{0, 0, 0}, aim);
        kj_mechanism_solve(m, nullptr);
    }
    kj_mechanism_clear_target(m, link);
    kj_mechanism_assemble(m, nullptr);
    double values[16];
    int32_t reachable = 0;
    kj_mechanism_solve_inverse(m, link, kj_vec3{0, 0, 0}, pose.position, values, 16, &reachable);
    kj_mechanism_drive_to_position(m, link, kj_vec3{0, 0, 0}, pose.position, &reachable);
    // A drive switched off and on: the rows' version moves on twice and comes back to the same rows.
    for (int32_t joint : drives) kj_joint_clear_drive(m, joint);
    kj_mechanism_solve(m, nullptr);
    for (int k = 0; k < 35; ++k) {
        for (int32_t joint : drives) kj_joint_set_drive(m, joint, random.uniform(-10.0, 10.0));
        kj_mechanism_solve(m, nullptr);
        std::vector<double> rates(drives.size(), 5.0);
        kj_mechanism_solve_velocities(m, rates.data(), static_cast<int32_t>(rates.size()), nullptr);
    }
}

// Saves the state after `before` steps of `step`, wanders, restores, and then steps it and its twin
// on for 1000 steps.
void expect_restore_continues(kj_mechanism_id m, kj_mechanism_id twin, const std::vector<int32_t>& drives, int32_t link,
                              const std::function<void(kj_mechanism_id, int)>& step, const std::string& what) {
    constexpr int kBefore = 50;
    for (int k = 0; k < kBefore; ++k) {
        step(m, k);
        step(twin, k);
    }
    ASSERT_TRUE(same_bits(all_poses(m), all_poses(twin))) << what << ": the twins part before the snapshot";
    const std::vector<unsigned char> snapshot = save_state(m);
    wander(m, drives, link, 99);
    KJ_ASSERT_OK(kj_mechanism_restore_state(m, snapshot.data(), snapshot.size()));
    ASSERT_TRUE(same_bits(all_poses(m), all_poses(twin))) << what << ": the restored poses";
    expect_twins(m, twin, kBefore, 1000, step, what);
}

// A slider-crank solved with its crank turning at 30 deg/s, and its slider's twist.
void solve_slider_crank_velocities(kj_mechanism_id m, kjref_slidercrank& sc, kj_twist& slider) {
    ASSERT_EQ(kjref_build_slidercrank(m, &sc), KJ_OK);
    solve(m);
    solve_velocities(m, {30.0});
    ASSERT_EQ(kj_body_get_velocity(m, sc.slider, &slider), KJ_OK);
}

void delta19_step(kj_mechanism_id m, const kjref_delta19& d, int k) {
    kjref_delta19_drive_step(m, &d, k, 0.0, nullptr);
    kj_mechanism_solve(m, nullptr);
}

}  // namespace

TEST(StateSnapshot, Delta19RestoredContinuesAsItsTwin) {
    MechanismHandle m, twin;
    kjref_delta19 d{}, dt{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    KJ_ASSERT_OK(kjref_build_delta19(twin, &dt));
    expect_restore_continues(
        m, twin, {d.motor[0], d.motor[1], d.motor[2]}, d.platform, [&](kj_mechanism_id id, int k) { delta19_step(id, d, k); }, "delta19");
}

TEST(StateSnapshot, StrandbeestRestoredContinuesAsItsTwin) {
    const std::string urdf = read_model("drake/legacy_loop_joint/Strandbeest.urdf");
    const kj_mechanism_id m = import_urdf(urdf), twin = import_urdf(urdf);
    const int32_t crank = joint_named(m, "joint_crossbar_crank");
    const int32_t link = body_named(m, "crossbar");
    for (kj_mechanism_id id : {m, twin}) {
        set_tolerance(id, kFileTolerance);
        KJ_ASSERT_OK(kj_joint_set_drive(id, crank, 0.0));
        KJ_ASSERT_OK(kj_mechanism_assemble(id, nullptr));
    }
    expect_restore_continues(
        m, twin, {crank}, link,
        [&](kj_mechanism_id id, int k) {
            kj_joint_set_drive(id, crank, 2.0 * k);
            kj_mechanism_solve(id, nullptr);
        },
        "Strandbeest");
    kj_mechanism_destroy(m);
    kj_mechanism_destroy(twin);
}

TEST(StateSnapshot, RandomChainsRestoredContinueAsTheirTwins) {
    int compared = 0;
    for (uint64_t seed = 0; seed < 24; ++seed) {
        const kjrandom::Chain chain = kjrandom::generate_chain(seed);
        const kj_mechanism_id m = kjrandom::build_mechanism(chain), twin = kjrandom::build_mechanism(chain);
        if (m != KJ_NULL_MECHANISM && twin != KJ_NULL_MECHANISM) {
            ++compared;
            const std::vector<int32_t> drives(chain.drives.begin(), chain.drives.end());
            const auto step = [&](kj_mechanism_id id, int k) {
                for (size_t i = 0; i < drives.size(); ++i) kj_joint_set_drive(id, drives[i], 8.0 * std::sin(0.01 * k * (1.0 + i)));
                kj_mechanism_solve(id, nullptr);
            };
            expect_restore_continues(m, twin, drives, static_cast<int32_t>(chain.assembly.size()) - 2, step,
                                     "random chain " + std::to_string(seed));
        }
        kj_mechanism_destroy(m);
        kj_mechanism_destroy(twin);
        if (::testing::Test::HasFatalFailure()) return;
    }
    EXPECT_GE(compared, 20);
}

// The velocities solved before the snapshot are the state's again after it, without a new solve.
TEST(StateSnapshot, VelocitiesOfTheSnapshotComeBack) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    kj_twist before{}, after{};
    solve_slider_crank_velocities(m, sc, before);
    const std::vector<unsigned char> snapshot = save_state(m);
    kj_joint_set_drive(m, sc.ground_crank, 40.0);
    solve(m);
    EXPECT_EQ(kj_body_get_velocity(m, sc.slider, &after), KJ_ERROR_INVALID_STATE);
    KJ_ASSERT_OK(kj_mechanism_restore_state(m, snapshot.data(), snapshot.size()));
    KJ_ASSERT_OK(kj_body_get_velocity(m, sc.slider, &after));
    EXPECT_EQ(std::memcmp(&before, &after, sizeof before), 0);
}

// The inverse query puts the state back as it was (StateGuard, the same restore): the velocities of
// the state before it stay readable, as they were.
TEST(StateSnapshot, APureInverseQueryLeavesTheVelocitiesReadable) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    kj_twist before{}, after{};
    solve_slider_crank_velocities(m, sc, before);
    double crank = 0.0;
    int32_t reachable = 0;
    KJ_ASSERT_OK(kj_mechanism_solve_inverse(m, sc.slider, kj_vec3{0, 0, 0}, kj_vec3{160, 0, 0}, &crank, 1, &reachable));
    KJ_ASSERT_OK(kj_body_get_velocity(m, sc.slider, &after));
    EXPECT_EQ(std::memcmp(&before, &after, sizeof before), 0);
}

// A refused restore says why and changes nothing: the mechanism steps on as its twin does.
TEST(StateSnapshot, ForeignCutAndDamagedSnapshotsAreRefusedAndChangeNothing) {
    MechanismHandle m, twin, other;
    kjref_delta19 d{};
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    KJ_ASSERT_OK(kjref_build_delta19(twin, &d));
    KJ_ASSERT_OK(kjref_build_fourbar(other, 1, &fb));
    const auto step = [&](kj_mechanism_id id, int k) { delta19_step(id, d, k); };
    for (int k = 0; k < 10; ++k) {
        step(m, k);
        step(twin, k);
    }
    const std::vector<unsigned char> good = save_state(m);
    step(m, 10);
    step(twin, 10);
    const auto expect_refused = [&](const std::vector<unsigned char>& bytes, const char* says, const std::string& what) {
        EXPECT_EQ(kj_mechanism_restore_state(m, bytes.data(), bytes.size()), KJ_ERROR_INVALID_ARGUMENT) << what;
        EXPECT_NE(std::string(kj_last_error_message()).find(says), std::string::npos) << what << ": " << kj_last_error_message();
    };
    expect_refused(save_state(other), "another mechanism", "the four-bar's snapshot");
    std::vector<unsigned char> cut(good.begin(), good.end() - 1);
    expect_refused(cut, "bytes long", "a snapshot cut by a byte");
    expect_refused(std::vector<unsigned char>(good.begin(), good.begin() + 10), "shorter than", "a snapshot's first bytes");
    std::vector<unsigned char> newer = good;
    newer[4] = 2;  // the format, after the 4-byte mark
    expect_refused(newer, "format 2", "a snapshot of another format");
    // Every single byte changed is caught (by the header's checks or the checksum).
    for (size_t at = 0; at < good.size(); ++at) {
        std::vector<unsigned char> damaged = good;
        damaged[at] ^= 0x10;
        ASSERT_EQ(kj_mechanism_restore_state(m, damaged.data(), damaged.size()), KJ_ERROR_INVALID_ARGUMENT) << "byte " << at;
    }
    EXPECT_EQ(kj_mechanism_restore_state(m, nullptr, good.size()), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_restore_state(KJ_NULL_MECHANISM, good.data(), good.size()), KJ_ERROR_INVALID_HANDLE);
    expect_twins(m, twin, 11, 100, step, "after the refusals");
}

TEST(StateSnapshot, ShortBuffersAndNullPointersWriteNothing) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    size_t needed = 0;
    EXPECT_EQ(kj_mechanism_save_state(m, nullptr, 0, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_save_state(m, nullptr, 0, &needed), KJ_ERROR_CAPACITY);
    ASSERT_GT(needed, 32u);
    std::vector<unsigned char> buffer(needed, 0xAB);
    EXPECT_EQ(kj_mechanism_save_state(m, buffer.data(), needed - 1, &needed), KJ_ERROR_CAPACITY);
    EXPECT_EQ(std::count(buffer.begin(), buffer.end(), 0xAB), static_cast<std::ptrdiff_t>(buffer.size()));
    EXPECT_EQ(kj_mechanism_save_state(m, nullptr, needed, &needed), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_save_state(KJ_NULL_MECHANISM, buffer.data(), needed, &needed), KJ_ERROR_INVALID_HANDLE);
    // Targets add to the size: it is the state's, asked for again when it changed.
    const size_t without_target = needed;
    KJ_ASSERT_OK(kj_mechanism_set_target(m, sc.slider, kj_vec3{0, 0, 0}, kj_vec3{120, 0, 0}));
    EXPECT_EQ(kj_mechanism_save_state(m, buffer.data(), buffer.size(), &needed), KJ_ERROR_CAPACITY);
    EXPECT_GT(needed, without_target);
}

// A held limit the joint no longer has cannot come back with a snapshot; with the limits as they
// were, it does.
TEST(StateSnapshot, AHeldLimitTheJointLostIsRefused) {
    MechanismHandle m, fresh;
    kjref_fourbar fb{}, assembled{};
    KJ_ASSERT_OK(kjref_build_fourbar(fresh, 1, &assembled));
    const double rocker_at_assembly = joint_value(fresh, assembled.rocker_ground);
    ASSERT_TRUE(hold_rocker_at_its_limit(m, fb));
    const std::vector<unsigned char> held = save_state(m);
    const double rocker = joint_value(m, fb.rocker_ground);
    KJ_ASSERT_OK(kj_joint_set_limits(m, fb.rocker_ground, 1, rocker - 60.0, rocker + 10.0));
    EXPECT_EQ(kj_mechanism_restore_state(m, held.data(), held.size()), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("limit"), std::string::npos) << kj_last_error_message();
    EXPECT_EQ(joint_value(m, fb.rocker_ground), rocker);
    // The limits hold_rocker_at_its_limit set, back again: the held limit comes back with the state.
    KJ_ASSERT_OK(kj_joint_set_limits(m, fb.rocker_ground, 1, rocker_at_assembly - 50.0, rocker_at_assembly + 2.0));
    KJ_ASSERT_OK(kj_mechanism_restore_state(m, held.data(), held.size()));
    kj_joint_state state{};
    state.struct_size = sizeof state;
    KJ_ASSERT_OK(kj_joint_get_state(m, fb.rocker_ground, &state));
    EXPECT_EQ(state.limit_active, 1);
}

// Found by the call-sequence campaign (regressions/api_sequence/validate_after_add_body_dropped_history.bin):
// after a body was added, a validation that failed (two static bases) dropped the motion history the
// snapshot still held, so a failed call changed the state. A new body is a new set of unknowns, so the
// history of the rows before it is no history a later solve uses, and the snapshot holds none.
TEST(StateSnapshot, AFailedValidationAfterAddingABodyChangesNoByte) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    KJ_ASSERT_OK(kj_body_set_fixed(m, fb.crank, 1));
    solve(m);
    kj_body_def def;
    KJ_ASSERT_OK(kj_body_def_init(&def, sizeof def));
    def.name = "extra";
    int32_t extra = -1;
    KJ_ASSERT_OK(kj_mechanism_add_body(m, &def, &extra));
    const std::vector<unsigned char> before = save_state(m);
    kj_validation_report report{};
    report.struct_size = sizeof report;
    EXPECT_EQ(kj_mechanism_validate(m, &report), KJ_ERROR_VALIDATION);
    EXPECT_EQ(save_state(m), before);
}

// A snapshot holds what the state is, not how much storage it has: validation (which builds the
// solver's workspace and sizes the predictor's history) and a restore change nothing a later solve
// reads, so they change no byte of the snapshot.
TEST(StateSnapshot, CallsThatChangeNothingLeaveTheSameBytes) {
    MechanismHandle m;
    kjref_delta19 d{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    const std::vector<unsigned char> built = save_state(m);
    validate(m);
    EXPECT_EQ(save_state(m), built) << "after validation";
    for (int k = 0; k < 2; ++k) {
        KJ_ASSERT_OK(kjref_delta19_drive_step(m, &d, k, 0.0, nullptr));
        ASSERT_TRUE(solve(m).converged);
    }
    const std::vector<unsigned char> solved = save_state(m);
    KJ_ASSERT_OK(kj_mechanism_restore_state(m, solved.data(), solved.size()));
    EXPECT_EQ(save_state(m), solved) << "after a restore";
    // Fixing a body changes the rows: the history no later solve can use is as good as none.
    KJ_ASSERT_OK(kj_body_set_fixed(m, d.arm[0], 1));
    const std::vector<unsigned char> fixed = save_state(m);
    validate(m);
    EXPECT_EQ(save_state(m), fixed) << "after validating the new rows";
    MechanismHandle fresh;
    KJ_ASSERT_OK(kjref_build_delta19(fresh, &d));
    KJ_ASSERT_OK(kj_mechanism_restore_state(fresh, solved.data(), solved.size()));
    EXPECT_EQ(save_state(fresh), solved) << "restored into a mechanism that never solved";
}
