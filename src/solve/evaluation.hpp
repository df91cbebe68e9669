// Evaluating every joint's rows at the current pose, and forming the normal equations from them.
#pragma once

#include "solver_workspace.hpp"

namespace kj {

struct ResidualNorms {
    double cost = 0.0;        // weighted sum of squares
    double structural = 0.0;  // largest structural or limit row, mm
    double drive = 0.0;       // largest drive row, mm
    double target = 0.0;      // largest distance of a target point (or orientation row), mm
    // The structural and drive maxima apart by unit, for reports (which convert to degrees): rows in
    // mm, a joint's axis rows together as the square of L times the sine of its misalignment, and
    // passive limit and drive rows on angles as L times the angle.
    double structural_position = 0.0;
    double structural_misalignment_sq = 0.0;
    double limit_angle = 0.0;
    double drive_position = 0.0;
    double drive_angle = 0.0;
    int worst_joint = -1;
};

// Fills ws.rows for every joint (and ws.target_rows for every target when included).
ResidualNorms evaluate_rows(const Mechanism& m, SolverWorkspace& ws, Phase phase);

// J^T W J into ws.diagonal / ws.off_diagonal, and J^T W r into ws.gradient.
void assemble_normal_equations(const Mechanism& m, SolverWorkspace& ws);
void assemble_gradient(const Mechanism& m, SolverWorkspace& ws);

}  // namespace kj
