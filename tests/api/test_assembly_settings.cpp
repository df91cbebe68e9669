// kj_mechanism_assemble_with_settings: the caller's budget for the search. The defaults are
// kj_mechanism_assemble's, bit for bit; a smaller budget bounds the starts and iterations the report
// counts and still closes what one start closes; settings out of range change nothing.
#include "support.hpp"

#include <cmath>
#include <string>
#include <vector>

using namespace kjtest;

namespace {

kj_assembly_settings default_settings() {
    kj_assembly_settings s;
    EXPECT_EQ(kj_assembly_settings_init(&s, sizeof s), KJ_OK) << kj_last_error_message();
    return s;
}

// The four-bar thrown off its pose, the crank driven to `crank_deg`; with `closable` false the rocker's
// limits exclude every pose the crank allows there, so no start closes it.
void four_bar_off_its_pose(kj_mechanism_id m, kjref_fourbar& fb, bool closable) {
    EXPECT_EQ(kjref_build_fourbar(m, 1, &fb), KJ_OK);
    EXPECT_EQ(kj_joint_set_drive(m, fb.ground_crank, 100.0), KJ_OK);
    // The rocker from +x lies near 60-110 deg at that crank on either branch: -120 .. -110 is out of reach.
    if (!closable) {
        EXPECT_EQ(kj_joint_set_limits(m, fb.rocker_ground, 1, -120.0, -110.0), KJ_OK) << kj_last_error_message();
    }
    for (int32_t body : {fb.crank, fb.coupler, fb.rocker}) {
        kj_pose pose;
        EXPECT_EQ(kj_body_get_pose(m, body, &pose), KJ_OK);
        pose.position.x += 40.0 + 10.0 * body;
        pose.position.y -= 30.0;
        EXPECT_EQ(kj_body_set_pose(m, body, &pose), KJ_OK);
    }
}

kj_assembly_report assemble_with(kj_mechanism_id m, const kj_assembly_settings& s) {
    kj_assembly_report r{};
    r.struct_size = sizeof r;
    EXPECT_EQ(kj_mechanism_assemble_with_settings(m, &s, &r), KJ_OK) << kj_last_error_message();
    return r;
}

}  // namespace

TEST(AssemblySettings, TheDefaultsAreTheBudgetOfAssemble) {
    const kj_assembly_settings s = default_settings();
    EXPECT_EQ(s.struct_size, sizeof s);
    EXPECT_EQ(s.max_starts, 256);
    EXPECT_EQ(s.max_iterations, 200);
    EXPECT_EQ(s.work_budget, 5e9);
    for (bool closable : {true, false}) {
        MechanismHandle plain, budgeted;
        kjref_fourbar a{}, b{};
        four_bar_off_its_pose(plain, a, closable);
        four_bar_off_its_pose(budgeted, b, closable);
        kj_assembly_report expected{};
        expected.struct_size = sizeof expected;
        KJ_ASSERT_OK(kj_mechanism_assemble(plain, &expected));
        const kj_assembly_report r = assemble_with(budgeted, s);
        EXPECT_EQ(r.closed, closable ? 1 : 0);
        EXPECT_EQ(r.closed, expected.closed);
        EXPECT_EQ(r.starts, expected.starts);
        EXPECT_EQ(r.iterations, expected.iterations);
        EXPECT_TRUE(same_bits(all_poses(plain), all_poses(budgeted)));
    }
}

// Where no start can close the loop the default search tries many; a budget of two starts of five
// iterations stops there, reports so, and leaves the open group where it was.
TEST(AssemblySettings, ASmallBudgetBoundsTheSearchOfWhatCannotClose) {
    MechanismHandle full, small;
    kjref_fourbar a{}, b{};
    four_bar_off_its_pose(full, a, false);
    four_bar_off_its_pose(small, b, false);
    const kj_assembly_report unbounded = assemble_with(full, default_settings());
    EXPECT_FALSE(unbounded.closed);
    EXPECT_GT(unbounded.starts, 2);
    kj_assembly_settings s = default_settings();
    s.max_starts = 2;
    s.max_iterations = 5;
    const std::vector<kj_pose> before = all_poses(small);
    const kj_assembly_report r = assemble_with(small, s);
    EXPECT_FALSE(r.closed);
    EXPECT_EQ(r.open_group_count, 1);
    EXPECT_LE(r.starts, 2);
    EXPECT_LE(r.iterations, r.starts * 5);
    EXPECT_LT(r.iterations, unbounded.iterations);
    EXPECT_TRUE(same_bits(before, all_poses(small)));
}

