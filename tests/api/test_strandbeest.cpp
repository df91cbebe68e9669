// Jansen's Strandbeest (Drake's legacy URDF: 12 legs, 42 loop joints, 1 DOF), from its open zero
// configuration: assembled onto the one branch inside the joint limits, then walked through two
// crank turns, every foot against Jansen's linkage built from circle intersections.
#include "jansen_closed_form.hpp"
#include "models.hpp"

#include <cstdio>
#include <vector>

namespace kjtest {
namespace {

constexpr int kPairs = 6;
constexpr double kPhaseDeg[kPairs] = {0.0, 120.0, 240.0, 60.0, 180.0, 300.0};  // the pairs' crank_axle_m joints
const char* const kLegJoints[6] = {"joint_j_k", "joint_k_c", "joint_k_i", "joint_j_e", "joint_e_f", "joint_m_j"};
// The model README's in-limits assembly of pair01_leg1 at crank 0 (rad), and its foot (mm).
constexpr double kReadmeLeg[6] = {-1.588372833, 2.348072633, -0.620460617, -1.346273375, -1.127441650, -1.207173724};
const Point kReadmeFoot{-77.17, -825.97};

std::string leg_prefix(int pair, int leg) {
    char name[32];
    std::snprintf(name, sizeof name, "pair%02d_leg%d_", pair + 1, leg);
    return name;
}

std::string with_exact_pi(std::string text) {
    // The file writes pi and its fractions to 12 digits; these are the same angles in full.
    const std::pair<const char*, double> constants[] = {{"3.14159265359", M_PI},         {"1.57079632679", M_PI / 2},
                                                        {"2.09439510239", 2 * M_PI / 3}, {"4.18879020479", 4 * M_PI / 3},
                                                        {"1.0471975512", M_PI / 3},      {"5.23598775598", 5 * M_PI / 3}};
    for (const auto& [written, exact] : constants) {
        char full[32];
        std::snprintf(full, sizeof full, "%.17g", exact);
        for (size_t at = text.find(written); at != std::string::npos; at = text.find(written, at + 1))
            text.replace(at, std::strlen(written), full);
    }
    return text;
}

class Strandbeest : public ::testing::Test {
protected:
    void SetUp() override {
        m_ = import_urdf(read_model("drake/legacy_loop_joint/Strandbeest.urdf"));
        set_tolerance(m_, kFileTolerance);
        crank_ = joint_named(m_, "joint_crossbar_crank");
        KJ_ASSERT_OK(kj_joint_set_drive(m_, crank_, 0.0));
        KJ_ASSERT_OK(kj_mechanism_assemble(m_, &assembly_));
    }
    void TearDown() override { kj_mechanism_destroy(m_); }

    Point foot(int pair, int leg) const {
        const BodyPose p = pose_of(m_, body_named(m_, leg_prefix(pair, leg) + "bars_g_h_i"));
        const Vec3 f = p.position + p.rotation * Vec3(0.0, 0.0, 490.0);
        return Point(f.x(), f.z());
    }
    double leg_joint_deg(int pair, int leg, int k) const { return joint_value(m_, joint_named(m_, leg_prefix(pair, leg) + kLegJoints[k])); }

    std::vector<double> joint_values() const {
        int32_t count = 0;
        kj_mechanism_get_joint_values(m_, nullptr, 0, &count);
        std::vector<double> values(count);
        kj_mechanism_get_joint_values(m_, values.data(), count, &count);
        return values;
    }

    kj_mechanism_id m_ = KJ_NULL_MECHANISM;
    int32_t crank_ = -1;
    kj_assembly_report assembly_{};
};

TEST_F(Strandbeest, AssemblesOntoTheBranchInsideTheLimits) {
    EXPECT_TRUE(assembly_.closed) << "residual " << assembly_.residual_mm;
    EXPECT_EQ(assembly_.group_count, 12);  // the crank driven, each leg closes on its own
    EXPECT_EQ(assembly_.open_group_count, 0);
    kj_solve_report r;
    KJ_ASSERT_OK(kj_mechanism_get_solve_report(m_, &r));
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.active_limit_count, 0);
    for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(std::remainder(leg_joint_deg(0, 1, k) * kDeg - kReadmeLeg[k], 2 * M_PI), 0.0, 1e-8) << kLegJoints[k];
    }
    EXPECT_LT(std::abs(foot(0, 1) - kReadmeFoot), 0.01);
    // Mirror images: a pair's two legs at crank 0, and pair02's first leg with pair03's second.
    for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(wrap_deg(leg_joint_deg(0, 1, k) - leg_joint_deg(0, 2, k)), 0.0, 1e-7) << kLegJoints[k];
        EXPECT_NEAR(wrap_deg(leg_joint_deg(4, 1, k) - leg_joint_deg(4, 2, k)), 0.0, 1e-7) << kLegJoints[k];
        EXPECT_NEAR(wrap_deg(leg_joint_deg(1, 1, k) - leg_joint_deg(2, 2, k)), 0.0, 1e-7) << kLegJoints[k];
    }
}

