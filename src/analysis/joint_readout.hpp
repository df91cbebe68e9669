// A joint as an editor reads and draws it (docs/editor.md): its anchors and axes in the world, its
// own residual, its coordinates. Computed from the model and the state alone, no workspace.
#pragma once

#include "../model/model.hpp"
#include "../model/state.hpp"

namespace kj {

struct JointReadout {
    Vec3 anchor_a = Vec3::Zero(), anchor_b = Vec3::Zero();  // world, mm
    Vec3 axis_a = Vec3::UnitZ(), axis_b = Vec3::UnitZ();    // world, unit: the frozen axes as A and B carry them
    double residual_mm = 0.0;                               // the norm of its position rows
    double residual_rad = 0.0;                              // the angle its orientation rows stand for
    double axes_angle_rad = 0.0;                            // between axis_a and axis_b
    bool open = false;  // a row misses by more than the solves' tolerance (angular rows: L times the angle)
    int coordinate_count = 0;
    double coordinates[kMaxJointCoordinates] = {};  // core units (joint_coordinates)
};

// `length_scale` converts its angular rows (L times a sine) back to angles.
JointReadout read_joint(const Model& model, const State& state, int joint, double length_scale);

}  // namespace kj
