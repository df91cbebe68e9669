#include "tree.hpp"

#include "../joints/joint_type.hpp"
#include "../kinematics/floating_groups.hpp"

#include <algorithm>

namespace kj::assembly {

namespace {

bool is_placed(const Topology& t, int body) { return body == kGround || t.group_of_body[body] < 0; }

// The drive and limit rows a loop joint adds: one per scalar coordinate driven or limited.
int held_slot_count(const Model& model, const State& state, int joint) {
    const JointTypeOps& ops = joint_type_ops(model.joints()[joint].spec.type);
    int count = 0;
    for (int c = 0; ops.drivable() && c < ops.scalar_coordinates; ++c) {
        const int slot = model.coordinate_slot(joint, c);
        count += state.joint_states()[slot].driven || model.coordinate_slots()[slot].use_limits ? 1 : 0;
    }
    return count;
}

// Coordinate `k` of a tree joint. A scalar coordinate (a drivable joint's value, a cylindrical joint's
// slide, ...) is its slot's value, within its limits and held at its drive target when driven; the
// others are increments since the assembly began.
Coordinate make_coordinate(const Model& model, const State& state, const Joint& joint, int joint_index, int k, double length_scale) {
    const JointTypeOps& ops = joint_type_ops(joint.spec.type);
    const CoordinateInfo& info = ops.coordinate[k];
    Coordinate c;
    const bool is_scalar = ops.drivable() && k < ops.scalar_coordinates;
    const int slot = is_scalar ? model.coordinate_slot(joint_index, k) : -1;
    if (is_scalar) c.value = slot_value(model, state, slot);
    const double reach = info.sample_reach * (info.quantity == Quantity::Length ? length_scale : 1.0);
    c.sample_lower = c.value - reach;
    c.sample_upper = c.value + reach;
    if (!is_scalar) return c;
    const CoordinateSlot& slot_info = model.coordinate_slots()[slot];
    if (slot_info.use_limits) {
        c.lower = c.sample_lower = slot_info.lower;
        c.upper = c.sample_upper = slot_info.upper;
    }
    const JointState& joint_state = state.joint_states()[slot];
    c.locked = joint_state.driven;
    if (c.locked) c.held_value = clamped_into_limits(slot_info, joint_state.drive_request);
    return c;
}

}  // namespace

Topology build_topology(const Model& model, State& state) {
    const auto& joints = model.joints();
    const int body_count = static_cast<int>(model.bodies().size());
    Topology t;
    t.edge_of_body.assign(body_count, -1);
    t.group_of_body.assign(body_count, -1);
    std::vector<char> placed(body_count, 0);
    for (int b = 0; b < body_count; ++b) placed[b] = model.bodies()[b].fixed;
    const auto placed_side = [&](int body) { return body == kGround || placed[body]; };
    std::vector<char> is_edge(joints.size(), 0);

    // Driven joints of one coordinate from placed bodies place their other body, at the drive target
    // (a driven joint with more coordinates leaves the others free: a tree edge like any other).
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t j = 0; j < joints.size(); ++j) {
            const Joint& joint = joints[j];
            const JointState& joint_state = state.joint_states()[j];
            if (is_edge[j] || !places_its_child(model, state, static_cast<int>(j))) continue;
            const int a = joint.spec.body_a, b = joint.spec.body_b;
            if (placed_side(a) == placed_side(b)) continue;
            const TreeEdge e{static_cast<int>(j), placed_side(a) ? a : b, placed_side(a) ? b : a, placed_side(a), 0, 1};
            place_child_at(model, state, e, clamped_into_limits(model.coordinate_slots()[j], joint_state.drive_request));
            placed[e.child] = 1;
            is_edge[j] = 1;
            changed = true;
        }
    }

    std::vector<std::vector<int>> joints_of(body_count);
    for (size_t j = 0; j < joints.size(); ++j) {
        for (int body : {joints[j].spec.body_a, joints[j].spec.body_b}) {
            if (body != kGround) joints_of[body].push_back(static_cast<int>(j));
        }
    }
    const auto other_side = [&](int j, int body) { return joints[j].spec.body_a == body ? joints[j].spec.body_b : joints[j].spec.body_a; };
    // Moving bodies attached to nothing placed (no joint to the world, a fixed body or a driven-to-fixed
    // one) can sit anywhere as a whole, so their first body is held where it is, as the solver holds it
    // (docs/solver-design.md, "Floating groups"): the rest then splits into independent groups, such as
    // the two legs of a robot with a free pelvis, and each closes or fails on its own.
    for (const FloatingGroup& group : floating_groups(model, placed)) placed[group.first_body] = 1;

    const double length_scale = kj::length_scale(model, state);
    for (int first = 0; first < body_count; ++first) {
        if (placed[first] || t.group_of_body[first] >= 0) continue;
        const int group_index = static_cast<int>(t.groups.size());
        // The group: moving bodies reachable from `first` through joints between moving bodies.
        std::vector<int> stack{first};
        t.group_of_body[first] = group_index;
        while (!stack.empty()) {
            const int body = stack.back();
            stack.pop_back();
            for (int j : joints_of[body]) {
                const int other = other_side(j, body);
                if (other == kGround || placed[other] || t.group_of_body[other] >= 0) continue;
                t.group_of_body[other] = group_index;
                stack.push_back(other);
            }
        }
        Group group;
        std::vector<char> reached(body_count, 0);
        const auto add_edge = [&](int joint, int parent, int child) {
            const bool child_is_b = joints[joint].spec.body_b == child;
            t.edge_of_body[child] = static_cast<int>(group.edges.size());
            group.edges.push_back(TreeEdge{joint, parent, child, child_is_b, 0, 0});
            reached[child] = 1;
            is_edge[joint] = 1;
        };
        // Breadth first from the placed bodies, joints in index order, so the tree is deterministic.
        for (size_t j = 0; j < joints.size(); ++j) {
            if (is_edge[j]) continue;
            const int a = joints[j].spec.body_a, b = joints[j].spec.body_b;
            if (placed_side(a) && !placed_side(b) && t.group_of_body[b] == group_index && !reached[b])
                add_edge(static_cast<int>(j), a, b);
            else if (placed_side(b) && !placed_side(a) && t.group_of_body[a] == group_index && !reached[a])
                add_edge(static_cast<int>(j), b, a);
        }
        // Never empty: a group attached to nothing had its first body placed (hold_floating_roots).
        for (size_t next = 0; next < group.edges.size(); ++next) {
            const int body = group.edges[next].child;
            for (int j : joints_of[body]) {
                const int other = other_side(j, body);
                if (is_edge[j] || other == kGround || placed[other] || reached[other]) continue;
                add_edge(j, body, other);
            }
        }
        for (TreeEdge& e : group.edges) {
            snap_child(model, state, e);
            const Joint& joint = joints[e.joint];
            const JointTypeOps& ops = joint_type_ops(joint.spec.type);
            e.first_coordinate = static_cast<int>(group.coordinates.size());
            e.coordinate_count = ops.coordinate_count;
            for (int k = 0; k < ops.coordinate_count; ++k)
                group.coordinates.push_back(make_coordinate(model, state, joint, e.joint, k, length_scale));
        }
        t.groups.push_back(std::move(group));
    }

    for (size_t j = 0; j < joints.size(); ++j) {
        if (is_edge[j]) continue;
        const int a = joints[j].spec.body_a, b = joints[j].spec.body_b;
        const int group_index = !placed_side(a) ? t.group_of_body[a] : !placed_side(b) ? t.group_of_body[b] : -1;
        if (group_index < 0) continue;  // between placed bodies: nothing can move it
        Group& group = t.groups[group_index];
        group.loop_joints.push_back(static_cast<int>(j));
        group.rows += joint_type_ops(joints[j].spec.type).structural_rows + held_slot_count(model, state, static_cast<int>(j));
    }
    return t;
}

