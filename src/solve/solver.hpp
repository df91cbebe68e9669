// One solve: move every passive body so that all joints hold and the drives are met.
#pragma once

#include "../model/joint_values.hpp"
#include "linearization.hpp"
#include "workspaces.hpp"

namespace kj {

// Runs the solve and stores its report in the mechanism. Deterministic: depends only on the
// mechanism's model and State (a restored State solves bit for bit as it did when it was saved).
// With targets set (tracking), the targets first move the drives (inverse mode).
const SolveReport& solve(const Model& model, State& state, Workspaces& workspaces);
// The forward solve alone: drives in, poses out.
const SolveReport& solve_forward(const Model& model, State& state, Workspaces& workspaces);

// The forward linearization of the state as it is now (the tracking rows at the drive targets,
// factorized at the damping floor), for read-outs: the one at hand when it is current, otherwise
// made here. `made` says which. Needs at least one moving body (throws InvalidState otherwise).
// Another forward `phase` gives its rows and weights instead (the tracking rows' by default).
const Linearization& current_linearization(const Model& model, State& state, Workspaces& workspaces, bool* made = nullptr,
                                           Phase phase = Phase::Tracking);

}  // namespace kj
