// A mechanism rebuilt from what the read-back calls return (body poses, and per joint the readout's
// world anchors and axes, values, limits and drives; the definitions give only names, types, bodies
// and the rod length) solves as the original: what an editor shows is enough to stand for the joints.
// Not bit for bit: a local anchor recovered from a world anchor as R^T (a - p) carries the pose's
// rounding, and each solve stops within its tolerance (1e-10 mm) of the exact pose, so the two agree
// within what that allows a random chain's conditioning (1e-7 mm or deg), over hundreds of solves.
// An anchor taken in the wrong frame or a value from the wrong origin misses by millimetres.
#include "../random/chain_mechanism.hpp"
#include "editor_support.hpp"

#include <algorithm>
#include <string>

using namespace kjtest;

namespace {

Vec3 to_local(kj_mechanism_id m, int32_t body, const kj_vec3& world, bool point) {
    if (body == KJ_WORLD) return to_eigen(world);
    const BodyPose p = pose_of(m, body);
    return p.rotation.conjugate() * (to_eigen(world) - (point ? p.position : Vec3::Zero()));
}

kj_joint_def rebuilt_joint(kj_mechanism_id m, int32_t joint, const kj_joint_readout& r) {
    const kj_joint_def original = definition(m, joint);
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.name = original.name;
    def.type = r.type;
    def.body_a = original.body_a;
    def.body_b = original.body_b;
    def.anchor_a = to_abi(to_local(m, def.body_a, r.anchor_a, true));
    def.anchor_b = to_abi(to_local(m, def.body_b, r.anchor_b, true));
    def.axis_a = to_abi(to_local(m, def.body_a, r.axis_a, false));
    def.axis_b = to_abi(to_local(m, def.body_b, r.axis_b, false));
    def.distance = original.distance;
    def.lead = original.lead;
    if (r.scalar_count == 1) {
        // Built where the original stands: its value there is the value the assembled pose stands for.
        def.value_at_assembly = r.scalar_value[0];
        def.use_limits = (r.scalar_flags[0] & KJ_COORDINATE_LIMITED) != 0;
        def.lower_limit = r.lower_limit[0];
        def.upper_limit = r.upper_limit[0];
    }
    return def;
}

// The copy: bodies where the original's are now, joints from the readouts, drives at their values.
void rebuild(kj_mechanism_id original, kj_mechanism_id copy) {
    int32_t bodies = 0;
    KJ_ASSERT_OK(kj_mechanism_body_count(original, &bodies));
    for (int32_t b = 0; b < bodies; ++b) {
        kj_body_def def;
        kj_body_def_init(&def, sizeof def);
        KJ_ASSERT_OK(kj_mechanism_get_body_def(original, b, &def));
        KJ_ASSERT_OK(kj_body_get_pose(original, b, &def.pose));
        int32_t added = -1;
        KJ_ASSERT_OK(kj_mechanism_add_body(copy, &def, &added));
    }
    const std::vector<kj_joint_readout> all = readouts(original);
    for (int32_t j = 0; j < static_cast<int32_t>(all.size()); ++j) {
        const kj_joint_def def = rebuilt_joint(original, j, all[static_cast<size_t>(j)]);
        int32_t added = -1;
        KJ_ASSERT_OK(kj_mechanism_add_joint(copy, &def, &added));
    }
    for (int32_t j = 0; j < static_cast<int32_t>(all.size()); ++j) {
        const kj_joint_readout& r = all[static_cast<size_t>(j)];
        if (r.scalar_count == 1 && (r.scalar_flags[0] & KJ_COORDINATE_DRIVEN) != 0) {
            KJ_ASSERT_OK(kj_joint_set_drive(copy, j, r.scalar_value[0]));
        }
    }
}

// The largest difference between the two (mm, or deg for a turning value): bodies' origins, joints'
// world anchors (where the bodies' turns show, at the mechanism's own lever arms) and drivable values.
// A joint without a scalar coordinate (spherical, universal) has no value of record to carry across:
// its angles count from the pose it was built at, and its anchors say where it stands.
double largest_difference(kj_mechanism_id a, kj_mechanism_id b) {
    int32_t bodies = 0;
    kj_mechanism_body_count(a, &bodies);
    double worst = 0;
    for (int32_t i = 0; i < bodies; ++i) worst = std::max(worst, (pose_of(a, i).position - pose_of(b, i).position).norm());
    const std::vector<kj_joint_readout> ra = readouts(a), rb = readouts(b);
    for (size_t j = 0; j < ra.size(); ++j) {
        worst = std::max(worst, (to_eigen(ra[j].anchor_a) - to_eigen(rb[j].anchor_a)).norm());
        worst = std::max(worst, (to_eigen(ra[j].anchor_b) - to_eigen(rb[j].anchor_b)).norm());
        if (ra[j].scalar_count == 1) worst = std::max(worst, std::abs(ra[j].scalar_value[0] - rb[j].scalar_value[0]));
    }
    return worst;
}

}  // namespace

