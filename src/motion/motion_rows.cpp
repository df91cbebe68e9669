#include "motion_rows.hpp"

#include "../model/error.hpp"
#include "../model/input_checks.hpp"
#include "../solve/evaluation.hpp"
#include "../solve/solver.hpp"
#include "../solve/solver_workspace.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace kj {

namespace {

// Enough for a factorization of these rows at a pose within a solve's last step of this one (the
// error shrinks by the two matrices' relative difference per step); a stale one is replaced.
constexpr int kMaxRefinements = 6;
// Misses (and steps) this small beside the largest goal (or the solution) are roundoff: refining ends.
constexpr double kRoundoffShare = 1e-13;
// A chain this far open is not at a pose whose rates mean anything.
constexpr double kOpenChainFactor = 100.0;

using RowVector = Eigen::Matrix<double, kMaxJointRows, 1>;

// One joint's misses b - J x on its first `Rows` rows (the rest of its block is zero, and so is the
// rest of its miss): the products shrink with the row count, which most joints leave well below six.
template <int Rows>
double joint_misses(const JointRows& rows, const RowVector& goal, const double* rates_a, const double* rates_b, RowVector& miss) {
    miss = goal;
    auto head = miss.head<Rows>();
    if (rates_a) head.noalias() -= rows.block.jac_a.topRows<Rows>() * Eigen::Map<const Vec6>(rates_a);
    if (rates_b) head.noalias() -= rows.block.jac_b.topRows<Rows>() * Eigen::Map<const Vec6>(rates_b);
    return head.cwiseAbs().maxCoeff();
}

// gradient += J^T W miss for one joint's first `Rows` rows.
template <int Rows>
void add_joint_misses_gradient(const JointRows& rows, const RowVector& miss, double* gradient_a, double* gradient_b) {
    const Eigen::Matrix<double, Rows, 1> weighted = rows.weight.head<Rows>().cwiseProduct(miss.head<Rows>());
    if (gradient_a) Eigen::Map<Vec6>(gradient_a).noalias() += rows.block.jac_a.topRows<Rows>().transpose() * weighted;
    if (gradient_b) Eigen::Map<Vec6>(gradient_b).noalias() += rows.block.jac_b.topRows<Rows>().transpose() * weighted;
}

using JointMisses = double (*)(const JointRows&, const RowVector&, const double*, const double*, RowVector&);
using AddJointMissesGradient = void (*)(const JointRows&, const RowVector&, double*, double*);
constexpr JointMisses kJointMisses[kMaxJointRows + 1] = {nullptr,         joint_misses<1>, joint_misses<2>, joint_misses<3>,
                                                         joint_misses<4>, joint_misses<5>, joint_misses<6>};
constexpr AddJointMissesGradient kAddJointMissesGradient[kMaxJointRows + 1] = {nullptr,
                                                                               add_joint_misses_gradient<1>,
                                                                               add_joint_misses_gradient<2>,
                                                                               add_joint_misses_gradient<3>,
                                                                               add_joint_misses_gradient<4>,
                                                                               add_joint_misses_gradient<5>,
                                                                               add_joint_misses_gradient<6>};
static_assert(kMaxJointRows == 6, "one specialisation per row count");

// A moving block's 6 values in `v`, or null for the world or a fixed body (block -1).
template <class Vector>
auto block_data(Vector& v, int block) -> decltype(v.data()) {
    return block < 0 ? nullptr : v.data() + 6 * block;
}

// The misses b - J x of the joints' rows and the couplings' into the workspace; returns the largest
// of a row with weight. (The floating roots' rows, goal 0, miss by x itself: misses_gradient takes it.)
double row_misses(SolverWorkspace& ws, const Eigen::VectorXd& x) {
    double largest = 0.0;
    const Linearization& lin = ws.linearization;
    for (size_t j = 0; j < lin.rows.size(); ++j) {
        const JointRows& rows = lin.rows[j];
        if (rows.block.count == 0) {
            ws.motion_row_miss[j] = ws.motion_row_goal[j];
            continue;
        }
        largest = std::max(largest, kJointMisses[rows.block.count](rows, ws.motion_row_goal[j], block_data(x, ws.joint_block_a[j]),
                                                                   block_data(x, ws.joint_block_b[j]), ws.motion_row_miss[j]));
    }
    for (size_t c = 0; c < lin.coupling_rows.size(); ++c) {
        const CouplingRow& row = lin.coupling_rows[c];
        double miss = ws.motion_coupling_goal[c];
        for (int k = 0; k < row.block_count; ++k) miss -= row.jacobian[k].dot(x.segment<6>(6 * row.block[k]));
        ws.motion_coupling_miss[c] = miss;
        largest = std::max(largest, std::abs(miss));
    }
    return largest;
}

// gradient = J^T W (the misses row_misses left) for the x they were taken at.
void misses_gradient(SolverWorkspace& ws, const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
    gradient.setZero();
    const Linearization& lin = ws.linearization;
    for (size_t j = 0; j < lin.rows.size(); ++j) {
        const JointRows& rows = lin.rows[j];
        if (rows.block.count == 0) continue;
        kAddJointMissesGradient[rows.block.count](rows, ws.motion_row_miss[j], block_data(gradient, ws.joint_block_a[j]),
                                                  block_data(gradient, ws.joint_block_b[j]));
    }
    for (size_t c = 0; c < lin.coupling_rows.size(); ++c) {
        const CouplingRow& row = lin.coupling_rows[c];
        for (int k = 0; k < row.block_count; ++k)
            gradient.segment<6>(6 * row.block[k]).noalias() += row.jacobian[k].transpose() * ws.motion_coupling_miss[c];
    }
    // A floating group's rigid motion is held by one row per coordinate of its first body.
    for (int block : ws.floating_root_blocks) gradient.segment<6>(6 * block) -= x.segment<6>(6 * block);
}

// J^T W b at x = 0, from the joints and couplings whose goal is not zero (velocities: the drives' alone).
void goal_gradient(const SolverWorkspace& ws, Eigen::VectorXd& gradient) {
    gradient.setZero();
    const Linearization& lin = ws.linearization;
    for (size_t j = 0; j < lin.rows.size(); ++j) {
        const JointRows& rows = lin.rows[j];
        if (rows.block.count == 0 || ws.motion_row_goal[j].isZero(0.0)) continue;
        kAddJointMissesGradient[rows.block.count](rows, ws.motion_row_goal[j], block_data(gradient, ws.joint_block_a[j]),
                                                  block_data(gradient, ws.joint_block_b[j]));
    }
    for (size_t c = 0; c < lin.coupling_rows.size(); ++c) {
        const CouplingRow& row = lin.coupling_rows[c];
        if (ws.motion_coupling_goal[c] == 0.0) continue;
        for (int k = 0; k < row.block_count; ++k)
            gradient.segment<6>(6 * row.block[k]).noalias() += row.jacobian[k].transpose() * ws.motion_coupling_goal[c];
    }
}

// The largest structural or coupling row at the evaluated pose, mm.
double open_chain_mm(const Linearization& lin) {
    double open = 0.0;
    for (const JointRows& rows : lin.rows) {
        for (int k = 0; k < rows.structural; ++k) open = std::max(open, std::abs(rows.block.residual(k)));
    }
    for (const CouplingRow& row : lin.coupling_rows) open = std::max(open, std::abs(row.residual));
    return open;
}

// x from zero through the factorization at hand, refined against the rows until they are met to
// roundoff, or until the steps stop changing x (goals the rows cannot meet: their least-squares
// answer); false when neither happens within kMaxRefinements (a factorization of another pose).
bool refine(SolverWorkspace& ws, double goal_size, MotionOutcome& out) {
    Eigen::VectorXd& x = ws.motion_solution;
    x.setZero();
    goal_gradient(ws, ws.motion_gradient);
    for (out.refinements = 0; out.refinements < kMaxRefinements;) {
        ws.linearization.system->solve(ws.motion_gradient, ws.motion_step);
        ++out.refinements;
        if (!ws.motion_step.allFinite()) return false;
        x += ws.motion_step;
        out.residual = row_misses(ws, x);
        if (out.residual <= kRoundoffShare * goal_size) return true;
        if (ws.motion_step.lpNorm<Eigen::Infinity>() <= kRoundoffShare * x.lpNorm<Eigen::Infinity>()) return true;
        misses_gradient(ws, x, ws.motion_gradient);
    }
    return false;
}

}  // namespace

