// The part of the State a solve moves (the poses and the joint states), kept so that a trial, a
// sub-step, a pass or a whole solve can be undone. Sized once per topology; saving and restoring
// copy into that storage and allocate nothing. The State-level undo of a whole call is StateGuard.
#pragma once

#include "../model/joint_values.hpp"

#include <vector>

namespace kj {

struct Checkpoint {
    std::vector<Pose> poses;         // per body
    std::vector<double> values;      // per slot: the joint values alone (a trial's undo)
    std::vector<JointState> states;  // per slot: whole, with the drives and the limits held

    void size_for(size_t body_count, size_t slot_count) {
        poses.resize(body_count);
        values.resize(slot_count);
        states.resize(slot_count);
    }
    // The poses and the joint values: all a Newton trial changes.
    void save_pose(const State& state) {
        for (size_t b = 0; b < poses.size(); ++b) poses[b] = state.poses()[b];
        for (size_t s = 0; s < values.size(); ++s) values[s] = state.joint_states()[s].value;
    }
    // The poses and the whole joint states (the values too).
    void save(const State& state) {
        save_pose(state);
        states = state.joint_states();
    }
    // Back to the saved poses and values, the limits held and the drives as they are now.
    void restore_pose(State& state) const {
        std::vector<Pose>& now = state.mutable_poses();
        for (size_t b = 0; b < poses.size(); ++b) now[b] = poses[b];
        std::vector<JointState>& joints = state.mutable_joint_states();
        for (size_t s = 0; s < values.size(); ++s) joints[s].value = values[s];
    }
    // Back to the saved poses and whole joint states.
    void restore(State& state) const {
        std::vector<Pose>& now = state.mutable_poses();
        for (size_t b = 0; b < poses.size(); ++b) now[b] = poses[b];
        state.mutable_joint_states() = states;
    }
};

}  // namespace kj
