// The live state of a mechanism, as a value: the only thing solving, assembly and inverse queries
// change. A copy is a snapshot; restore() puts one back. Every writable access moves the state's
// epoch, which never comes back (a restore moves it on too), so a linearization tagged with an
// epoch belongs to that state and no other (src/solve/linearization.hpp).
#pragma once

#include "../joints/joint_model.hpp"
#include "settings.hpp"

#include <array>
#include <cstdint>
#include <exception>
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
    unsigned rows_version = 0;  // the rows when the newest entry was recorded (rows_version(model, state))
};

// The velocities of the state's pose for the drive rates last asked for (src/motion/velocity.hpp):
// read-outs only, so writing them moves no epoch; `of_epoch` tells which pose they belong to.
struct Velocities {
    std::vector<Eigen::Matrix<double, 6, 1>> bodies;  // per body: origin velocity (mm/s), angular velocity (rad/s), world
    std::vector<double> slot_rates;                   // per slot: its coordinate's rate (rad/s or mm/s); drivable slots
    std::uint64_t of_epoch = ~std::uint64_t{0};       // no state's: none computed yet
};

// The accelerations of the state's pose for those velocities and the drive accelerations last asked
// for (src/motion/acceleration.hpp); a velocity solve makes them stale (of no epoch).
struct Accelerations {
    std::vector<Eigen::Matrix<double, 6, 1>> bodies;  // per body: origin acceleration (mm/s^2), angular acceleration (rad/s^2), world
    std::vector<double> slot_accelerations;           // per slot (rad/s^2 or mm/s^2); drivable slots
    std::uint64_t of_epoch = ~std::uint64_t{0};
};

class State {
public:
    // Per body: where it is now (unit rotation).
    const std::vector<Pose>& poses() const { return poses_; }
    // Per coordinate slot: drives, limits held, values with their turns.
    const std::vector<JointState>& joint_states() const { return joints_; }
    // Inverse mode's goals, one per body at most.
    const std::vector<Target>& targets() const { return targets_; }
    const SolveReport& report() const { return report_; }  // of the last solve
    const MotionHistory& history() const { return history_; }
    Frame frame(int body) const { return body == kGround ? Frame{} : frame_of(poses_[body]); }

    // Writable access moves the epoch: take it only to write.
    std::vector<Pose>& mutable_poses() {
        ++epoch_;
        return poses_;
    }
    std::vector<JointState>& mutable_joint_states() {
        ++epoch_;
        return joints_;
    }
    // `rows_change`: the targets' rows change (a target added or removed, or its point or kind), not
    // only where they aim.
    std::vector<Target>& mutable_targets(bool rows_change) {
        ++epoch_;
        if (rows_change) ++targets_version_;
        return targets_;
    }
    // The report and the predictor's history describe the state; writing them changes no pose.
    SolveReport& mutable_report() { return report_; }
    MotionHistory& mutable_history() { return history_; }
    const Velocities& velocities() const { return velocities_; }
    Velocities& mutable_velocities() { return velocities_; }
    const Accelerations& accelerations() const { return accelerations_; }
    Accelerations& mutable_accelerations() { return accelerations_; }
    // The model changed under this state (limits, settings, a body fixed): what was made from it is
    // stale. A change that may be refused takes TouchOnChange instead.
    void touch() { ++epoch_; }
    // A drive was set or cleared: the rows change.
    void note_drives_changed() {
        ++epoch_;
        ++rows_version_;
    }

    std::uint64_t epoch() const { return epoch_; }
    // Bumped whenever the drives change (with Model::rows_version, the solver's rows).
    unsigned rows_version() const { return rows_version_; }
    // Bumped whenever the targets' rows change (they only enter inverse solves).
    unsigned targets_version() const { return targets_version_; }

    // Puts a snapshot back, moving the epoch on, and the rows and targets versions when the drives or
    // the targets' rows differ. What was current in the snapshot is current again: the velocities and
    // accelerations of its epoch, and a motion history of its rows. The snapshot must have the same
    // bodies and slots (checked).
    void restore(const State& saved);

    // Adding a body or a joint (the model grows; Mechanism only).
    void add_body(const Pose& pose) {
        ++epoch_;
        poses_.push_back(pose);
    }
    void insert_slot(size_t slot, const JointState& state) {
        ++epoch_;
        joints_.insert(joints_.begin() + static_cast<std::ptrdiff_t>(slot), state);
    }

private:
    friend class StateSnapshotFields;  // the State as bytes (state_snapshot.hpp)
    std::vector<Pose> poses_;
    std::vector<JointState> joints_;
    std::vector<Target> targets_;
    SolveReport report_;
    MotionHistory history_;
    Velocities velocities_;
    Accelerations accelerations_;
    std::uint64_t epoch_ = 0;
    unsigned rows_version_ = 0;
    unsigned targets_version_ = 0;
};

// Touches the state when the change it guards goes through: a refused one (it throws) leaves what
// was made from the state, velocities and accelerations among it, as readable as before.
class TouchOnChange {
public:
    explicit TouchOnChange(State& state) : state_(state), exceptions_(std::uncaught_exceptions()) {}
    ~TouchOnChange() {
        if (std::uncaught_exceptions() == exceptions_) state_.touch();
    }
    TouchOnChange(const TouchOnChange&) = delete;
    TouchOnChange& operator=(const TouchOnChange&) = delete;

private:
    State& state_;
    int exceptions_;
};

}  // namespace kj
