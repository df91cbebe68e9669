// What the model reads off a state: joint coordinates and values, the length scale, the rows' version.
#pragma once

#include "model.hpp"
#include "state.hpp"

namespace kj {

// Free coordinates of a joint at the state's pose (core units: rad or mm); returns how many.
int joint_coordinates(const Model& model, const State& state, int joint, double out[kMaxJointCoordinates]);
// The primary value: revolute/prismatic value, universal first angle, spherical rotation angle.
double joint_value(const Model& model, const State& state, int joint);
// A slot's coordinate at the state's pose (core units), continuous from its last accepted value.
double slot_value(const Model& model, const State& state, int slot);
// Converts angles to mm: the setting, or half the diagonal of the anchors' box (at least 1 mm).
double length_scale(const Model& model, const State& state);
// Moves whenever the set of rows changes: drives set or cleared, limits or settings changed.
inline unsigned rows_version(const Model& model, const State& state) { return model.rows_version() + state.rows_version(); }

}  // namespace kj
