// Output structs carry a caller-set size (docs/c-api.md, "Output structs"): the library writes only
// as many bytes as the caller's struct holds, never past it, and says how many it wrote.
#include "support.hpp"

#include <cstring>
#include <vector>

namespace kjtest {
namespace {

constexpr unsigned char kCanary = 0xAB;
constexpr size_t kSlack = 64;  // bytes after the struct a larger, newer caller's struct would hold

// A caller's struct followed by canary bytes: `call` fills it. Returns how many of the bytes from
// `from` on the library left untouched.
template <class T, class Call>
size_t untouched_from(uint32_t asked, size_t from, Call call, uint32_t* written) {
    std::vector<unsigned char> buffer(sizeof(T) + kSlack, kCanary);
    std::memcpy(buffer.data(), &asked, sizeof asked);  // struct_size is the first field
    EXPECT_EQ(call(reinterpret_cast<T*>(buffer.data())), KJ_OK) << kj_last_error_message();
    std::memcpy(written, buffer.data(), sizeof *written);
    size_t untouched = 0;
    for (size_t k = from; k < buffer.size(); ++k) untouched += buffer[k] == kCanary ? 1 : 0;
    return untouched;
}

// `first_release` is the struct's size in ABI 1 (the layouts recorded in tests/c/test_abi.c): what
// every caller's struct holds, and all a caller that asks for 0 or an unknown size gets, whatever
// fields later releases append.
template <class T, class Call>
void expect_written_within_the_callers_size(const char* what, uint32_t first_release, Call call) {
    const size_t beyond = sizeof(T) + kSlack - first_release;
    for (uint32_t asked : {0u, static_cast<uint32_t>(sizeof(T) + kSlack), 7u, 0xFFFFFFFFu}) {
        uint32_t written = 0;
        EXPECT_EQ(untouched_from<T>(asked, first_release, call, &written), beyond)
            << what << ": wrote past the struct (asked " << asked << ")";
        EXPECT_EQ(written, first_release) << what << " (asked " << asked << ")";
    }
    uint32_t written = 0;
    EXPECT_EQ(untouched_from<T>(sizeof(T), sizeof(T), call, &written), kSlack) << what;
    EXPECT_EQ(written, sizeof(T)) << what;
}

TEST(AbiOutputs, EveryOutputIsWrittenWithinTheCallersSizeAndSaysWhatItWrote) {
    MechanismHandle m;
    kjref_fourbar f;
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &f));
    const kj_mechanism_id id = m;
    expect_written_within_the_callers_size<kj_solve_report>("kj_mechanism_solve", 96,
                                                            [&](kj_solve_report* r) { return kj_mechanism_solve(id, r); });
    expect_written_within_the_callers_size<kj_solve_report>("kj_mechanism_get_solve_report", 96,
                                                            [&](kj_solve_report* r) { return kj_mechanism_get_solve_report(id, r); });
    expect_written_within_the_callers_size<kj_joint_state>("kj_joint_get_state", 72,
                                                           [&](kj_joint_state* s) { return kj_joint_get_state(id, f.ground_crank, s); });
    expect_written_within_the_callers_size<kj_validation_report>("kj_mechanism_validate", 56,
                                                                 [&](kj_validation_report* r) { return kj_mechanism_validate(id, r); });
    kj_joint_set_drive(m, f.ground_crank, 0.0);
    kj_joint_set_drive(m, f.rocker_ground, 0.0);  // conflicting drives: validation has a message
    validate(m);
    expect_written_within_the_callers_size<kj_message>("kj_mechanism_get_message", 280,
                                                       [&](kj_message* msg) { return kj_mechanism_get_message(id, 0, msg); });
    kj_joint_clear_drive(m, f.rocker_ground);
    expect_written_within_the_callers_size<kj_assembly_report>("kj_mechanism_assemble", 40,
                                                               [&](kj_assembly_report* r) { return kj_mechanism_assemble(id, r); });
    expect_written_within_the_callers_size<kj_singularity_report>("kj_mechanism_get_singularity", 136, [&](kj_singularity_report* r) {
        return kj_mechanism_get_singularity(id, f.rocker, kj_vec3{0, 0, 0}, 0, r);
    });
    // The settings read back follow the same rule (a caller's older, smaller struct is never overrun),
    // and what they write can be set again as it is.
    expect_written_within_the_callers_size<kj_solver_settings>("kj_mechanism_get_solver_settings", 64, [&](kj_solver_settings* s) {
        const kj_status status = kj_mechanism_get_solver_settings(id, s);
        return status == KJ_OK ? kj_mechanism_set_solver_settings(id, s) : status;
    });
}

// A caller built against ABI 2 (a kj_solve_report of 128 bytes, before the constraint singularity
// was appended) gets its 128 bytes whole, alone and as a batch's stride, and nothing past them.
TEST(AbiOutputs, AnAbi2CallersSolveReportIsWrittenWhole) {
    MechanismHandle m;
    kjref_fourbar f;
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &f));
    const kj_mechanism_id id = m;
    constexpr uint32_t abi_2 = 128;
    uint32_t written = 0;
    EXPECT_EQ(untouched_from<kj_solve_report>(
                  abi_2, abi_2, [&](kj_solve_report* r) { return kj_mechanism_solve(id, r); }, &written),
              sizeof(kj_solve_report) + kSlack - abi_2);
    EXPECT_EQ(written, abi_2);
    std::vector<unsigned char> buffer(2 * abi_2 + kSlack, kCanary);
    std::memcpy(buffer.data(), &abi_2, sizeof abi_2);
    const kj_mechanism_id ids[] = {id, id};
    KJ_ASSERT_OK(kj_solve_batch(ids, 1, 1, reinterpret_cast<kj_solve_report*>(buffer.data())));
    kj_solve_report first{};
    std::memcpy(&first, buffer.data(), abi_2);
    EXPECT_EQ(first.struct_size, abi_2);
    EXPECT_NEAR(first.drive_angle_deg, 0.0, 1e-6) << "the ABI 2 fields are there";
    for (size_t k = abi_2; k < buffer.size(); ++k) ASSERT_EQ(buffer[k], kCanary) << "written past an ABI 2 report";
}

TEST(AbiOutputs, ABatchsStrideIsTheFirstReportsSize) {
    MechanismHandle a, b, c;
    kjref_fourbar f;
    for (kj_mechanism_id m : {static_cast<kj_mechanism_id>(a), static_cast<kj_mechanism_id>(b), static_cast<kj_mechanism_id>(c)}) {
        KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &f));
    }
    const kj_mechanism_id ids[] = {a, b, c};
    // An older caller's zeroed array of first-release reports (96 bytes each), then today's.
    for (const uint32_t asked : {0u, static_cast<uint32_t>(sizeof(kj_solve_report))}) {
        const size_t stride = asked == 0 ? 96 : sizeof(kj_solve_report);
        std::vector<unsigned char> buffer(4 * stride + kSlack, kCanary);
        std::memcpy(buffer.data(), &asked, sizeof asked);
        KJ_ASSERT_OK(kj_solve_batch(ids, 3, 2, reinterpret_cast<kj_solve_report*>(buffer.data())));
        for (int i = 0; i < 3; ++i) {
            kj_solve_report written{};
            std::memcpy(&written, buffer.data() + i * stride, stride);
            EXPECT_EQ(written.struct_size, stride) << i;
            EXPECT_EQ(written.converged, 1) << i;
        }
        for (size_t k = 3 * stride; k < buffer.size(); ++k)
            ASSERT_EQ(buffer[k], kCanary) << "written past the third report, stride " << stride;
    }
}

}  // namespace
}  // namespace kjtest
