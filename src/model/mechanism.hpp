// The mechanism: bodies, joints, drives, limits and settings. Solving lives in solver.hpp.
#pragma once

#include "../joints/joint_model.hpp"
#include "coupling.hpp"
#include "settings.hpp"
#include "state.hpp"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace kj {

// A body of the model. Where it is now is the mechanism's State (Mechanism::poses).
struct Body {
    std::string name;
    bool fixed = false;
    Pose assembled_pose;  // as the caller gave it when adding the body (the rotation's length too)
};

// The model takes and keeps numbers in the caller's units (mm, degrees) and converts them once into
// the core's (mm, radians). Every number that comes in (positions, anchors, targets, drive values,
// limits) lies within +-kMaxMagnitude: far beyond any mechanism (1000 km, or 160 million turns), and far enough
// inside double's range that no norm or product of two overflows.
constexpr double kMaxMagnitude = 1e9;
// The largest mechanism and the longest name (UTF-8 bytes) accepted; kj.h publishes the same values.
constexpr int kMaxBodies = 1'000'000;
constexpr int kMaxJoints = 1'000'000;
constexpr int kMaxCouplings = 1'000'000;
constexpr size_t kMaxNameBytes = 1024;
// find_body and find_joint: no body or joint has the name (-1 is the world's index).
constexpr int kNotFound = -2;
// Solver settings' ranges, which bound one solve's work.
constexpr int kMaxIterationsSetting = 1000;
constexpr int kMaxSubstepsSetting = 10000;
constexpr double kMinDriveStepDeg = 1e-3;
constexpr double kMinDriveStepMm = 1e-3;
// A screw's lead (mm per turn) is at least this, in magnitude.
constexpr double kMinScrewLeadMm = 1e-6;

class Mechanism {
public:
    int add_body(const std::string& name, const Pose& pose, bool fixed);
    // The assembled pose (the current body poses) becomes joint value `value_at_assembly`.
    int add_joint(const JointSpec& spec);
    // Couples two joints' values (src/model/coupling.hpp); returns the coupling's index.
    int add_coupling(const CouplingSpec& spec);
    int find_body(const std::string& name) const;   // kNotFound if absent
    int find_joint(const std::string& name) const;  // kNotFound if absent

    // The one check of each index, worded once: throws OutOfRange naming `what` and the count.
    void require_body(int body, const char* what) const;          // a body, not the world
    void check_body_reference(int body, const char* what) const;  // a body, or the world (-1)
    void require_joint(int joint) const;

    // The slot of a joint's scalar coordinate `coordinate` (kj_joint_state.coordinates' index); throws
    // OutOfRange naming the joint's scalar coordinates when it is none of them.
    int coordinate_slot(int joint, int coordinate) const;
    // The slot of a joint's value for the calls that take a joint alone: refused (InvalidState, naming
    // `per_coordinate_call`) for a joint with several scalar coordinates.
    int value_slot(int joint, const char* per_coordinate_call) const;

    // Drive values and limits of a slot in its caller unit (deg or mm). check_drive throws what
    // set_drive would, changing nothing: for calls that set several drives or none.
    void check_drive(int slot, double value) const;
    void set_drive(int slot, double value);
    void clear_drive(int slot);
    void set_limits(int slot, bool enabled, double lower, double upper);
    // Moves a body; the values of the joints it carries follow the new pose.
    void set_body_pose(int body, const Pose& pose);
    // Pins a body in place (a floating base held for a projection) or frees it again.
    void set_body_fixed(int body, bool fixed);
    void set_settings(const SolverSettings& settings);
    // One target per body: setting a body's target again replaces it.
    void set_target(const Target& target);
    void clear_target(int body);
    void swap_targets(std::vector<Target>& targets);  // exchanges the whole list (inverse queries)
    const std::vector<Target>& targets() const { return state_.targets; }
    void check_target(const Target& target) const;

    // The model: what the caller defined.
    const std::vector<Body>& bodies() const { return bodies_; }
    const std::vector<Joint>& joints() const { return joints_; }
    const std::vector<Coupling>& couplings() const { return couplings_; }
    // Per slot (joint_states' index): slot j < joints().size() is joint j's value, then the other
    // scalar coordinates of cylindrical and planar joints (src/joints/joint_model.hpp).
    const std::vector<CoordinateSlot>& coordinate_slots() const { return slots_; }
    void require_coupling(int coupling) const;
    // Per joint: the number of couplings it takes part in.
    const std::vector<int>& joint_coupling_counts() const { return joint_coupling_counts_; }
    const SolverSettings& settings() const { return settings_; }

    // The live state: what solving, assembly and inverse queries change.
    const State& state() const { return state_; }
    const std::vector<Pose>& poses() const { return state_.poses; }
    const std::vector<JointState>& joint_states() const { return state_.joints; }  // per slot
    const SolveReport& report() const { return state_.report; }
    // Writable access moves the state epoch: take it only to write.
    std::vector<Pose>& mutable_poses() {
        ++state_epoch_;
        return state_.poses;
    }
    std::vector<JointState>& mutable_joint_states() {
        ++state_epoch_;
        return state_.joints;
    }
    SolveReport& mutable_report() { return state_.report; }
    MotionHistory& mutable_history() { return state_.history; }

    Frame frame(int body) const { return body == kGround ? Frame{} : frame_of(state_.poses[body]); }
    // Free coordinates of a joint at the current pose (core units: rad or mm); returns how many.
    int joint_coordinates(int joint, double out[kMaxJointCoordinates]) const;
    // The primary value: revolute/prismatic value, universal first angle, spherical rotation angle.
    double joint_value(int joint) const;
    // A slot's coordinate at the current pose (core units), continuous from its last accepted value.
    double slot_value(int slot) const;
    double length_scale() const;
    // Bumped whenever bodies or joints are added: the solver re-analyses the pattern.
    unsigned topology_version() const { return topology_version_; }
    // Bumped whenever the set of rows changes (drives set or cleared, limits changed).
    unsigned rows_version() const { return rows_version_; }
    // Bumped whenever the targets change (they only enter inverse solves).
    unsigned targets_version() const { return targets_version_; }
    // Moves with every change to the poses, the joint states, the drives, limits, targets or settings,
    // and with every restore (a refused call may move it too: that costs one refactorization at most),
    // and never comes back: a linearization tagged with it belongs to this
    // state and no other (src/solve/linearization.hpp).
    std::uint64_t state_epoch() const { return state_epoch_; }

    // Copies the live state into `out` (reusing its storage); restore_state puts such a copy back,
    // moving the rows and targets versions when the drives or the targets' rows differ. The bodies
    // and joints must be the ones it was saved with.
    void save_state(State& out) const { out = state_; }
    void restore_state(const State& saved);

private:
    std::vector<Body> bodies_;
    std::vector<Joint> joints_;
    std::vector<Coupling> couplings_;
    std::vector<CoordinateSlot> slots_;
    std::vector<int> joint_coupling_counts_;
    std::unordered_map<std::string, int> body_names_, joint_names_;  // named ones: lookups in constant time
    SolverSettings settings_;
    State state_;
    unsigned topology_version_ = 0;
    unsigned rows_version_ = 0;
    unsigned targets_version_ = 0;
    std::uint64_t state_epoch_ = 0;
};

}  // namespace kj
