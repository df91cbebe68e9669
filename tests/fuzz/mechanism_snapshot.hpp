// Everything a caller can read back from a mechanism, as bytes: a failed call (and the pure inverse
// query) must leave it bit-identical, and an OK call must leave every number in it finite.
#pragma once

#include <kinematic_joints/kj.h>

#include <string>
#include <vector>

namespace kj_fuzz {

struct MechanismSnapshot {
    bool has_json = false;  // the saved JSON is the costly part: taken when a call may have changed it
    std::string saved_json;
    std::vector<kj_pose> poses;
    std::vector<double> joint_values;
    std::vector<kj_joint_state> joint_states;
    std::vector<int32_t> active_joints;
    kj_solve_report report{};
    kj_solver_settings settings{};

    bool operator==(const MechanismSnapshot& other) const;
    const char* first_difference(const MechanismSnapshot& other) const;  // for the finding's report
    // The same, in what kj_mechanism_save_state keeps (all but the JSON and the settings).
    const char* first_state_difference(const MechanismSnapshot& other) const;
    bool all_finite() const;
};

// Reads every readable part of a live mechanism; a read that fails is itself an invariant violation.
MechanismSnapshot take_snapshot(kj_mechanism_id mechanism, bool with_json = true);

// Reports an invariant violation and aborts, which the fuzzer records as a finding.
[[noreturn]] void violation(const char* what, const char* detail = "");

}  // namespace kj_fuzz
