// One solve: move every passive body so that all joints hold and the drives are met.
#pragma once

#include "../model/mechanism.hpp"
#include "workspaces.hpp"

namespace kj {

// Runs the solve and stores its report in the mechanism. Deterministic: depends only on the
// mechanism's state and call history.
// With targets set (tracking), the targets first move the drives (inverse mode).
const SolveReport& solve(Mechanism& mechanism, Workspaces& workspaces);
// The forward solve alone: drives in, poses out.
const SolveReport& solve_forward(Mechanism& mechanism, Workspaces& workspaces);

}  // namespace kj
