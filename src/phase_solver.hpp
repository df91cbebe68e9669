// One phase of a solve: damped Gauss-Newton on the rows weighted by RowWeights, reusing one
// factorization across iterations and steps (chord / modified Newton) while it keeps contracting.
#pragma once

#include "evaluation.hpp"

#include <vector>

namespace kj {

struct PhaseResult {
    bool structure_met = false;
    bool drives_met = false;
    bool targets_met = false;
    ResidualNorms norms;
};

class PhaseSolver {
public:
    PhaseSolver(Mechanism& m, SolverWorkspace& ws, SolveReport& report);

    PhaseResult run(const RowWeights& weights, int iteration_limit = 0);  // 0: the settings' max_iterations

    void save(std::vector<Pose>& poses, std::vector<double>& values) const;
    void restore(const std::vector<Pose>& poses, const std::vector<double>& values);
    double tolerance() const { return tolerance_; }

private:
    bool met(const ResidualNorms& norms, const RowWeights& weights) const;
    bool factorize(const RowWeights& weights);
    void apply_increment();
    void restore_structure();
    void commit_values();

    Mechanism& m_;
    SolverWorkspace& ws_;
    SolveReport& report_;
    double tolerance_;
};

// Limits as an active set: joints past a limit get held there.
bool within_limits(const Joint& joint, double value, double slack);
// Holds every joint past a limit (passive ones; active ones too in inverse mode); true if any.
bool activate_violated_limits(Mechanism& m, double slack, bool include_driven);
bool any_limit_active(const Mechanism& m);
// Hold the limits recorded in `active`, or release them all with nullptr.
void set_limits_active(Mechanism& m, const std::vector<char>* active);

// The tracking phase's weights: drives as stiff as the chain. Its factorization gives the
// singularity measure.
constexpr RowWeights kTrackingWeights{.drive = 1.0};

}  // namespace kj
