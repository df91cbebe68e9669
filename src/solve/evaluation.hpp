// Evaluating every joint's rows at the current pose, and forming the normal equations from them.
#pragma once

#include "solver_workspace.hpp"

namespace kj {

struct ResidualNorms {
    double cost = 0.0;        // weighted sum of squares
    double structural = 0.0;  // largest structural or limit row, mm
    double drive = 0.0;       // largest drive row, mm
    double target = 0.0;      // largest distance of a target point (or orientation row), mm
    // The structural and drive maxima apart by unit, for reports (which convert): per joint, its
    // positional rows together (the square of the distance its anchors miss by, mm^2) and its axis rows
    // together (the square of L times the sine of its misalignment); limit and drive rows in mm, an
    // angle's as L times the angle.
    double structural_position_sq = 0.0;
    double structural_misalignment_sq = 0.0;
    double limit_position = 0.0;
    double limit_angle = 0.0;
    double drive_position = 0.0;
    double drive_angle = 0.0;
    int worst_joint = -1;
};

// Fills ws.linearization.rows for every joint (and ws.linearization.target_rows for every target when included).
ResidualNorms evaluate_rows(const Model& model, const State& state, SolverWorkspace& ws, Phase phase);

// J^T W times the change of the last evaluation's drive rows when their targets move from
// ws.step_target (where they were evaluated) to `targets` (per slot): no other row depends on them.
void assemble_drive_change_gradient(SolverWorkspace& ws, const std::vector<double>& targets);

// v^T (J^T W J) v from the normal matrix last assembled: the squared weighted change of the rows
// along the motion v (6 per moving body, as the increment).
double normal_quadratic_form(const SolverWorkspace& ws, const Eigen::VectorXd& v);

// J^T W J into ws.diagonal / ws.off_diagonal, and J^T W r into ws.gradient.
void assemble_normal_equations(const Model& model, const State& state, SolverWorkspace& ws);
void assemble_gradient(const Model& model, const State& state, SolverWorkspace& ws);

}  // namespace kj