double slot_row_rate(const Model& model, const SolverWorkspace& ws, const Eigen::VectorXd& x, int slot) {
    const int joint = model.coordinate_slots()[slot].joint;
    const JointValueRow& row = ws.linearization.slot_row(slot);
    return row.jac_a.dot(block_rates(x, ws.joint_block_a[joint])) + row.jac_b.dot(block_rates(x, ws.joint_block_b[joint]));
}

size_t active_count(const State& state) {
    const auto& joint_states = state.joint_states();
    return static_cast<size_t>(
        std::count_if(joint_states.begin(), joint_states.end(), [](const JointState& joint_state) { return joint_state.driven; }));
}

void check_active_values(const State& state, const double* values, size_t count, const char* what) {
    const size_t active = active_count(state);
    if (count != active) {
        throw Error(ErrorCode::InvalidArgument, std::string(what) + ": " + std::to_string(count) + " given, but the mechanism has " +
                                                    std::to_string(active) + " active coordinates (kj_mechanism_active_joint_count)");
    }
    for (size_t k = 0; k < count; ++k) {
        if (!std::isfinite(values[k]) || std::abs(values[k]) > kMaxMagnitude)
            throw Error(ErrorCode::InvalidArgument,
                        std::string(what) + "[" + std::to_string(k) + "] = " + std::to_string(values[k]) + " is not finite within +-1e9");
    }
}

