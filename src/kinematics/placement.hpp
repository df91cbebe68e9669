// Placing a body on another through the joint between them, exactly: the rule assembly builds its
// trees with and the solver places driven open chains with (src/solve/driven_chains.hpp).
#pragma once

#include "../joints/joint_type.hpp"
#include "../model/mechanism.hpp"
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
inline bool places_its_child(const Mechanism& m, int joint) {
    return m.joint_states()[joint].driven && joint_type_ops(m.joints()[joint].spec.type).coordinate_count == 1;
}

// The twist of each of the edge's joint coordinates at the current pose; returns how many.
int coordinate_twists(const Mechanism& m, const TreeEdge& edge, CoordinateTwist out[kMaxJointCoordinates]);
// Puts the child onto its parent so that the joint holds exactly, moving the child only.
void snap_child(Mechanism& m, const TreeEdge& edge);
// Moves the child (only it) by `delta` of the joint's coordinates.
void move_child(Mechanism& m, const TreeEdge& edge, const double* delta);
// Places the child of a drivable joint with the joint's value at `value` (rad or mm) exactly, its
// other coordinates as they were, moving the child only.
void place_child_at(Mechanism& m, const TreeEdge& edge, double value);

}  // namespace kj
