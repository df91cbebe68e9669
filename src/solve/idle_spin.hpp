// Idle spins: a body that turns about the line through its joint anchors without moving any row (a
// rod between two spherical joints). Validation names them; the singularity measure leaves them out.
#pragma once

#include "../model/model.hpp"
#include "solver_workspace.hpp"

#include <vector>

namespace kj {

// Whether `body`, joined by `joints`, spins idly at the evaluated rows; its spin (the twist of a unit
// turn about that line, columns [mm, L rad]) into `spin`.
bool idle_spin(const Model& model, const SolverWorkspace& ws, int body, const std::vector<int>& joints, Eigen::Matrix<double, 6, 1>& spin);

}  // namespace kj
