// Velocities from drive rates: every body's twist and every drivable coordinate's rate at the
// state's pose, from the constraint rows' Jacobian (docs/motion.md). The rows' Jacobian J maps the
// bodies' twists v (6 per moving body: origin velocity in mm/s, L times the angular velocity) to
// the rows' rates; the velocities are the v with J v = b, where b holds the drive rows' rates and
// zero for every joint, coupling and held limit, solved through the normal matrix the solver
// factorizes, refined against the rows of this very pose.
#pragma once

#include "../model/model.hpp"
#include "../model/state.hpp"
#include "../solve/workspaces.hpp"

#include <cstddef>

namespace kj {

struct VelocityOutcome {
    bool met = false;         // every rate met, with every joint, coupling and held limit
    int limited_count = 0;    // active coordinates held at a limit and asked to move past it
    int refinements = 0;      // refinement steps taken
    bool factorized = false;  // no factorization of these rows was at hand: this call made one
    double residual = 0.0;    // the largest miss of a row's rate, mm/s (angular rows: L times rad/s)
};

// `rates`: one per active slot, in active_slots order, in the drives' caller units (deg/s or mm/s);
// `count` must be their number. Refused (InvalidState) before any solve, or where the chain is open at the pose.
// Writes state.velocities() and nothing else of the state.
VelocityOutcome solve_velocities(const Model& model, State& state, Workspaces& workspaces, const double* rates, size_t count);

}  // namespace kj
