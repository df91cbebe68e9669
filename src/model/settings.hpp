// Solver settings and the report of one solve (after Ceres' Options and Summary).
#pragma once

#include <cstdint>

#include "../math/units.hpp"

namespace kj {

// The linear solver behind every Newton step; the values are kj.h's KJ_LINEAR_BACKEND_*.
enum class LinearBackend : int { BlockCholesky = 0, Cholmod = 1, Dense = 2 };
constexpr int kLinearBackendCount = 3;

struct SolverSettings {
    int max_iterations = 50;          // per phase of one sub-step
    double damping = 1e-16;           // smallest Levenberg-Marquardt damping, in scaled units
    double tolerance_mm = 1e-10;      // largest row error, every row measured in mm
    double length_scale_mm = 0.0;     // converts angles to mm; 0 = the mechanism's size
    double max_drive_step_deg = 5.0;  // largest revolute drive change per sub-step
    double max_drive_step_mm = 0.0;   // largest prismatic drive change per sub-step; 0 = 5 % of the length scale
    int max_substeps = 1000;
    LinearBackend linear_backend = LinearBackend::BlockCholesky;

    double max_drive_step_rad() const { return max_drive_step_deg / kDegPerRad; }
};

// The smallest row error doubles resolve on a mechanism of this length scale: 64 machine epsilons.
inline double resolution_mm(double length_scale) { return 64.0 * 2.220446049250313e-16 * length_scale; }
// The tolerance solves close to: the setting, but never below the resolution.
inline double solve_tolerance_mm(const SolverSettings& s, double length_scale) {
    return s.tolerance_mm > resolution_mm(length_scale) ? s.tolerance_mm : resolution_mm(length_scale);
}

enum class Termination : int {
    Converged = 0,
    Unreachable = 1,  // drives cannot all be met: closest achievable pose, chain intact
    Singular = 2,     // at a toggle position: closest pose held, the passive Jacobian lost rank
    Failed = 3,       // the chain could not be closed: held at the last valid pose
    NoSolve = 4,      // no solve has run yet
    BudgetSpent = 5,  // the iteration or sub-step budget ran out while the solve was still closing in
};
constexpr Termination kLastTermination = Termination::BudgetSpent;

// The singularity measure of a solve that made no factorization of its own (it started closed):
// no number that could look healthy.
constexpr double kSingularityNotMeasured = -1.0;

struct SolveReport {
    bool converged = false;
    Termination termination = Termination::NoSolve;
    int iterations = 0;
    int factorizations = 0;
    int substeps = 0;           // sub-steps that closed (the ones the solve took)
    int rejected_substeps = 0;  // sub-steps redone smaller because Newton left its contraction region
    int active_limit_count = 0;
    int clamped_drive_count = 0;
    int worst_joint = -1;
    double residual_mm = 0.0;
    double structural_residual_mm = 0.0;
    double drive_residual_mm = 0.0;
    double solve_time_ms = 0.0;
    double singularity_measure = kSingularityNotMeasured;  // ~1 well conditioned, -> 0 at a toggle position
    // Inverse mode (targets): every target met with no active joint at a limit; without targets, = converged.
    bool reachable = false;
    int target_count = 0;
    double target_distance_mm = 0.0;  // largest remaining target error
    // The residuals apart by unit: joint constraints in position and orientation, drives in length
    // (prismatic) and angle (revolute).
    double structural_position_mm = 0.0;
    double structural_angle_deg = 0.0;
    double drive_position_mm = 0.0;
    double drive_angle_deg = 0.0;
    // The constraint singularity's measure (solve/constraint_singularity.hpp) at this solve's own
    // tracking factorization; kSingularityNotMeasured where there is none. Estimated when the report
    // is read (solve_report_singularity): NaN until then, while the state is still at `solved_epoch`.
    double constraint_singularity = kSingularityNotMeasured;
    std::uint64_t solved_epoch = 0;
};

}  // namespace kj