// The smallest work budget, 1e3 multiply-adds (a few dozen iterations on this four-bar's one small
// loop), ends the search within a few starts where the default budget tries many.
TEST(AssemblySettings, AWorkBudgetEndsTheSearchEarly) {
    MechanismHandle full, small;
    kjref_fourbar a{}, b{};
    four_bar_off_its_pose(full, a, false);
    four_bar_off_its_pose(small, b, false);
    const kj_assembly_report unbounded = assemble_with(full, default_settings());
    kj_assembly_settings s = default_settings();
    s.work_budget = 1e3;
    const kj_assembly_report r = assemble_with(small, s);
    EXPECT_FALSE(r.closed);
    EXPECT_GE(r.starts, 1);
    EXPECT_LE(r.starts, 8);
    EXPECT_LT(r.starts, unbounded.starts);
    EXPECT_LT(r.iterations, unbounded.iterations);
}

TEST(AssemblySettings, BadSettingsAreRefusedAndChangeNothing) {
    MechanismHandle m;
    kjref_fourbar fb{};
    four_bar_off_its_pose(m, fb, true);
    const std::vector<kj_pose> before = all_poses(m);
    kj_assembly_report r{};
    r.struct_size = sizeof r;
    EXPECT_EQ(kj_mechanism_assemble_with_settings(m, nullptr, &r), KJ_ERROR_NULL_POINTER);
    kj_assembly_settings raw{};
    raw.struct_size = sizeof raw;
    EXPECT_EQ(kj_mechanism_assemble_with_settings(m, &raw, &r), KJ_ERROR_STRUCT_SIZE) << "not prepared by its _init";
    EXPECT_EQ(kj_assembly_settings_init(nullptr, sizeof raw), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_assembly_settings_init(&raw, sizeof raw - 8), KJ_ERROR_STRUCT_SIZE);
    const auto refused = [&](auto change) {
        kj_assembly_settings s = default_settings();
        change(s);
        const kj_status status = kj_mechanism_assemble_with_settings(m, &s, &r);
        EXPECT_EQ(status, KJ_ERROR_INVALID_ARGUMENT);
        EXPECT_NE(std::string(kj_last_error_message()).find("settings."), std::string::npos) << kj_last_error_message();
        EXPECT_TRUE(same_bits(before, all_poses(m)));
    };
    refused([](kj_assembly_settings& s) { s.max_starts = 0; });
    refused([](kj_assembly_settings& s) { s.max_starts = 4097; });
    refused([](kj_assembly_settings& s) { s.max_iterations = 0; });
    refused([](kj_assembly_settings& s) { s.max_iterations = 1001; });
    refused([](kj_assembly_settings& s) { s.work_budget = NAN; });
    refused([](kj_assembly_settings& s) { s.work_budget = INFINITY; });
    refused([](kj_assembly_settings& s) { s.work_budget = 999.0; });
    refused([](kj_assembly_settings& s) { s.work_budget = 6e10; });
    EXPECT_EQ(kj_mechanism_assemble_with_settings(KJ_NULL_MECHANISM, nullptr, &r), KJ_ERROR_NULL_POINTER);
    kj_assembly_settings s = default_settings();
    EXPECT_EQ(kj_mechanism_assemble_with_settings(KJ_NULL_MECHANISM, &s, &r), KJ_ERROR_INVALID_HANDLE);
    EXPECT_EQ(kj_mechanism_assemble_with_settings(m, &s, nullptr), KJ_OK);  // the report is optional
}
