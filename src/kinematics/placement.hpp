// Placing a body on another through the joint between them, exactly: the rule assembly builds its
// trees with and the solver places driven open chains with (src/solve/driven_chains.hpp).
#pragma once

#include "../joints/joint_type.hpp"
#include "../model/joint_values.hpp"
#include "rigid_motion.hpp"

namespace kj {

// A joint used to place `child` from `parent` (a body placed before it, a fixed body or the world).
struct TreeEdge {
    int joint = -1;
    int parent = kGround;
    int child = 0;
    bool child_is_b = true;  // the joint's body B is the child: its value moves with the child
    int first_coordinate = 0;
    int coordinate_count = 0;
};

// A driven joint of one coordinate determines its other body from a placed one; a driven joint with
// more coordinates leaves the others free.
inline bool places_its_child(const Model& model, const State& state, int joint) {
    return state.joint_states()[joint].driven && joint_type_ops(model.joints()[joint].spec.type).coordinate_count == 1;
}

// The twist of each of the edge's joint coordinates at the current pose; returns how many.
int coordinate_twists(const Model& model, const State& state, const TreeEdge& edge, CoordinateTwist out[kMaxJointCoordinates]);
// Puts the child onto its parent so that the joint holds exactly, moving the child only.
void snap_child(const Model& model, State& state, const TreeEdge& edge);
// Moves the child (only it) by `delta` of the joint's coordinates.
void move_child(const Model& model, State& state, const TreeEdge& edge, const double* delta);
// Places the child of a drivable joint with the joint's value at `value` (rad or mm) exactly, its
// other coordinates as they were, moving the child only.
void place_child_at(const Model& model, State& state, const TreeEdge& edge, double value);

}  // namespace kj
