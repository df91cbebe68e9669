// Inputs found by fuzzing and by hostile hand-made cases: each call refuses with a status and a message
// and leaves the mechanism as it was, or gives a finite, honest answer.
#include "support.hpp"

#include <limits>

namespace kjtest {
namespace {

struct FourBar {
    MechanismHandle m;
    kjref_fourbar fb{};
    FourBar() { EXPECT_EQ(kjref_build_fourbar(m, 1, &fb), KJ_OK) << kj_last_error_message(); }
};

TEST(Reliability, PinningABodyThatHasATargetIsRefusedAndChangesNothing) {
    FourBar f;
    KJ_ASSERT_OK(kj_mechanism_set_target(f.m, f.fb.coupler, kj_vec3{0, 0, 0}, kj_vec3{10, 20, 0}));
    const std::vector<kj_pose> before = all_poses(f.m);
    EXPECT_EQ(kj_body_set_fixed(f.m, f.fb.coupler, 1), KJ_ERROR_INVALID_STATE);
    EXPECT_NE(std::string(kj_last_error_message()).find("target"), std::string::npos) << kj_last_error_message();
    EXPECT_TRUE(same_bits(before, all_poses(f.m)));
    // The mechanism still solves, validates and assembles with its target on a moving body.
    kj_solve_report r{};
    KJ_ASSERT_OK(kj_mechanism_solve(f.m, &r));
    kj_validation_report v{};
    KJ_ASSERT_OK(kj_mechanism_validate(f.m, &v));
    kj_assembly_report a{};
    KJ_ASSERT_OK(kj_mechanism_assemble(f.m, &a));
    // Once the target is cleared, pinning is allowed.
    KJ_ASSERT_OK(kj_mechanism_clear_target(f.m, f.fb.coupler));
    KJ_ASSERT_OK(kj_body_set_fixed(f.m, f.fb.coupler, 1));
}

TEST(Reliability, PinningEveryBodyAfterATargetIsRefused) {
    FourBar f;
    KJ_ASSERT_OK(kj_mechanism_set_target(f.m, f.fb.rocker, kj_vec3{0, 0, 0}, kj_vec3{150, 90, 0}));
    for (int32_t b : {f.fb.crank, f.fb.coupler}) KJ_ASSERT_OK(kj_body_set_fixed(f.m, b, 1));
    EXPECT_EQ(kj_body_set_fixed(f.m, f.fb.rocker, 1), KJ_ERROR_INVALID_STATE);
    kj_solve_report r{};
    EXPECT_EQ(kj_mechanism_solve(f.m, &r), KJ_OK) << kj_last_error_message();
}

}  // namespace
}  // namespace kjtest
