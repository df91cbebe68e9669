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
#include "motion_rows.hpp"

#include <cstddef>

namespace kj {

// `rates`: one per active slot, in active_slots order, in the drives' caller units (deg/s or mm/s);
// `count` must be their number. Refused (InvalidState) before any solve, or where the chain is open at the pose.
// Writes state.velocities() (making state.accelerations() stale) and nothing else of the state.
MotionOutcome solve_velocities(const Model& model, State& state, Workspaces& workspaces, const double* rates, size_t count);

// The drive Jacobian of a body at the state's pose: per active slot (a column, active_slots order),
// the body's twist for a unit rate of that slot alone (1 deg/s or 1 mm/s), rows linear velocity
// (mm/s) then angular velocity (deg/s); with `local_point` (mm, the body's frame), that point's
// velocity (3 rows). Row-major into `out` (capacity: rows x columns at least); returns the columns.
// Leaves state.velocities() as they were.
size_t drive_jacobian(const Model& model, State& state, Workspaces& workspaces, int body, const Vec3* local_point, double* out,
                      size_t capacity);

struct PointRates {
    bool reachable = false;  // the rates give the point the velocity asked for
    double miss = 0.0;       // by how much they do not, mm/s
};

// The active slots' rates (caller units, active_slots order, into `out_rates`) that give `local_point`
// of `body` the world `velocity` (mm/s): least squares where the drives cannot give it, the least norm
// (in the rates as given) where they can in more than one way.
PointRates drive_rates_for_point_velocity(const Model& model, State& state, Workspaces& workspaces, int body, const Vec3& local_point,
                                          const Vec3& velocity, double* out_rates, size_t capacity);

}  // namespace kj
