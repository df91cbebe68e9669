// The mechanism: bodies, joints, drives, limits and settings. Solving lives in solver.hpp.
#pragma once

#include "input_checks.hpp"
#include "model.hpp"
#include "state.hpp"

#include <string>

namespace kj {

// The model takes and keeps numbers in the caller's units (mm, degrees) and converts them once into
// the core's (mm, radians); every number that comes in lies within +-kMaxMagnitude (input_checks.hpp).
// The largest mechanism and the longest name (UTF-8 bytes) accepted; kj.h publishes the same values.
constexpr int kMaxBodies = 1'000'000;
constexpr int kMaxJoints = 1'000'000;
constexpr int kMaxCouplings = 1'000'000;
constexpr size_t kMaxNameBytes = 1024;
// Solver settings' ranges, which bound one solve's work.
constexpr int kMaxIterationsSetting = 1000;
constexpr int kMaxSubstepsSetting = 10000;
constexpr double kMinDriveStepDeg = 1e-3;
constexpr double kMinDriveStepMm = 1e-3;
// A screw's lead (mm per turn) is at least this, in magnitude.
constexpr double kMinScrewLeadMm = 1e-6;

// The model and its live state, and every edit of either. Solving takes the two apart
// (src/solve/solver.hpp): the model constant, the state changed.
class Mechanism {
public:
    int add_body(const std::string& name, const Pose& pose, bool fixed);
    // The assembled pose (the current body poses) becomes joint value `value_at_assembly`.
    int add_joint(const JointSpec& spec);
    // Couples two joints' values (src/model/coupling.hpp); returns the coupling's index.
    int add_coupling(const CouplingSpec& spec);

    // Drive values and limits of a slot in its caller unit (deg or mm).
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

    const Model& model() const { return model_; }
    const State& state() const { return state_; }
    // For the solves, which change the state and only the state.
    State& mutable_state() { return state_; }

private:
    Model model_;
    State state_;
};

}  // namespace kj
