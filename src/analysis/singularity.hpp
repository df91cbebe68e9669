// Singularities named and measured for a query (docs/motion.md, "Singularities"): the joints and
// bodies along the constraint singularity's direction (its measure: solve/constraint_singularity.hpp),
// and the inverse (serial) singularity of a point: the drives losing control of it (or of a body's
// pose), measured by the k-th singular value, k = min(rows, drives), of its drive Jacobian in scaled
// units (mm/s per mm/s of a slide, per L rad/s of a turn; angular rows L rad/s): dimensionless.
#pragma once

#include "../model/model.hpp"
#include "../model/state.hpp"
#include "../solve/constraint_singularity.hpp"
#include "../solve/workspaces.hpp"

#include <vector>

namespace kj {

struct Participant {
    int index = -1;      // a joint (or body)
    double share = 0.0;  // its motion along the direction, over the largest
};

// The joints and the moving bodies that move along ws.singular_direction by at least `share` of the
// largest, largest first.
void constraint_participants(const Model& model, const SolverWorkspace& ws, double share, std::vector<Participant>& joints,
                             std::vector<Participant>& bodies);

struct InverseSingularity {
    double measure = -1.0;            // -1: no active coordinate
    std::vector<Participant> drives;  // active coordinates (their index in active order) along the lost direction
};

// The inverse measure of a point of `body` (or, with_orientation, of its pose) at the state's pose,
// from its drive Jacobian (velocity.hpp); the active coordinates taking part, with `share`.
InverseSingularity inverse_singularity(const Model& model, State& state, Workspaces& workspaces, int body, const Vec3& local_point,
                                       bool with_orientation, double share);

struct SingularityQuery {
    bool factorized = false;           // this call made the factorization it measured
    double constraint_measure = -1.0;  // -1: nothing moves
    std::vector<Participant> constraint_joints, constraint_bodies;
    InverseSingularity inverse;
};

// Both measures at the state's pose, the constraint one to convergence with a factorization of this
// very pose, and what takes part in each (a share of at least kParticipantShare of the largest).
// Refused (InvalidState) before any solve or where the chain is open at the pose.
constexpr double kParticipantShare = 0.1;
SingularityQuery query_singularity(const Model& model, State& state, Workspaces& workspaces, int body, const Vec3& local_point,
                                   bool with_orientation);

}  // namespace kj
