// The live state of a mechanism, as a value: what solving, assembly and inverse queries change.
// Undo is a copy of it taken before (Mechanism::save_state), put back on failure or after a query
// that must change nothing (Mechanism::restore_state).
#pragma once

#include "joint_model.hpp"
#include "settings.hpp"

#include <vector>

namespace kj {

// A Cartesian goal for inverse mode: `local_point` of `body` at `world_point`, optionally with the
// body frame at `world_rotation` too.
struct Target {
    int body = 0;
    Vec3 local_point = Vec3::Zero();
    Vec3 world_point = Vec3::Zero();
    bool has_orientation = false;
    Quat world_rotation = Quat::Identity();
};

struct State {
    std::vector<Pose> poses;         // per body: where it is now (unit rotation)
    std::vector<JointState> joints;  // per joint: drives, limits held, values with their turns
    std::vector<Target> targets;     // inverse mode's goals, one per body at most
    SolveReport report;              // of the last solve
};

}  // namespace kj
