#include "tree.hpp"

#include "../joints/joint_type.hpp"

#include <algorithm>

namespace kj::assembly {

namespace {

// The instantaneous motion one coordinate gives the child side: a rotation about a world axis through
// a point, or a translation along it; sign -1 when the child is the joint's body A.
struct Generator {
    bool rotation = true;
    Vec3 axis = Vec3::UnitZ();
    Vec3 point = Vec3::Zero();
    double pitch = 0.0;  // mm along the axis per radian (a screw)
    double sign = 1.0;
};

// x -> rotation * x + translation
struct Motion {
    Quat rotation = Quat::Identity();
    Vec3 translation = Vec3::Zero();
};

Motion compose(const Motion& outer, const Motion& inner) {
    return Motion{outer.rotation * inner.rotation, outer.rotation * inner.translation + outer.translation};
}

Motion rotation_about(const Vec3& point, const Quat& rotation) { return Motion{rotation, point - rotation * point}; }

void apply(const Motion& motion, Pose& pose) {
    pose.position = motion.rotation * pose.position + motion.translation;
    pose.rotation = (motion.rotation * pose.rotation).normalized();
}

bool is_placed(const Topology& t, int body) { return body == kGround || t.group_of_body[body] < 0; }

int generators(const Mechanism& m, const TreeEdge& e, Generator out[kMaxJointCoordinates]) {
    const Joint& joint = m.joints()[e.joint];
    const JointGeometry& g = joint.geometry;
    const Frame a = m.frame(joint.spec.body_a);
    const Frame b = m.frame(joint.spec.body_b);
    const double sign = e.child_is_b ? 1.0 : -1.0;
    const Vec3 anchor_a = a.position + a.rotation * g.anchor_a;
    const Vec3 anchor_b = b.position + b.rotation * g.anchor_b;
    // A's anchor as the child moves: B's when the child is A (they coincide where the joint holds them).
    const Vec3 pivot = e.child_is_b ? anchor_a : anchor_b;
    MotionAxis axes[kMaxJointCoordinates];
    const int count = joint_type_ops(joint.spec.type).motion_axes(g, a, b, axes);
    for (int k = 0; k < count; ++k)
        out[k] = Generator{axes[k].rotation, axes[k].axis, axes[k].about_anchor_b ? anchor_b : pivot, axes[k].pitch, sign};
    return count;
}

// The child's rigid motion for coordinate increments `delta` (generators taken before anything moved).
Motion edge_motion(const Generator* gens, int count, const double* delta, bool rotation_vector) {
    if (rotation_vector) {
        const Vec3 rotation_vector_delta = gens[0].sign * Vec3(delta[0], delta[1], delta[2]);
        return rotation_about(gens[0].point, quat_exp(rotation_vector_delta));
    }
    // B's motion relative to A is the first coordinate's step after the second's, and so on; the child
    // A takes its inverse, the steps reversed and undone, so that the joint holds exactly either way.
    Motion motion;
    for (int k = 0; k < count; ++k) {
        const double amount = gens[k].sign * delta[k];
        Motion step = Motion{Quat::Identity(), amount * gens[k].axis};
        if (gens[k].rotation) {
            step = rotation_about(gens[k].point, axis_angle(amount, gens[k].axis));
            step.translation += gens[k].pitch * amount * gens[k].axis;
        }
        motion = gens[k].sign > 0.0 ? compose(motion, step) : compose(step, motion);
    }
    return motion;
}

// Puts the child of a tree joint onto its parent so the joint holds exactly, moving the child only.
void snap_child(Mechanism& m, const TreeEdge& e) {
    const Joint& joint = m.joints()[e.joint];
    const JointTypeOps& ops = joint_type_ops(joint.spec.type);
    const JointGeometry& g = joint.geometry;
    Pose& child = m.mutable_poses()[e.child];
    child.rotation = ops.aligned_rotation(g, m.frame(joint.spec.body_a), m.frame(joint.spec.body_b), e.child_is_b, child.rotation);
    const Frame a = m.frame(joint.spec.body_a);
    const Frame b = m.frame(joint.spec.body_b);
    Vec3 gap = (b.position + b.rotation * g.anchor_b) - (a.position + a.rotation * g.anchor_a);
    if (ops.kept_gap) {
        gap -= ops.kept_gap(g, a, b, gap);
    } else {
        MotionAxis axes[kMaxJointCoordinates];
        const int count = ops.motion_axes(g, a, b, axes);
        for (int k = 0; k < count; ++k) {
            if (!axes[k].rotation) gap -= gap.dot(axes[k].axis) * axes[k].axis;  // a slide is a coordinate, kept
        }
    }
    child.position += e.child_is_b ? Vec3(-gap) : gap;
}

// The drive and limit rows a loop joint adds: one per scalar coordinate driven or limited.
int held_slot_count(const Mechanism& m, int joint) {
    const JointTypeOps& ops = joint_type_ops(m.joints()[joint].spec.type);
    int count = 0;
    for (int c = 0; ops.drivable() && c < ops.scalar_coordinates; ++c) {
        const int slot = m.coordinate_slot(joint, c);
        count += m.joint_states()[slot].driven || m.coordinate_slots()[slot].use_limits ? 1 : 0;
    }
    return count;
}

// Moves the child of a tree joint (only it) by `delta` of that joint's coordinates.
void move_child(Mechanism& m, const TreeEdge& e, const double* delta) {
    Generator gens[kMaxJointCoordinates];
    const int count = generators(m, e, gens);
    const bool rotation_vector = joint_type_ops(m.joints()[e.joint].spec.type).rotation_vector_coordinates;
    apply(edge_motion(gens, count, delta, rotation_vector), m.mutable_poses()[e.child]);
}

// Coordinate `k` of a tree joint. A scalar coordinate (a drivable joint's value, a cylindrical joint's
// slide, ...) is its slot's value, within its limits and held at its drive target when driven; the
// others are increments since the assembly began.
Coordinate make_coordinate(const Mechanism& m, const Joint& joint, int joint_index, int k, double length_scale) {
    const JointTypeOps& ops = joint_type_ops(joint.spec.type);
    const CoordinateInfo& info = ops.coordinate[k];
    Coordinate c;
    const bool is_scalar = ops.drivable() && k < ops.scalar_coordinates;
    const int slot = is_scalar ? m.coordinate_slot(joint_index, k) : -1;
    if (is_scalar) c.value = m.slot_value(slot);
    const double reach = info.sample_reach * (info.quantity == Quantity::Length ? length_scale : 1.0);
    c.sample_lower = c.value - reach;
    c.sample_upper = c.value + reach;
    if (!is_scalar) return c;
    const CoordinateSlot& model = m.coordinate_slots()[slot];
    if (model.use_limits) {
        c.lower = c.sample_lower = model.lower;
        c.upper = c.sample_upper = model.upper;
    }
    const JointState& state = m.joint_states()[slot];
    c.locked = state.driven;
    if (c.locked) c.held_value = clamped_into_limits(model, state.drive_request);
    return c;
}

}  // namespace

void place_child_at(Mechanism& m, const TreeEdge& edge, double value) {
    snap_child(m, edge);
    // The value's coordinate moves; the joint's others stay as the snap left them.
    double delta[kMaxJointCoordinates] = {};
    delta[joint_type_ops(m.joints()[edge.joint].spec.type).value_coordinate] = value - m.joint_value(edge.joint);
    move_child(m, edge, delta);
    m.mutable_joint_states()[edge.joint].value = value;
}

namespace {

// Moving bodies attached to nothing placed (no joint to the world, a fixed body or a driven-to-fixed
// one) can sit anywhere as a whole, so their first body is held where it is, as the solver holds it
// (docs/solver-design.md, "Floating groups"): the rest then splits into independent groups, such as
// the two legs of a robot with a free pelvis, and each closes or fails on its own.
template <class OtherSide>
void hold_floating_roots(std::vector<char>& placed, const std::vector<std::vector<int>>& joints_of, const OtherSide& other_side) {
    const int body_count = static_cast<int>(placed.size());
    std::vector<char> seen(body_count, 0);
    for (int first = 0; first < body_count; ++first) {
        if (placed[first] || seen[first]) continue;
        bool attached = false;
        std::vector<int> stack{first};
        seen[first] = 1;
        while (!stack.empty()) {
            const int body = stack.back();
            stack.pop_back();
            for (int j : joints_of[body]) {
                const int other = other_side(j, body);
                if (other == kGround || placed[other]) {
                    attached = true;
                } else if (!seen[other]) {
                    seen[other] = 1;
                    stack.push_back(other);
                }
            }
        }
        if (!attached) placed[first] = 1;
    }
}

}  // namespace

Topology build_topology(Mechanism& m) {
    const auto& joints = m.joints();
    const int body_count = static_cast<int>(m.bodies().size());
    Topology t;
    t.edge_of_body.assign(body_count, -1);
    t.group_of_body.assign(body_count, -1);
    std::vector<char> placed(body_count, 0);
    for (int b = 0; b < body_count; ++b) placed[b] = m.bodies()[b].fixed;
    const auto placed_side = [&](int body) { return body == kGround || placed[body]; };
    std::vector<char> is_edge(joints.size(), 0);

    // Driven joints of one coordinate from placed bodies place their other body, at the drive target
    // (a driven joint with more coordinates leaves the others free: a tree edge like any other).
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t j = 0; j < joints.size(); ++j) {
            const Joint& joint = joints[j];
            const JointState& state = m.joint_states()[j];
            if (is_edge[j] || !state.driven || joint_type_ops(joint.spec.type).coordinate_count != 1) continue;
            const int a = joint.spec.body_a, b = joint.spec.body_b;
            if (placed_side(a) == placed_side(b)) continue;
            const TreeEdge e{static_cast<int>(j), placed_side(a) ? a : b, placed_side(a) ? b : a, placed_side(a), 0, 1};
            place_child_at(m, e, clamped_into_limits(m.coordinate_slots()[j], state.drive_request));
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
    hold_floating_roots(placed, joints_of, other_side);

    const double length_scale = m.length_scale();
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
            snap_child(m, e);
            const Joint& joint = joints[e.joint];
            const JointTypeOps& ops = joint_type_ops(joint.spec.type);
            e.first_coordinate = static_cast<int>(group.coordinates.size());
            e.coordinate_count = ops.coordinate_count;
            for (int k = 0; k < ops.coordinate_count; ++k) group.coordinates.push_back(make_coordinate(m, joint, e.joint, k, length_scale));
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
        group.rows += joint_type_ops(joints[j].spec.type).structural_rows + held_slot_count(m, static_cast<int>(j));
    }
    return t;
}