void move_group(const Model& model, State& state, const Topology& t, Group& group, const Eigen::VectorXd& delta) {
    const size_t count = group.edges.size();
    std::vector<CoordinateTwist> twists(kMaxJointCoordinates * count);
    for (size_t k = 0; k < count; ++k) coordinate_twists(model, state, group.edges[k], &twists[kMaxJointCoordinates * k]);
    std::vector<RigidMotion> motions(count);
    for (size_t k = 0; k < count; ++k) {
        const TreeEdge& e = group.edges[k];
        const bool rotation_vector = joint_type_ops(model.joints()[e.joint].spec.type).rotation_vector_coordinates;
        const RigidMotion own = motion_of_coordinates(&twists[kMaxJointCoordinates * k], e.coordinate_count,
                                                      delta.data() + e.first_coordinate, rotation_vector);
        // The child moves with its parent, then turns about the joint as it stood before the move.
        motions[k] = is_placed(t, e.parent) ? own : compose(motions[t.edge_of_body[e.parent]], own);
        apply_motion(motions[k], state.mutable_poses()[e.child]);
    }
    for (size_t c = 0; c < group.coordinates.size(); ++c) group.coordinates[c].value += delta(static_cast<Eigen::Index>(c));
}

void evaluate_group(const Model& model, const State& state, const Topology& t, const Group& group, double length_scale,
                    Eigen::VectorXd& residual, Eigen::MatrixXd* jacobian) {
    const auto& joints = model.joints();
    residual.setZero(group.rows);
    std::vector<CoordinateTwist> twists;
    if (jacobian) {
        jacobian->setZero(group.rows, static_cast<Eigen::Index>(group.coordinates.size()));
        twists.resize(kMaxJointCoordinates * group.edges.size());
        for (size_t k = 0; k < group.edges.size(); ++k) coordinate_twists(model, state, group.edges[k], &twists[kMaxJointCoordinates * k]);
    }
    int row = 0;
    for (int j : group.loop_joints) {
        const Joint& joint = joints[j];
        const JointTypeOps& ops = joint_type_ops(joint.spec.type);
        const Frame fa = state.frame(joint.spec.body_a);
        const Frame fb = state.frame(joint.spec.body_b);
        RowBlock block;
        block.residual.setZero();
        block.jac_a.setZero();
        block.jac_b.setZero();
        ops.structure(joint.geometry, fa, fb, length_scale, block);
        for (int c = 0; ops.drivable() && c < ops.scalar_coordinates; ++c) {
            const int slot = model.coordinate_slot(j, c);
            const CoordinateSlot& slot_info = model.coordinate_slots()[slot];
            const JointState& joint_state = state.joint_states()[slot];
            if (!joint_state.driven && !slot_info.use_limits) continue;
            JointValueRow value_row;
            scalar_coordinate_row(ops, joint.geometry, fa, fb, length_scale, c, value_row);
            const double value = slot_value(model, state, slot);
            const double goal = clamped_into_limits(slot_info, joint_state.driven ? joint_state.drive_request : value);
            // A limit row only pulls while the coordinate is outside its range.
            append_value_row(block, value_row, value, goal, value != goal);
        }
        residual.segment(row, block.count) = block.residual.head(block.count);
        if (jacobian) {
            for (int side = 0; side < 2; ++side) {
                const int body = side == 0 ? joint.spec.body_a : joint.spec.body_b;
                if (is_placed(t, body)) continue;
                const auto jac = side == 0 ? block.jac_a.topRows(block.count) : block.jac_b.topRows(block.count);
                const Vec3 position = state.poses()[body].position;
                // Every tree coordinate between the body and its group's root moves it.
                for (int b = body; !is_placed(t, b);) {
                    const int edge_index = t.edge_of_body[b];
                    const TreeEdge& e = group.edges[edge_index];
                    for (int k = 0; k < e.coordinate_count; ++k) {
                        const CoordinateTwist& g = twists[kMaxJointCoordinates * edge_index + k];
                        Eigen::Matrix<double, 6, 1> twist;
                        if (g.rotation) {
                            twist << g.sign * (g.axis.cross(position - g.point) + g.pitch * g.axis), g.sign * length_scale * g.axis;
                        } else {
                            twist << g.sign * g.axis, Vec3::Zero();
                        }
                        jacobian->block(row, e.first_coordinate + k, block.count, 1) += jac * twist;
                    }
                    b = e.parent;
                }
            }
        }
        row += block.count;
    }
}

}  // namespace kj::assembly
