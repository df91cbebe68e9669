// Inverse mode: Cartesian targets in, active-joint values out, by the same damped least squares.
#pragma once

#include "../model/joint_values.hpp"
#include "workspaces.hpp"

#include <vector>

namespace kj {

struct InverseOutcome {
    bool reachable = false;     // targets met, no active joint at a limit
    bool chain_closed = false;  // every joint held (else the pose was restored)
    double target_distance_mm = 0.0;
};

// Moves the mechanism towards its targets by changing the active joints (the driven ones), which
// stay within their limits; their drives are left untouched. Needs a driven joint and a target.
InverseOutcome solve_inverse_in_place(const Model& model, State& state, Workspaces& workspaces, SolveReport& report);

// The same as a pure query for one target: the active slots' values (in slot order) into
// `values`; the mechanism is left exactly as it was.
InverseOutcome query_inverse(const Model& model, State& state, Workspaces& workspaces, const Target& target, std::vector<double>& values);

// Drives the mechanism so that `target` is met, as a tracked solve towards that one target would
// (the mechanism's own targets stand aside for the call and stay set): the drives and the pose move
// there, or, when the target is out of reach, to the closest pose (report().reachable says which).
// A failure changes nothing.
const SolveReport& drive_to_position(const Model& model, State& state, Workspaces& workspaces, const Target& target);

// Writes the active joints' current values into their drives.
void adopt_active_values_as_drives(const Model& model, State& state);

// The driven coordinate slots, in slot order: the active joints' values, then the other coordinates
// of cylindrical and planar joints (Model::coordinate_slots).
std::vector<int> active_slots(const State& state);
bool has_active_joint(const State& state);  // without allocating: for the per-step path

}  // namespace kj
