#include "workspaces.hpp"

#include "solver_workspace.hpp"

namespace kj {

namespace {

bool stale(const std::unique_ptr<SolverWorkspace>& slot, const Mechanism& m) {
    return !slot || slot->topology_version() != m.topology_version();
}

}  // namespace

Workspaces::Workspaces() = default;
Workspaces::~Workspaces() = default;

SolverWorkspace& Workspaces::forward(Mechanism& m) {
    if (stale(forward_, m)) {
        forward_ = std::make_unique<SolverWorkspace>(m);
        forward_->predictor.reset(m);  // the history of another topology cannot be extrapolated
    }
    return *forward_;
}

SolverWorkspace& Workspaces::inverse(Mechanism& m) {
    if (stale(inverse_, m)) inverse_ = std::make_unique<SolverWorkspace>(m);
    return *inverse_;
}

}  // namespace kj
