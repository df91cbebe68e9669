// The solver's caches for one mechanism, kept beside the model rather than in it: a forward and an
// inverse workspace, each rebuilt when the mechanism's topology changes. Inverse solves run in a
// workspace of their own, so a pure inverse query leaves the forward solver's factorization, and so
// every later forward solve, exactly as it was.
#pragma once

#include "../model/joint_values.hpp"

#include <memory>

namespace kj {

class SolverWorkspace;

class Workspaces {
public:
    Workspaces();
    ~Workspaces();
    Workspaces(const Workspaces&) = delete;
    Workspaces& operator=(const Workspaces&) = delete;

    SolverWorkspace& forward(const Model& model, State& state);
    SolverWorkspace& inverse(const Model& model, State& state);

private:
    std::unique_ptr<SolverWorkspace> forward_;
    std::unique_ptr<SolverWorkspace> inverse_;
};

}  // namespace kj
