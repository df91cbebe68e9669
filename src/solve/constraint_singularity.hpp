// The constraint (forward) singularity's measure (docs/motion.md, "Singularities"): where the drives
// no longer determine the passive coordinates. It is the smallest singular value of the tracking
// rows' Jacobian (joints, couplings, held limits and drives, every row in mm over columns
// [mm, L rad]: dimensionless, the same for a mechanism scaled up or down), the idle spins left out,
// found by inverse iteration with the factorization the solve made of those rows.
#pragma once

#include "../model/model.hpp"
#include "../model/state.hpp"
#include "workspaces.hpp"

namespace kj {

class SolverWorkspace;

// Inverse iterations a solve spends on its measure (one back-substitution: the estimate reads high
// far from a singularity, never low; docs/motion.md gives its error), and those a query spends.
constexpr int kSolveSingularityIterations = 1;
constexpr int kQuerySingularityIterations = 40;

// The estimate after `iterations` inverse iterations with the factorization at hand (the tracking
// rows', at this pose or at one within the solve's last step of it): the square root of the last
// iterate's Rayleigh quotient, less the factorization's damping; its direction (unit) in
// ws.singular_direction; -1 where there is none (no moving body, another phase's factorization).
// Allocates nothing once the workspace exists.
double estimate_constraint_singularity(const Model& model, SolverWorkspace& ws, int iterations);

// The last solve's report with its constraint measure estimated (once; it costs a back-substitution,
// so a solve leaves it NaN for whoever reads the report): from the forward workspace's factorization
// while the state is still the one that solve left, else kSingularityNotMeasured.
const SolveReport& solve_report_singularity(const Model& model, State& state, Workspaces& workspaces);

}  // namespace kj
