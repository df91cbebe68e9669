// Everything a caller can read back from a mechanism, as bytes: a failed call (and the pure inverse
// query) must leave it bit-identical, and an OK call must leave every number in it finite.
#pragma once

#include <kinematic_joints/kj.h>

#include <string>
#include <vector>

namespace kj_fuzz {

struct MechanismSnapshot {
    // What the mechanism is made of and holds beyond the parts below, as bytes: every body's, joint's
    // and coupling's definition with its name, every scalar coordinate's state (drives and limits of
    // every coordinate) and the state snapshot (kj_mechanism_save_state: targets, held limits, turns,
    // the motion history). The costly part: taken when a call may have changed it.
    bool has_definition = false;
    std::string definition;
    std::vector<kj_pose> poses;
    std::vector<double> joint_values;
    std::vector<kj_joint_state> joint_states;
    std::vector<int32_t> active_joints;
    kj_solve_report report{};
    kj_solver_settings settings{};

    bool operator==(const MechanismSnapshot& other) const;
    const char* first_difference(const MechanismSnapshot& other) const;  // for the finding's report
    // The same, in what kj_mechanism_save_state restores (all but the definition and the settings).
    const char* first_state_difference(const MechanismSnapshot& other) const;
    bool all_finite() const;
};

// Reads every readable part of a live mechanism; a read that fails is itself an invariant violation.
MechanismSnapshot take_snapshot(kj_mechanism_id mechanism, bool with_definition = true);

// Reports an invariant violation and aborts, which the fuzzer records as a finding.
[[noreturn]] void violation(const char* what, const char* detail = "");

}  // namespace kj_fuzz
