// Accelerations from drive accelerations, at the velocities the last velocity solve left: every
// body's linear and angular acceleration and every drivable coordinate's (docs/motion.md). With the
// rows' Jacobian J and the bodies' accelerations a (6 per moving body: the origin's in mm/s^2, L
// times the angular one), each row r has r'' = J a + g, where g is the row's velocity product (the
// derivative of J along the motion times the velocities, from the joint table's row builders); the
// accelerations are the a with J a = b - g, b holding the drive rows' accelerations and zero for every
// joint, coupling and held limit, solved as the velocities are.
#pragma once

#include "../model/model.hpp"
#include "../model/state.hpp"
#include "../solve/workspaces.hpp"
#include "motion_rows.hpp"

#include <cstddef>

namespace kj {

// `accelerations`: one per active slot, in active order, in the drives' caller units (deg/s^2 or
// mm/s^2); `count` must be their number. Refused (InvalidState) unless state.velocities() are of
// this state. Writes state.accelerations() and nothing else of the state.
MotionOutcome solve_accelerations(const Model& model, State& state, Workspaces& workspaces, const double* accelerations, size_t count);

}  // namespace kj
