// One solve: move every passive body so that all joints hold and the drives are met.
#pragma once

#include "mechanism.hpp"

namespace kj {

// Runs the solve and stores its report in the mechanism. Deterministic: depends only on the
// mechanism's state and call history.
const SolveReport& solve(Mechanism& mechanism);

}  // namespace kj
