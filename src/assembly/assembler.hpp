// Assembly: closing every loop from a pose that may be far from closed, on the branch the joint
// limits allow. Used once (after an import, or before the first solve), never per step.
#pragma once

#include "../model/joint_values.hpp"
#include "../solve/workspaces.hpp"

namespace kj {

struct AssemblySettings {
    int max_starts = 256;             // starting points tried per group before it is declared open
    int max_iterations = 200;         // bounded Levenberg-Marquardt iterations per start
    int max_group_coordinates = 600;  // larger groups are left to the finishing solve (dense tree Jacobian)
    // Dense multiply-adds one call may spend on the search (0.8 s here), shared out evenly among
    // the groups still to search, so that no group the starts cannot close takes another's share.
    double work_budget = 5e9;
};

struct AssemblyReport {
    bool closed = false;             // every group closed within its limits, and the solve that followed converged
    int group_count = 0;             // independent groups of moving bodies (legs of a walker, fingers of a hand)
    int open_group_count = 0;        // groups no start closed: left where they were
    int unsearched_group_count = 0;  // groups too large for the search: left to the finishing solve
    int starts = 0;                  // starting points tried, over all groups
    int iterations = 0;              // Levenberg-Marquardt iterations, over all starts
    double work = 0.0;               // dense multiply-adds spent, at most the budget and one iteration more
    double residual_mm = 0.0;        // largest loop-equation error once done (groups left open included)
};

// Finds, for each group of bodies coupled by loops, joint values of a spanning tree that close its
// loops within the limits: bounded Levenberg-Marquardt from the current values, then from a
// deterministic sequence of starts spread over the limits. Closed groups are moved there, open ones
// left as they were; then a solve finishes the pose (and closes, if it can, the groups too large to
// search). Drives are held at their targets.
AssemblyReport assemble(const Model& model, State& state, Workspaces& workspaces, const AssemblySettings& settings = {});

}  // namespace kj
