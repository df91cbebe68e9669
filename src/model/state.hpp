// The live state of a mechanism, as a value: what solving, assembly and inverse queries change.
// Undo is a copy of it taken before (Mechanism::save_state), put back on failure or after a query
// that must change nothing (Mechanism::restore_state).
#pragma once

#include "../joints/joint_model.hpp"
#include "settings.hpp"

#include <array>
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

// The last closed solves, newest first through `newest`, that the motion predictor extrapolates
// from (src/solve/motion_predictor.hpp). Part of the state: a restored State predicts as it did.
struct MotionHistory {
    static constexpr int kDepth = 5;
    struct Closed {
        std::vector<Pose> poses;     // per body
        std::vector<double> inputs;  // the motion coordinates this pose met
    };
    std::array<Closed, kDepth> closed;
    bool tracking = false;  // the kind of solve the history holds (inverse tracking or forward)
    int newest = 0;
    int count = 0;              // valid entries, 0 .. kDepth
    unsigned rows_version = 0;  // the mechanism's rows when the newest entry was recorded
};

struct State {
    std::vector<Pose> poses;         // per body: where it is now (unit rotation)
    std::vector<JointState> joints;  // per coordinate slot: drives, limits held, values with their turns
    std::vector<Target> targets;     // inverse mode's goals, one per body at most
    SolveReport report;              // of the last solve
    MotionHistory history;           // the predictor's closed solves
};

}  // namespace kj
