// Definitions read back (kj_mechanism_get_body_def, kj_mechanism_get_joint_def): each is what the
// caller gave, bit for bit, whatever the solver has done since, and a mechanism rebuilt from them is
// the same mechanism: its solves are bit-identical to the original's.
#include "support.hpp"

#include <cstring>
#include <string>
#include <vector>

namespace kjtest {
namespace {

bool same_vector_bits(const kj_vec3& a, const kj_vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A second mechanism built only from what the first one's read-back calls give.
void copy_through_definitions(kj_mechanism_id from, kj_mechanism_id to) {
    kj_solver_settings settings;
    kj_solver_settings_init(&settings, sizeof settings);
    KJ_ASSERT_OK(kj_mechanism_get_solver_settings(from, &settings));
    KJ_ASSERT_OK(kj_mechanism_set_solver_settings(to, &settings));
    int32_t bodies = 0, joints = 0;
    KJ_ASSERT_OK(kj_mechanism_body_count(from, &bodies));
    KJ_ASSERT_OK(kj_mechanism_joint_count(from, &joints));
    for (int32_t b = 0; b < bodies; ++b) {
        kj_body_def def;
        kj_body_def_init(&def, sizeof def);
        KJ_ASSERT_OK(kj_mechanism_get_body_def(from, b, &def));
        KJ_ASSERT_OK(kj_mechanism_add_body(to, &def, nullptr));
    }
    for (int32_t j = 0; j < joints; ++j) {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        KJ_ASSERT_OK(kj_mechanism_get_joint_def(from, j, &def));
        KJ_ASSERT_OK(kj_mechanism_add_joint(to, &def, nullptr));
        kj_joint_state state;
        KJ_ASSERT_OK(kj_joint_get_state(from, j, &state));
        if (state.driven) {
            KJ_ASSERT_OK(kj_joint_set_drive(to, j, state.drive_request));
        }
    }
}

// A degree value that does not come back from radians by arithmetic: only a model that keeps what
// it was given can return it.
double degrees_lost_in_radians() {
    for (double deg = 10.1;; deg += 0.1) {
        if ((deg * (M_PI / 180.0)) * (180.0 / M_PI) != deg) return deg;
    }
}

TEST(Definitions, ReadBackIsWhatTheCallerGaveAfterSolving) {
    MechanismHandle m;
    kj_body_def body;
    kj_body_def_init(&body, sizeof body);
    body.name = "crank";
    body.pose = kj_pose{kj_vec3{0.1, 0.2, 0.3}, kj_quat{0, 0, 2, 2}};  // not unit length
    int32_t crank = -1;
    KJ_ASSERT_OK(kj_mechanism_add_body(m, &body, &crank));
    const double lost = degrees_lost_in_radians();
    kj_joint_def joint;
    kj_joint_def_init(&joint, sizeof joint);
    joint.name = "pivot";
    joint.body_b = crank;
    joint.anchor_a = kj_vec3{0.1, 0.2, 0.3};
    joint.axis_a = kj_vec3{0, 0, 7};  // not unit length
    joint.use_limits = 1;
    joint.lower_limit = -lost;
    joint.upper_limit = 170.0 + lost;
    joint.value_at_assembly = lost;
    int32_t pivot = -1;
    KJ_ASSERT_OK(kj_mechanism_add_joint(m, &joint, &pivot));
    KJ_ASSERT_OK(kj_joint_set_drive(m, pivot, 2.0 * lost));
    ASSERT_TRUE(solve(m).converged);

    kj_body_def body_back;
    kj_body_def_init(&body_back, sizeof body_back);
    KJ_ASSERT_OK(kj_mechanism_get_body_def(m, crank, &body_back));
    EXPECT_STREQ(body_back.name, "crank");
    EXPECT_EQ(std::memcmp(&body_back.pose, &body.pose, sizeof body.pose), 0) << "the assembled pose as given, not normalised or moved";
    EXPECT_EQ(body_back.fixed, 0);
    kj_pose now{};
    KJ_ASSERT_OK(kj_body_get_pose(m, crank, &now));
    EXPECT_NE(std::memcmp(&now, &body.pose, sizeof now), 0) << "the drive has moved the crank";

    kj_joint_def joint_back;
    kj_joint_def_init(&joint_back, sizeof joint_back);
    KJ_ASSERT_OK(kj_mechanism_get_joint_def(m, pivot, &joint_back));
    EXPECT_STREQ(joint_back.name, "pivot");
    EXPECT_EQ(joint_back.type, KJ_JOINT_REVOLUTE);
    EXPECT_EQ(joint_back.body_a, KJ_WORLD);
    EXPECT_EQ(joint_back.body_b, crank);
    EXPECT_TRUE(same_vector_bits(joint_back.anchor_a, joint.anchor_a));
    EXPECT_TRUE(same_vector_bits(joint_back.anchor_b, joint.anchor_b));
    EXPECT_TRUE(same_vector_bits(joint_back.axis_a, joint.axis_a));
    EXPECT_TRUE(same_vector_bits(joint_back.axis_b, joint.axis_b));
    EXPECT_EQ(joint_back.use_limits, 1);
    EXPECT_EQ(joint_back.lower_limit, -lost);
    EXPECT_EQ(joint_back.upper_limit, 170.0 + lost);
    EXPECT_EQ(joint_back.value_at_assembly, lost);
    kj_joint_state state;
    KJ_ASSERT_OK(kj_joint_get_state(m, pivot, &state));
    EXPECT_EQ(state.drive_request, 2.0 * lost);

    // Limits and `fixed` read back as last set.
    KJ_ASSERT_OK(kj_joint_set_limits(m, pivot, 0, -lost - 1.0, lost + 1.0));
    KJ_ASSERT_OK(kj_body_set_fixed(m, crank, 1));
    KJ_ASSERT_OK(kj_mechanism_get_joint_def(m, pivot, &joint_back));
    KJ_ASSERT_OK(kj_mechanism_get_body_def(m, crank, &body_back));
    EXPECT_EQ(joint_back.use_limits, 0);
    EXPECT_EQ(joint_back.lower_limit, -lost - 1.0);
    EXPECT_EQ(joint_back.upper_limit, lost + 1.0);
    EXPECT_EQ(body_back.fixed, 1);
}

TEST(Definitions, AMechanismRebuiltFromThemSolvesBitIdentically) {
    MechanismHandle original, copy;
    kjref_delta19 d;
    KJ_ASSERT_OK(kjref_build_delta19(original, &d));
    kj_solver_settings s;
    kj_solver_settings_init(&s, sizeof s);
    KJ_ASSERT_OK(kj_mechanism_get_solver_settings(original, &s));
    s.max_drive_step_deg = degrees_lost_in_radians();
    KJ_ASSERT_OK(kj_mechanism_set_solver_settings(original, &s));
    KJ_ASSERT_OK(kj_joint_set_limits(original, d.motor[1], 1, -44.4, 71.7));
    for (int k = 0; k < 20; ++k) {  // the read-back is of the definition, not of where solving left it
        double q[3], tcp;
        kjref_delta19_forward_step(k, 0.0, q, &tcp);
        for (int i = 0; i < 3; ++i) KJ_ASSERT_OK(kj_joint_set_drive(original, d.motor[i], q[i]));
        ASSERT_TRUE(solve(original).converged);
    }
    copy_through_definitions(original, copy);
    kj_solver_settings t;
    kj_solver_settings_init(&t, sizeof t);
    KJ_ASSERT_OK(kj_mechanism_get_solver_settings(copy, &t));
    EXPECT_EQ(t.max_drive_step_deg, s.max_drive_step_deg);
    // Both start again from the assembled pose; from there every step agrees bit for bit.
    MechanismHandle fresh;
    KJ_ASSERT_OK(kjref_build_delta19(fresh, &d));
    KJ_ASSERT_OK(kj_mechanism_set_solver_settings(fresh, &s));
    KJ_ASSERT_OK(kj_joint_set_limits(fresh, d.motor[1], 1, -44.4, 71.7));
    ASSERT_TRUE(same_bits(all_poses(fresh), all_poses(copy)));
    for (int k = 0; k < 60; ++k) {
        double q[3], tcp;
        kjref_delta19_forward_step(k, 0.0, q, &tcp);
        for (kj_mechanism_id m : {static_cast<kj_mechanism_id>(fresh), static_cast<kj_mechanism_id>(copy)}) {
            for (int i = 0; i < 3; ++i) KJ_ASSERT_OK(kj_joint_set_drive(m, d.motor[i], q[i]));
            KJ_ASSERT_OK(kj_joint_set_drive(m, d.tcp_rot, tcp));
            ASSERT_TRUE(solve(m).converged);
        }
        ASSERT_TRUE(same_bits(all_poses(fresh), all_poses(copy))) << "step " << k;
    }
}

TEST(Definitions, BadArgumentsAreRefusedAndTheDefIsLeftAlone) {
    MechanismHandle m;
    kjref_fourbar f;
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &f));
    kj_body_def body;
    kj_body_def_init(&body, sizeof body);
    kj_joint_def joint;
    kj_joint_def_init(&joint, sizeof joint);
    const kj_body_def body_before = body;
    const kj_joint_def joint_before = joint;
    EXPECT_EQ(kj_mechanism_get_body_def(m, 4, &body), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_NE(std::string(kj_last_error_message()).find("is not a body of this mechanism"), std::string::npos) << kj_last_error_message();
    EXPECT_EQ(kj_mechanism_get_body_def(m, KJ_WORLD, &body), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_EQ(kj_mechanism_get_joint_def(m, -1, &joint), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_EQ(kj_mechanism_get_joint_def(m, 4, &joint), KJ_ERROR_OUT_OF_RANGE);
    EXPECT_EQ(kj_mechanism_get_body_def(m, 0, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_get_joint_def(m, 0, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_get_body_def(KJ_NULL_MECHANISM, 0, &body), KJ_ERROR_INVALID_HANDLE);
    EXPECT_EQ(std::memcmp(&body, &body_before, sizeof body), 0);
    EXPECT_EQ(std::memcmp(&joint, &joint_before, sizeof joint), 0);
    kj_body_def unprepared{};
    EXPECT_EQ(kj_mechanism_get_body_def(m, 0, &unprepared), KJ_ERROR_STRUCT_SIZE);
    kj_joint_def unprepared_joint{};
    EXPECT_EQ(kj_mechanism_get_joint_def(m, 0, &unprepared_joint), KJ_ERROR_STRUCT_SIZE);
}

}  // namespace
}  // namespace kjtest