void move_group(Mechanism& m, const Topology& t, Group& group, const Eigen::VectorXd& delta) {
    const size_t count = group.edges.size();
    std::vector<Generator> gens(kMaxJointCoordinates * count);
    for (size_t k = 0; k < count; ++k) generators(m, group.edges[k], &gens[kMaxJointCoordinates * k]);
    std::vector<Motion> motions(count);
    for (size_t k = 0; k < count; ++k) {
        const TreeEdge& e = group.edges[k];
        const bool rotation_vector = joint_type_ops(m.joints()[e.joint].spec.type).rotation_vector_coordinates;
        const Motion own =
            edge_motion(&gens[kMaxJointCoordinates * k], e.coordinate_count, delta.data() + e.first_coordinate, rotation_vector);
        // The child moves with its parent, then turns about the joint as it stood before the move.
        motions[k] = is_placed(t, e.parent) ? own : compose(motions[t.edge_of_body[e.parent]], own);
        apply(motions[k], m.mutable_poses()[e.child]);
    }
    for (size_t c = 0; c < group.coordinates.size(); ++c) group.coordinates[c].value += delta(static_cast<Eigen::Index>(c));
}

void evaluate_group(const Mechanism& m, const Topology& t, const Group& group, double length_scale, Eigen::VectorXd& residual,
                    Eigen::MatrixXd* jacobian) {
    const auto& joints = m.joints();
    residual.setZero(group.rows);
    std::vector<Generator> gens;
    if (jacobian) {
        jacobian->setZero(group.rows, static_cast<Eigen::Index>(group.coordinates.size()));
        gens.resize(kMaxJointCoordinates * group.edges.size());
        for (size_t k = 0; k < group.edges.size(); ++k) generators(m, group.edges[k], &gens[kMaxJointCoordinates * k]);
    }
    int row = 0;
    for (int j : group.loop_joints) {
        const Joint& joint = joints[j];
        const JointTypeOps& ops = joint_type_ops(joint.spec.type);
        const Frame fa = m.frame(joint.spec.body_a);
        const Frame fb = m.frame(joint.spec.body_b);
        RowBlock block;
        block.residual.setZero();
        block.jac_a.setZero();
        block.jac_b.setZero();
        ops.structure(joint.geometry, fa, fb, length_scale, block);
        for (int c = 0; ops.drivable() && c < ops.scalar_coordinates; ++c) {
            const int slot = m.coordinate_slot(j, c);
            const CoordinateSlot& model = m.coordinate_slots()[slot];
            const JointState& state = m.joint_states()[slot];
            if (!state.driven && !model.use_limits) continue;
            JointValueRow value_row;
            scalar_coordinate_row(ops, joint.geometry, fa, fb, length_scale, c, value_row);
            const double value = m.slot_value(slot);
            const double goal = clamped_into_limits(model, state.driven ? state.drive_request : value);
            const int k = block.count++;
            block.residual(k) = value_row.row_scale * (value - goal);
            if (value != goal) {  // a limit row only pulls while the coordinate is outside its range
                block.jac_a.row(k) = value_row.jac_a;
                block.jac_b.row(k) = value_row.jac_b;
            }
        }
        residual.segment(row, block.count) = block.residual.head(block.count);
        if (jacobian) {
            for (int side = 0; side < 2; ++side) {
                const int body = side == 0 ? joint.spec.body_a : joint.spec.body_b;
                if (is_placed(t, body)) continue;
                const auto jac = side == 0 ? block.jac_a.topRows(block.count) : block.jac_b.topRows(block.count);
                const Vec3 position = m.poses()[body].position;
                // Every tree coordinate between the body and its group's root moves it.
                for (int b = body; !is_placed(t, b);) {
                    const int edge_index = t.edge_of_body[b];
                    const TreeEdge& e = group.edges[edge_index];
                    for (int k = 0; k < e.coordinate_count; ++k) {
                        const Generator& g = gens[kMaxJointCoordinates * edge_index + k];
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
