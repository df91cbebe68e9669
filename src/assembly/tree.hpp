// Assembly works in tree coordinates: each group of moving bodies gets a spanning tree of its joints,
// whose joint values are the unknowns, and the remaining (loop) joints are the equations. Moving a
// tree coordinate is an exact rigid motion of its subtree, so the tree joints always hold.
#pragma once

#include "../kinematics/placement.hpp"
#include "../model/joint_values.hpp"

#include <Eigen/Dense>

#include <vector>

namespace kj::assembly {

// One unknown. Revolute and prismatic coordinates are the joint's value (rad or mm); universal and
// spherical ones are increments since the assembly began.
struct Coordinate {
    double value = 0.0;
    double lower = -HUGE_VAL;  // the joint's limits, if any
    double upper = HUGE_VAL;
    bool locked = false;  // a driven joint: held at held_value, its drive target
    double held_value = 0.0;
    double sample_lower = 0.0;  // where restarts draw their starting values
    double sample_upper = 0.0;
};

// Bodies that one set of loop equations couples, with their spanning tree.
struct Group {
    std::vector<TreeEdge> edges;   // in placement order: every edge's parent comes before its child
    std::vector<int> loop_joints;  // joints touching the group that are not tree edges
    std::vector<Coordinate> coordinates;
    int rows = 0;  // loop equations (structural rows, plus one per driven or limited loop joint)
};

struct Topology {
    std::vector<int> edge_of_body;   // index into its group's edges, or -1 for a placed (fixed or driven-to-fixed) body
    std::vector<int> group_of_body;  // -1 for placed bodies
    std::vector<Group> groups;
};

// Places the bodies that fixed bodies and driven joints determine (at the drive targets, within the
// limits), splits the rest into independent groups and puts each group's tree joints together exactly.
Topology build_topology(const Model& model, State& state);

// Moves the group by `delta` in its coordinates (exact rigid motions, parents before children) and
// adds delta to the coordinate values.
void move_group(const Model& model, State& state, const Topology& t, Group& group, const Eigen::VectorXd& delta);

// The loop equations of a group (mm, angular rows times length_scale) and, if jacobian is given,
// their derivatives by the group's coordinates.
void evaluate_group(const Model& model, const State& state, const Topology& t, const Group& group, double length_scale,
                    Eigen::VectorXd& residual, Eigen::MatrixXd* jacobian);

}  // namespace kj::assembly
