#include "workspaces.hpp"

#include "solver_workspace.hpp"

namespace kj {

namespace {

bool stale(const std::unique_ptr<SolverWorkspace>& slot, const Model& model) {
    return !slot || slot->topology_version() != model.topology_version();
}

}  // namespace

Workspaces::Workspaces() = default;
Workspaces::~Workspaces() = default;

SolverWorkspace& Workspaces::forward(const Model& model, State& state) {
    if (stale(forward_, model)) {
        forward_ = std::make_unique<SolverWorkspace>(model, state);
        forward_->predictor.reset(model, state);  // the history of another topology cannot be extrapolated
    }
    return *forward_;
}

SolverWorkspace& Workspaces::inverse(const Model& model, State& state) {
    if (stale(inverse_, model)) inverse_ = std::make_unique<SolverWorkspace>(model, state);
    return *inverse_;
}

}  // namespace kj
