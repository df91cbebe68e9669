// What the editor calls' tests share: the readouts and definitions read back, and the poses that
// leave joints open.
#pragma once

#include "support.hpp"

#include <vector>

namespace kjtest {

inline std::vector<kj_joint_readout> readouts(kj_mechanism_id m) {
    int32_t count = 0;
    EXPECT_EQ(kj_mechanism_get_joint_readouts(m, nullptr, 0, &count), KJ_OK) << kj_last_error_message();
    std::vector<kj_joint_readout> out(static_cast<size_t>(count));
    if (count > 0) out[0].struct_size = sizeof(kj_joint_readout);
    EXPECT_EQ(kj_mechanism_get_joint_readouts(m, out.data(), count, &count), KJ_OK) << kj_last_error_message();
    return out;
}

inline kj_joint_def definition(kj_mechanism_id m, int32_t joint) {
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    EXPECT_EQ(kj_mechanism_get_joint_def(m, joint, &def), KJ_OK);
    return def;
}

// A body moved by `offset` (mm) from where it is, without a solve: its joints open.
inline void move_body_by(kj_mechanism_id m, int32_t body, const Vec3& offset) {
    kj_pose pose{};
    ASSERT_EQ(kj_body_get_pose(m, body, &pose), KJ_OK);
    pose.position = to_abi(to_eigen(pose.position) + offset);
    ASSERT_EQ(kj_body_set_pose(m, body, &pose), KJ_OK) << kj_last_error_message();
}

// The gripper's plunger pinned `up_mm` above where it is: beyond its 50 mm links' reach, no solve can
// close the chain.
inline void pin_plunger_beyond_reach(kj_mechanism_id m, const kjref_gripper& g, double up_mm) {
    move_body_by(m, g.plunger, Vec3(0, 0, up_mm));
    ASSERT_EQ(kj_body_set_fixed(m, g.plunger, 1), KJ_OK) << kj_last_error_message();
}

}  // namespace kjtest
