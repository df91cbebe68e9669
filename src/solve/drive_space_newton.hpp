// Inverse mode's last resort for targets the proximal rounds stop short of:
// Gauss-Newton on the active joints' values alone, each trial closed exactly by
// a forward corrector.
#pragma once

#include "phase_solver.hpp"

namespace kj {

// From a closed pose, moves the active joints so that the targets are met,
// keeping the chain closed at every accepted trial. Ends where the distance
// stops shrinking. The pose only changes when the distance went down. Returns
// the rows measured with `measure` at the final pose.
PhaseResult drive_space_newton(const Model& model, State& state, SolverWorkspace& ws, PhaseSolver& phase, Phase measure);

}  // namespace kj