TEST(ReadoutRebuild, Delta19RebuiltMidTrajectorySolvesAsTheOriginal) {
    MechanismHandle m, copy;
    kjref_delta19 d{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    KJ_ASSERT_OK(kj_joint_set_limits(m, d.motor[0], 1, -30.0, 45.0));
    for (int k = 0; k < 37; ++k) {
        KJ_ASSERT_OK(kjref_delta19_drive_step(m, &d, k, 0.0, nullptr));
        ASSERT_TRUE(solve(m).converged);
    }
    rebuild(m, copy);
    EXPECT_LT(largest_difference(m, copy), 1e-12) << "the copy starts where the original stands";
    double worst = 0;
    for (int k = 37; k < 437; ++k) {
        KJ_ASSERT_OK(kjref_delta19_drive_step(m, &d, k, 0.0, nullptr));
        KJ_ASSERT_OK(kjref_delta19_drive_step(copy, &d, k, 0.0, nullptr));
        const kj_solve_report a = solve(m), b = solve(copy);
        ASSERT_TRUE(a.converged && b.converged) << "step " << k;
        EXPECT_EQ(a.clamped_drive_count, b.clamped_drive_count) << "step " << k;
        worst = std::max(worst, largest_difference(m, copy));
    }
    EXPECT_LT(worst, 1e-7) << "largest difference over 400 steps";
    kj_coordinate_state held{};
    held.struct_size = sizeof held;
    KJ_ASSERT_OK(kj_joint_get_coordinate_state(copy, d.motor[0], 0, &held));
    EXPECT_TRUE(held.use_limits && held.lower_limit == -30.0 && held.upper_limit == 45.0) << "the limits came across";
}

TEST(ReadoutRebuild, RandomChainsRebuiltAtASolvedPoseSolveAsTheOriginals) {
    int compared = 0;
    for (uint64_t seed = 0; seed < 30; ++seed) {
        const kjrandom::Chain chain = kjrandom::generate_chain(seed);
        const kj_mechanism_id m = kjrandom::build_mechanism(chain);
        if (m == KJ_NULL_MECHANISM) continue;
        for (int32_t joint : chain.drives) kj_joint_set_drive(m, joint, 4.0);
        if (!solve(m).converged) {
            kj_mechanism_destroy(m);
            continue;
        }
        MechanismHandle copy;
        rebuild(m, copy);
        double worst = 0;
        bool both = true;
        for (int k = 1; k <= 40 && both; ++k) {
            for (int32_t joint : chain.drives) {
                const double value = 4.0 + 0.5 * k;
                kj_joint_set_drive(m, joint, value);
                kj_joint_set_drive(copy, joint, value);
            }
            const kj_solve_report a = solve(m), b = solve(copy);
            EXPECT_EQ(a.converged, b.converged) << "seed " << seed << " step " << k;
            both = a.converged && b.converged;
            if (both) worst = std::max(worst, largest_difference(m, copy));
        }
        EXPECT_LT(worst, 1e-7) << "seed " << seed;
        kj_mechanism_destroy(m);
        ++compared;
    }
    EXPECT_GE(compared, 20);
}