void set_slot_goals(const Model& model, const State& state, SolverWorkspace& ws, const double* values) {
    // The active slots are the driven ones in slot order: the k-th takes values[k].
    const auto& joint_states = state.joint_states();
    for (size_t s = 0, k = 0; s < joint_states.size(); ++s)
        ws.motion_slot_goal[s] = joint_states[s].driven ? values[k++] / caller_unit(model.coordinate_slots()[s].quantity) : 0.0;
}

int count_limited(const Model& model, const State& state, const std::vector<double>& slot_goal) {
    int limited = 0;
    const auto& joint_states = state.joint_states();
    for (size_t s = 0; s < joint_states.size(); ++s) {
        const JointState& joint_state = joint_states[s];
        const CoordinateSlot& slot = model.coordinate_slots()[s];
        const bool held = joint_state.driven && (joint_state.drive_clamped || joint_state.limit_active);
        if (!held || !slot.use_limits || slot_goal[s] == 0.0) continue;
        const double at = joint_state.limit_active ? joint_state.limit_bound : joint_state.drive_target;
        const bool at_upper = std::abs(at - slot.upper) <= std::abs(at - slot.lower);
        if ((at_upper && slot_goal[s] > 0.0) || (!at_upper && slot_goal[s] < 0.0)) ++limited;
    }
    return limited;
}

SolverWorkspace& prepare_motion(const Model& model, State& state, Workspaces& workspaces) {
    if (state.report().termination == Termination::NoSolve)
        throw Error(ErrorCode::InvalidState,
                    "no solve has run yet: velocities and accelerations are of a solved pose (kj_mechanism_solve first)");
    SolverWorkspace& ws = workspaces.forward(model, state);
    if (ws.moving_bodies.empty()) return ws;
    Linearization& lin = ws.linearization;
    const bool rows_at_hand = lin.rows_epoch == state.epoch() && lin.rows_phase == Phase::Tracking;
    if (!rows_at_hand) evaluate_rows(model, state, ws, Phase::Tracking);
    const double open = open_chain_mm(lin);
    if (open > kOpenChainFactor * ws.tolerance(model.settings())) {
        throw Error(ErrorCode::InvalidState, "the chain is open at this pose (a row misses by " + std::to_string(open) +
                                                 " mm): velocities are of a closed pose (solve first)");
    }
    ws.motion_row_goal.resize(lin.rows.size());  // once per topology
    ws.motion_row_miss.resize(lin.rows.size());
    ws.motion_coupling_goal.resize(lin.coupling_rows.size());
    ws.motion_coupling_miss.resize(lin.coupling_rows.size());
    ws.motion_slot_goal.resize(model.coordinate_slots().size());
    ws.motion_slot_product.resize(model.coordinate_slots().size());
    ws.motion_solution.resize(6 * static_cast<Eigen::Index>(ws.moving_bodies.size()));
    ws.motion_gradient.resizeLike(ws.motion_solution);
    ws.motion_step.resizeLike(ws.motion_solution);
    return ws;
}

void solve_row_goals(const Model& model, State& state, Workspaces& workspaces, SolverWorkspace& ws, MotionOutcome& out) {
    Linearization& lin = ws.linearization;
    // A factorization of these rows (the same rows, from the solve that left this pose or from a
    // read-out of it) serves as it is; the refinement makes the answer the rows' own.
    const bool usable = lin.factored && lin.phase == Phase::Tracking && lin.rows_version == rows_version(model, state);
    double goal_size = 0.0;
    for (const auto& goal : ws.motion_row_goal) goal_size = std::max(goal_size, goal.lpNorm<Eigen::Infinity>());
    for (double goal : ws.motion_coupling_goal) goal_size = std::max(goal_size, std::abs(goal));
    if (!usable || !refine(ws, goal_size, out)) {
        out.factorized = !lin.factorization_is_current(state) || lin.phase != Phase::Tracking;
        current_linearization(model, state, workspaces);
        refine(ws, goal_size, out);
    }
    out.met = out.residual <= kMotionMetShare * goal_size;
    if (!out.met) {
        // The chain cannot meet these goals (drives that conflict, a joint held at its limit): the
        // joints and the held limits hold, and the drives give.
        current_linearization(model, state, workspaces, nullptr, Phase::CompliantRates);
        out.factorized = true;
        refine(ws, goal_size, out);
    }
}

}  // namespace kj
