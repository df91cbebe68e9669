#include "workspaces.hpp"

#include "solver_workspace.hpp"

namespace kj {

namespace {

SolverWorkspace& current(std::unique_ptr<SolverWorkspace>& slot, Mechanism& m) {
    if (!slot || slot->topology_version() != m.topology_version()) slot = std::make_unique<SolverWorkspace>(m);
    return *slot;
}

}  // namespace

Workspaces::Workspaces() = default;
Workspaces::~Workspaces() = default;

SolverWorkspace& Workspaces::forward(Mechanism& m) { return current(forward_, m); }
SolverWorkspace& Workspaces::inverse(Mechanism& m) { return current(inverse_, m); }

}  // namespace kj
