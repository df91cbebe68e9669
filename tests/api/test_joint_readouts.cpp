// Joint read-back for editors (kj_mechanism_get_joint_readouts): the world anchors and axes against
// the bodies' poses and the joints' definitions, the residual against the anchors' own distance, the
// coordinates and limits against the per-joint calls, and the joints a pose leaves open.
#include "../random/chain_mechanism.hpp"
#include "editor_support.hpp"
#include "motion_support.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace kjtest;

namespace {

// A point of a body (or the world) in the world, from the body's pose as kj_body_get_pose gives it.
Vec3 world_point(kj_mechanism_id m, int32_t body, const kj_vec3& local) {
    if (body == KJ_WORLD) return to_eigen(local);
    const BodyPose p = pose_of(m, body);
    return p.rotation * to_eigen(local) + p.position;
}

Vec3 world_direction(kj_mechanism_id m, int32_t body, const kj_vec3& local) {
    const Vec3 unit = to_eigen(local).normalized();
    return body == KJ_WORLD ? unit : Vec3(pose_of(m, body).rotation * unit);
}

// Every readout of a mechanism against what the bodies, the definitions and the per-joint calls say.
void expect_readouts_agree(kj_mechanism_id m, const char* what) {
    const std::vector<kj_joint_readout> all = readouts(m);
    for (int32_t j = 0; j < static_cast<int32_t>(all.size()); ++j) {
        const kj_joint_readout& r = all[static_cast<size_t>(j)];
        const kj_joint_def def = definition(m, j);
        EXPECT_EQ(r.type, def.type);
        EXPECT_EQ(r.struct_size, sizeof r);
        const Vec3 a = world_point(m, def.body_a, def.anchor_a), b = world_point(m, def.body_b, def.anchor_b);
        EXPECT_LT((to_eigen(r.anchor_a) - a).norm(), 1e-9) << what << " joint " << j;
        EXPECT_LT((to_eigen(r.anchor_b) - b).norm(), 1e-9) << what << " joint " << j;
        if (def.type != KJ_JOINT_SPHERICAL && def.type != KJ_JOINT_DISTANCE) {
            EXPECT_LT((to_eigen(r.axis_a) - world_direction(m, def.body_a, def.axis_a)).norm(), 1e-12) << what << " joint " << j;
        }
        const bool given_axis_b = def.axis_b.x != 0 || def.axis_b.y != 0 || def.axis_b.z != 0;
        if (given_axis_b) {
            EXPECT_LT((to_eigen(r.axis_b) - world_direction(m, def.body_b, def.axis_b)).norm(), 1e-12) << what << " joint " << j;
        }
        // A point-coincident joint misses by the anchors' distance, in its position rows alone.
        if (def.type == KJ_JOINT_SPHERICAL || def.type == KJ_JOINT_UNIVERSAL) {
            EXPECT_NEAR(r.residual_mm, (b - a).norm(), 1e-12 + 1e-12 * (b - a).norm()) << what << " joint " << j;
        }
        if (def.type == KJ_JOINT_UNIVERSAL && r.residual_deg < 1e-9) {
            EXPECT_NEAR(r.axes_angle_deg, 90.0, 1e-7) << what << " joint " << j;
        }
        double coordinates[KJ_MAX_JOINT_COORDINATES];
        int32_t count = 0;
        ASSERT_EQ(kj_joint_get_coordinates(m, j, coordinates, KJ_MAX_JOINT_COORDINATES, &count), KJ_OK);
        ASSERT_EQ(r.coordinate_count, count);
        EXPECT_EQ(std::memcmp(r.coordinates, coordinates, sizeof(double) * static_cast<size_t>(count)), 0) << what << " joint " << j;
        int32_t scalars = 0;
        kj_joint_scalar_coordinate_count(m, j, &scalars);
        ASSERT_EQ(r.scalar_count, scalars);
        for (int32_t k = 0; k < scalars; ++k) {
            kj_coordinate_state s{};
            s.struct_size = sizeof s;
            ASSERT_EQ(kj_joint_get_coordinate_state(m, j, k, &s), KJ_OK);
            EXPECT_EQ(r.scalar_value[k], s.value);
            EXPECT_EQ((r.scalar_flags[k] & KJ_COORDINATE_DRIVEN) != 0, s.driven != 0);
            EXPECT_EQ((r.scalar_flags[k] & KJ_COORDINATE_LIMITED) != 0, s.use_limits != 0);
            EXPECT_EQ((r.scalar_flags[k] & KJ_COORDINATE_HELD) != 0, s.limit_active != 0);
            EXPECT_EQ((r.scalar_flags[k] & KJ_COORDINATE_CLAMPED) != 0, s.drive_clamped != 0);
            if (s.use_limits) {
                EXPECT_EQ(r.to_lower[k], s.value - s.lower_limit);
                EXPECT_EQ(r.to_upper[k], s.upper_limit - s.value);
            } else {
                EXPECT_EQ(r.to_lower[k], std::numeric_limits<double>::infinity());
            }
        }
    }
}

}  // namespace