// Each leg's closed form starts on the branch whose foot is the README's at crank 0 and follows it
// by continuity; leg 2 of a pair is leg 1's mirror image (x -> -x) at the mirrored crank angle.
TEST_F(Strandbeest, EveryFootFollowsJansensLinkageThroughTwoCrankTurns) {
    const JansenLeg leg;
    int choice = -1;
    for (int c = 0; c < 8; ++c) {
        JansenFoot trial(leg, c);
        if (std::abs(trial.at(0.0) - kReadmeFoot) < 1.0) {
            EXPECT_EQ(choice, -1) << "two branches share the README's foot";
            choice = c;
        }
    }
    ASSERT_GE(choice, 0);
    // One reference per leg, carried by continuity from crank 0 to the leg's own starting angle.
    std::vector<JansenFoot> references;
    for (int pair = 0; pair < kPairs; ++pair) {
        for (int leg_index = 0; leg_index < 2; ++leg_index) {
            JansenFoot f(leg, choice);
            const double start = (leg_index == 0 ? 1.0 : -1.0) * kPhaseDeg[pair];
            for (double a = 0.0; std::abs(a) <= std::abs(start); a += (start >= 0 ? 1.0 : -1.0)) f.at(a * kDeg);
            references.push_back(f);
        }
    }
    const std::vector<double> at_start = joint_values();
    double worst = 0.0, x_min = 1e9, x_max = -1e9, z_min = 1e9, z_max = -1e9;
    std::vector<double> heights;
    for (int step = 0; step <= 360; ++step) {
        const double crank = 2.0 * step;
        KJ_ASSERT_OK(kj_joint_set_drive(m_, crank_, crank));
        const kj_solve_report r = solve(m_);
        ASSERT_TRUE(r.converged) << "crank " << crank << " residual " << r.residual_mm;
        ASSERT_EQ(r.active_limit_count, 0) << "crank " << crank;
        for (int pair = 0; pair < kPairs; ++pair) {
            const double phi = (crank + kPhaseDeg[pair]) * kDeg;
            const Point one = references[2 * pair].at(phi);
            const Point two_mirrored = references[2 * pair + 1].at(-phi);
            worst = std::max(worst, std::abs(foot(pair, 1) - one));
            worst = std::max(worst, std::abs(foot(pair, 2) - Point(-two_mirrored.real(), two_mirrored.imag())));
        }
        if (step < 180) {
            const Point f = foot(0, 1);
            x_min = std::min(x_min, f.real()), x_max = std::max(x_max, f.real());
            z_min = std::min(z_min, f.imag()), z_max = std::max(z_max, f.imag());
            heights.push_back(f.imag());
        }
        if (step == 180 || step == 360) {
            // A whole turn brings every joint back: the walk stayed on one branch.
            const std::vector<double> now = joint_values();
            for (size_t j = 0; j < now.size(); ++j)
                ASSERT_NEAR(wrap_deg(now[j] - at_start[j]), 0.0, 1e-6) << "joint " << j << " crank " << crank;
        }
    }
    EXPECT_LT(worst, 1e-6);
    // The README's foot path: the classic flat-bottomed curve, flat to 5 mm for 133 deg of the crank.
    EXPECT_NEAR(x_max - x_min, 679.0, 1.0);
    EXPECT_NEAR(z_max - z_min, 224.0, 1.0);
    const double flat_deg = 2.0 * std::count_if(heights.begin(), heights.end(), [&](double z) { return z <= z_min + 5.0; });
    EXPECT_NEAR(flat_deg, 133.0, 4.0);
}

// What is left at the shipped file's best pose is the file's 12-digit pi: with the angles written
// in full the same assembly closes to the default 1e-10 mm.
TEST(StrandbeestFile, ClosesToRoundoffOnlyWithPiInFull) {
    for (bool exact : {false, true}) {
        const std::string text = read_model("drake/legacy_loop_joint/Strandbeest.urdf");
        const kj_mechanism_id m = import_urdf(exact ? with_exact_pi(text) : text);
        KJ_ASSERT_OK(kj_joint_set_drive(m, joint_named(m, "joint_crossbar_crank"), 30.0));
        kj_assembly_report a{};
        KJ_ASSERT_OK(kj_mechanism_assemble(m, &a));
        EXPECT_EQ(a.open_group_count, 0);
        kj_solve_report r;
        KJ_ASSERT_OK(kj_mechanism_get_solve_report(m, &r));
        if (exact) {
            EXPECT_TRUE(r.converged) << r.residual_mm;
            EXPECT_TRUE(a.closed);
        } else {
            EXPECT_GT(r.structural_residual_mm, 1e-10);
            EXPECT_LT(r.structural_residual_mm, 2e-9);
        }
        kj_mechanism_destroy(m);
    }
}

// The first solve from the open file fails and escalates its damping to the limit; after assembly
// the next solves must get the solver they would have had without that failure, and walk.
TEST(StrandbeestFile, AFailedFirstSolveLeavesNothingBehind) {
    const kj_mechanism_id m = import_urdf(read_model("drake/legacy_loop_joint/Strandbeest.urdf"));
    set_tolerance(m, kFileTolerance);
    const int32_t crank = joint_named(m, "joint_crossbar_crank");
    KJ_ASSERT_OK(kj_joint_set_drive(m, crank, 0.0));
    ASSERT_FALSE(solve(m).converged);
    kj_assembly_report a{};
    KJ_ASSERT_OK(kj_mechanism_assemble(m, &a));
    ASSERT_TRUE(a.closed);
    for (int step = 1; step <= 10; ++step) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, crank, 3.0 * step));
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged) << "crank " << 3.0 * step << " termination " << r.termination;
        EXPECT_NEAR(joint_value(m, crank), 3.0 * step, 1e-9);
    }
    kj_mechanism_destroy(m);
}

}  // namespace
}  // namespace kjtest
