// Everything one topology needs to solve without allocating: the block pattern, the factorization,
// row buffers and saved poses. Rebuilt only when bodies or joints are added.
#pragma once

#include "checkpoint.hpp"
#include "driven_chains.hpp"
#include "linearization.hpp"
#include "motion_predictor.hpp"
#include "phases.hpp"

#include <algorithm>
#include <memory>
#include <vector>

namespace kj {

class SolverWorkspace {
public:
    explicit SolverWorkspace(const Model& model, State& state);

    unsigned topology_version() const { return topology_version_; }

    // Per topology.
    double length_scale = 1.0;
    // The settings' tolerance, but never below what doubles resolve on a mechanism this size.
    double tolerance(const SolverSettings& s) const { return solve_tolerance_mm(s, length_scale); }
    double resolution_mm = 0.0;                                      // kj::resolution_mm(length_scale)
    std::vector<int> moving_index;                                   // per body: its block, or -1 for a fixed body
    std::vector<int> moving_bodies;                                  // per block: the body
    std::vector<int> joint_block_a, joint_block_b, joint_off_block;  // -1 where absent
    std::vector<char> joint_off_transposed;                          // the off-diagonal block is stored (B, A)
    // Per group of moving bodies that no joint ties to the world or a fixed body: its first body's
    // block. Moving such a group rigidly changes no row, so the normal matrix is singular along six
    // directions per group, where roundoff in the gradient becomes motion; holding the first body
    // (docs/solver-design.md, "Floating groups") picks one of the equal solutions.
    std::vector<int> floating_root_blocks;
    // Bodies that may spin idly (every joint of theirs a spherical or distance joint, two or more),
    // with their joints: the singularity measure leaves their spins out (src/analysis/singularity.hpp).
    std::vector<int> spin_candidates;
    std::vector<std::vector<int>> spin_candidate_joints;
    BlockPattern pattern;
    DrivenChains driven_chains;

    // Per step, preallocated.
    Linearization linearization;
    bool targets_evaluated = false;  // the last evaluation included target rows
    // This solve stopped a phase at the settings' max_iterations while it was still closing in, or
    // took fewer sub-steps than its drive change asked for (max_substeps): set by the phases.
    bool budget_spent = false;
    size_t active_target_count(const State& state) const { return targets_evaluated ? state.targets().size() : 0; }
    std::vector<double> step_target;  // per slot: the drive target of the current sub-step
    std::vector<Mat6> diagonal, off_diagonal;
    Eigen::VectorXd gradient, increment;
    // The undo points of a solve: a Newton trial, a forward sub-step, a pass kept only if it improves
    // on where it began, and the solve's start (the last closed pose of a tracked step, an inverse
    // solve's start; a forward solve's start values, from which its sub-steps interpolate).
    Checkpoint trial, substep_start, pass_start, solve_start;
    std::vector<char> held_limits;  // per slot: limits held before a release attempt
    // Inverse mode's drive-space Newton: sized on first use, then reused.
    std::vector<int> active_joint_list;
    Eigen::MatrixXd drive_rates, drive_normal;
    Eigen::VectorXd target_error, drive_step, base_increment;

    // Velocity and acceleration solves (src/motion/motion_rows.hpp): sized on first use, then reused.
    std::vector<Eigen::Matrix<double, kMaxJointRows, 1>> motion_row_goal;  // per joint: its rows' rates (or their derivatives)
    std::vector<Eigen::Matrix<double, kMaxJointRows, 1>> motion_row_miss;  // per joint: its rows' misses
    std::vector<double> motion_coupling_goal;                              // per coupling: its row's
    std::vector<double> motion_coupling_miss;                              // per coupling: its row's miss
    std::vector<double> motion_slot_goal;                                  // per slot: its drive's rate (or acceleration)
    std::vector<double> motion_slot_product;                               // per drivable slot: its row's velocity product
    std::vector<double> motion_jacobian;                                   // a point's drive Jacobian, 3 x the active coordinates
    Eigen::VectorXd motion_solution, motion_gradient, motion_step;         // per moving body: [linear, L angular] rates
    // The singularity measure's (src/analysis/singularity.hpp): the idle spins at the pose (block,
    // unit spin) and the direction of the smallest singular value.
    Eigen::MatrixXd idle_spins;  // a column per spin candidate, the first idle_spin_count in use: unit, orthogonal
    int idle_spin_count = 0;
    Eigen::VectorXd singular_direction, singular_step;

    double lambda = 0.0;        // the phases' damping now (the factorization keeps the one it was made with)
    MotionPredictor predictor;  // forward solves only (Workspaces::forward sizes its history)

private:
    unsigned topology_version_;
};

}  // namespace kj
