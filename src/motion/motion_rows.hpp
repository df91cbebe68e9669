// The solve that velocities and accelerations share: the bodies' rates x (6 per moving body: the
// origin's in mm per second, L times the angular one) with J x = b, J the constraint rows' Jacobian at
// the state's pose and b a goal per row (ws.motion_row_goal, ws.motion_coupling_goal; the floating
// groups' held roots have goal 0), solved through the normal matrix the position solve factorized and
// refined against the rows of this very pose (docs/motion.md).
#pragma once

#include "../model/model.hpp"
#include "../model/state.hpp"
#include "../solve/workspaces.hpp"

#include <vector>

namespace kj {

// The share of the largest goal a row may miss by and the goals still count as met.
constexpr double kMotionMetShare = 1e-9;

struct MotionOutcome {
    bool met = false;         // every row's goal met (and, for drives, no held limit passed)
    int limited_count = 0;    // active coordinates held at a limit and asked to move past it
    int refinements = 0;      // refinement steps taken
    bool factorized = false;  // no factorization of these rows was at hand: this call made one
    double residual = 0.0;    // the largest miss of a row's goal (mm/s or mm/s^2; angular rows L times rad)
};

using Vec6 = Eigen::Matrix<double, 6, 1>;

// A moving block's 6 rates of x, zero for the world or a fixed body (block -1).
inline Vec6 block_rates(const Eigen::VectorXd& x, int block) { return block < 0 ? Vec6(Vec6::Zero()) : Vec6(x.segment<6>(6 * block)); }

// A drivable slot's row's rate J_slot x (mm per second, or per second squared; row scale times the
// coordinate's), at the evaluated rows.
double slot_row_rate(const Model& model, const SolverWorkspace& ws, const Eigen::VectorXd& x, int slot);

// Refuses a pose without a solve or with an open chain and sizes the scratch; the forward workspace,
// with this pose's tracking rows evaluated.
SolverWorkspace& prepare_motion(const Model& model, State& state, Workspaces& workspaces);

// ws.motion_solution for the goals in the workspace. Where the rows cannot all be met (conflicting
// drives, a held limit), the joints, couplings and held limits hold and the drive rows give.
void solve_row_goals(const Model& model, State& state, Workspaces& workspaces, SolverWorkspace& ws, MotionOutcome& out);

// The active slots asked to move past the limit they are held at (a drive clamped to a bound, or an
// active joint held at one in inverse mode), for per-slot goals (rates or accelerations).
int count_limited(const Model& model, const State& state, const std::vector<double>& slot_goal);

// How many coordinates are active (driven), the count a caller's rates must have.
size_t active_count(const State& state);

// Refuses per-active-coordinate values (`what`: "drive_rates") of the wrong count or not finite.
void check_active_values(const State& state, const double* values, size_t count, const char* what);

// The active coordinates' values (caller units, active order) per slot in core units into
// ws.motion_slot_goal, zero for the other slots.
void set_slot_goals(const Model& model, const State& state, SolverWorkspace& ws, const double* values);

}  // namespace kj