TEST(JointReadouts, Delta19AgreesWithItsBodiesAndDefinitionsAlongItsTrajectory) {
    MechanismHandle m;
    kjref_delta19 d{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    KJ_ASSERT_OK(kj_joint_set_limits(m, d.motor[0], 1, -30.0, 45.0));
    for (int k = 0; k < 120; ++k) {
        KJ_ASSERT_OK(kjref_delta19_drive_step(m, &d, k, 0.0, nullptr));
        ASSERT_TRUE(solve(m).converged);
        if (k % 40 != 0) continue;
        expect_readouts_agree(m, "delta19");
        for (const kj_joint_readout& r : readouts(m)) {
            EXPECT_LT(r.residual_mm, 1e-9);
            EXPECT_LT(r.residual_deg, 1e-9);
        }
    }
}

TEST(JointReadouts, RandomChainsAgreeWithTheirBodiesAndDefinitions) {
    int compared = 0;
    for (uint64_t seed = 0; seed < 30; ++seed) {
        const kjrandom::Chain chain = kjrandom::generate_chain(seed);
        const kj_mechanism_id m = kjrandom::build_mechanism(chain);
        if (m == KJ_NULL_MECHANISM) continue;
        for (int32_t joint : chain.drives) kj_joint_set_drive(m, joint, 3.0);
        solve(m);
        expect_readouts_agree(m, ("random chain " + std::to_string(seed)).c_str());
        kj_mechanism_destroy(m);
        ++compared;
    }
    EXPECT_GE(compared, 25);
}

// A body moved off its closed pose opens exactly the joints that touch it.
TEST(JointReadouts, ABodyMovedOffOpensExactlyItsJoints) {
    MechanismHandle m;
    kjref_delta19 d{};
    KJ_ASSERT_OK(kjref_build_delta19(m, &d));
    ASSERT_TRUE(solve(m).converged);
    move_body_by(m, d.platform, Vec3(3.0, 4.0, 0.0));
    const std::vector<kj_joint_readout> all = readouts(m);
    int open = 0;
    for (int32_t j = 0; j < static_cast<int32_t>(all.size()); ++j) {
        const kj_joint_def def = definition(m, j);
        const bool touches = def.body_a == d.platform || def.body_b == d.platform;
        const double miss = all[static_cast<size_t>(j)].residual_mm;
        if (touches) {
            EXPECT_GT(miss, 1.0) << "joint " << j;
            ++open;
        } else {
            EXPECT_LT(miss, 1e-9) << "joint " << j;
        }
    }
    EXPECT_GE(open, 4);
    expect_readouts_agree(m, "delta19 with its platform moved");
}

// A rocker held at its limit: flagged, its distance to that limit zero, the other positive.
TEST(JointReadouts, AHeldLimitIsFlaggedAndItsDistanceIsZero) {
    MechanismHandle m;
    kjref_fourbar fb{};
    ASSERT_TRUE(hold_rocker_at_its_limit(m, fb));
    const kj_joint_readout r = readouts(m)[static_cast<size_t>(fb.rocker_ground)];
    EXPECT_EQ(r.scalar_flags[0], KJ_COORDINATE_LIMITED | KJ_COORDINATE_HELD);
    EXPECT_LT(std::min(std::abs(r.to_lower[0]), std::abs(r.to_upper[0])), 1e-9);
    EXPECT_GT(std::max(r.to_lower[0], r.to_upper[0]), 1.0);
    expect_readouts_agree(m, "four-bar at its rocker's limit");
}

TEST(JointReadouts, BadCallsAreRefusedAndAnUnknownSizeWritesPacked) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    int32_t count = 0;
    EXPECT_EQ(kj_mechanism_get_joint_readouts(m, nullptr, 0, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_get_joint_readouts(KJ_NULL_MECHANISM, nullptr, 0, &count), KJ_ERROR_INVALID_HANDLE);
    KJ_ASSERT_OK(kj_mechanism_get_joint_readouts(m, nullptr, 0, &count));
    ASSERT_EQ(count, 4);
    std::vector<kj_joint_readout> short_array(3);
    short_array[0].struct_size = sizeof(kj_joint_readout);
    std::vector<unsigned char> before(reinterpret_cast<unsigned char*>(short_array.data()),
                                      reinterpret_cast<unsigned char*>(short_array.data() + 3));
    EXPECT_EQ(kj_mechanism_get_joint_readouts(m, short_array.data(), 3, &count), KJ_ERROR_CAPACITY);
    EXPECT_EQ(std::memcmp(before.data(), short_array.data(), before.size()), 0) << "a refused call wrote";
    // struct_size 0 (or any size no release had) writes the first release's readouts, packed.
    std::vector<kj_joint_readout> unset(4);
    unset[0].struct_size = 0;
    KJ_ASSERT_OK(kj_mechanism_get_joint_readouts(m, unset.data(), 4, nullptr));
    const std::vector<kj_joint_readout> sized = readouts(m);
    EXPECT_EQ(std::memcmp(unset.data(), sized.data(), sizeof(kj_joint_readout) * 4), 0);
}
