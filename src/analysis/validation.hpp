// Structural analysis of a mechanism, callable before any solve.
#pragma once

#include "../model/joint_values.hpp"
#include "../solve/workspaces.hpp"

#include <Eigen/SparseCore>

#include <string>
#include <vector>

namespace kj {

enum class MessageCode : int {
    IdleSpin = 1,  // a body spins freely about the line through its anchors
    UniversalNotPerpendicular = 2,
    UnconnectedBody = 3,  // no joint reaches the body
    MultipleStaticBases = 4,
    // 5 and 6 (a joint to itself, degenerate geometry) are refused when the joint is added.
    UndrivenFreedom = 7,
    ConflictingDrives = 8,
    RedundantConstraints = 9,
    NotAssembled = 10,     // the current pose does not satisfy the joints
    FloatingGroup = 11,    // bodies joined to each other but not to the world or a fixed body
    OutsideLimits = 12,    // a limited joint's value at the current pose lies outside its limits
    NearSingularity = 13,  // the constraint singularity's measure is below kNearSingularity
};

// The constraint singularity's measure (scaled units) below which validation warns: a thousandth of
// what well-conditioned mechanisms read (the reference four-bar 0.63 to 0.72 over a turn).
constexpr double kNearSingularity = 1e-3;
constexpr const char* kNearSingularityText = "1e-3";

enum class Severity : int { Info = 0, Warning = 1, Error = 2 };

struct ValidationMessage {
    MessageCode code;
    Severity severity;
    int body = -1;   // -1: none
    int joint = -1;  // -1: none
    std::string text;
};

struct ValidationReport {
    int body_count = 0;
    int moving_body_count = 0;
    int joint_count = 0;
    int drive_count = 0;
    int loop_count = 0;
    int grubler_dof = 0;
    int mobility = 0;               // 6 x moving bodies - rank of the structural Jacobian
    int redundant_constraints = 0;  // structural rows - that rank
    int undriven_dof = 0;           // freedom the drives leave: 6 x moving - rank of structure and drives
    int structural_rows = 0;
    int error_count = 0;
    int warning_count = 0;
    std::vector<ValidationMessage> messages;
};

ValidationReport validate(const Model& model, State& state, Workspaces& workspaces);

// Numerical rank of a sparse matrix given by triplets (dense QR when small, a sparse QR when large).
int numerical_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries);
// The two paths numerical_rank chooses between by size, apart for the tests that compare them.
int dense_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries);
int sparse_rank(int rows, int cols, const std::vector<Eigen::Triplet<double>>& entries);

}  // namespace kj
