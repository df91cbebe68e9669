#include "acceleration.hpp"

#include "../model/error.hpp"
#include "../solve/solver_workspace.hpp"

namespace kj {

namespace {

RowMotion motion_of(const Velocities& velocities, int body_a, int body_b) {
    RowMotion m;
    if (body_a != kGround) {
        m.linear_a = velocities.bodies[body_a].head<3>();
        m.angular_a = velocities.bodies[body_a].tail<3>();
    }
    if (body_b != kGround) {
        m.linear_b = velocities.bodies[body_b].head<3>();
        m.angular_b = velocities.bodies[body_b].tail<3>();
    }
    return m;
}

// One joint's velocity products: its structural rows' into the start of `goal` (negated: J a = -g),
// each drivable slot's into ws.motion_slot_product.
void joint_products(const Model& model, const State& state, SolverWorkspace& ws, size_t j, Eigen::Matrix<double, kMaxJointRows, 1>& goal) {
    const Joint& joint = model.joints()[j];
    const JointTypeOps& ops = joint_type_ops(joint.spec.type);
    const Linearization& lin = ws.linearization;
    const Frame ground;
    const Frame& fa = joint.spec.body_a == kGround ? ground : lin.frames[joint.spec.body_a];
    const Frame& fb = joint.spec.body_b == kGround ? ground : lin.frames[joint.spec.body_b];
    const RowMotion motion = motion_of(state.velocities(), joint.spec.body_a, joint.spec.body_b);
    MovingRowBlock block(motion);
    ops.moving_structure(joint.geometry, fa, fb, ws.length_scale, block);
    goal.setZero();
    goal.head(block.count) = -block.velocity_product.head(block.count);
    if (!ops.drivable()) return;
    MovingValueRow row(motion);
    ops.moving_value_row(joint.geometry, fa, fb, ws.length_scale, row);
    ws.motion_slot_product[j] = row.velocity_product;
    const int joint_count = static_cast<int>(model.joints().size());
    for (int k = 0; k < joint.other_slot_count; ++k) {
        const int slot = joint_count + joint.first_other_slot + k;
        scalar_coordinate_row(ops, joint.geometry, fa, fb, ws.length_scale, model.coordinate_slots()[slot].coordinate, row);
        ws.motion_slot_product[slot] = row.velocity_product;
    }
}

// The goal of every row's acceleration: minus its velocity product, and for a drive row its row
// scale times the drive's acceleration besides (a held limit's coordinate does not accelerate).
void set_acceleration_goals(const Model& model, const State& state, SolverWorkspace& ws) {
    const Linearization& lin = ws.linearization;
    for (size_t j = 0; j < lin.rows.size(); ++j) {
        Eigen::Matrix<double, kMaxJointRows, 1>& goal = ws.motion_row_goal[j];
        joint_products(model, state, ws, j, goal);
        const JointRows& rows = lin.rows[j];
        for (int e = 0; e < rows.extra_count; ++e) {
            const int slot = rows.extra_slot[e];
            const double driven = rows.extra[e] == ExtraRow::Drive ? rows.extra_scale[e] * ws.motion_slot_goal[slot] : 0.0;
            goal(rows.structural + e) = driven - ws.motion_slot_product[slot];
        }
    }
    // A coupling's row is linear in its slots' values: its product is theirs, as its Jacobian is.
    const auto& couplings = model.couplings();
    for (size_t c = 0; c < couplings.size(); ++c) {
        const Coupling& coupling = couplings[c];
        const double scale_a = lin.slot_row(coupling.slot_a).row_scale, scale_b = lin.slot_row(coupling.slot_b).row_scale;
        ws.motion_coupling_goal[c] =
            -(ws.motion_slot_product[coupling.slot_b] - coupling.ratio * scale_b / scale_a * ws.motion_slot_product[coupling.slot_a]);
    }
}

void store_accelerations(const Model& model, State& state, const SolverWorkspace& ws) {
    Accelerations& out = state.mutable_accelerations();
    const Eigen::VectorXd& a = ws.motion_solution;
    const bool moving = !ws.moving_bodies.empty();
    out.bodies.resize(model.bodies().size());
    for (size_t b = 0; b < out.bodies.size(); ++b) {
        const Vec6 scaled = moving ? block_rates(a, ws.moving_index[b]) : Vec6::Zero();
        out.bodies[b] << scaled.head<3>(), scaled.tail<3>() / ws.length_scale;
    }
    const auto& slots = model.coordinate_slots();
    out.slot_accelerations.assign(slots.size(), 0.0);
    for (size_t s = 0; s < slots.size() && moving; ++s) {
        if (!slots[s].drivable) continue;
        const int slot = static_cast<int>(s);
        out.slot_accelerations[s] =
            (slot_row_rate(model, ws, a, slot) + ws.motion_slot_product[s]) / ws.linearization.slot_row(slot).row_scale;
    }
    out.of_epoch = state.epoch();
}

}  // namespace

MotionOutcome solve_accelerations(const Model& model, State& state, Workspaces& workspaces, const double* accelerations, size_t count) {
    check_active_values(state, accelerations, count, "drive_accelerations");
    if (state.velocities().of_epoch != state.epoch()) {
        throw Error(ErrorCode::InvalidState,
                    "no velocities of this state: accelerations follow from them "
                    "(kj_mechanism_solve_velocities first, after the last change)");
    }
    SolverWorkspace& ws = prepare_motion(model, state, workspaces);
    MotionOutcome out;
    if (ws.moving_bodies.empty()) {
        out.met = count == 0;
    } else {
        set_slot_goals(model, state, ws, accelerations);
        set_acceleration_goals(model, state, ws);
        solve_row_goals(model, state, workspaces, ws, out);
        out.limited_count = count_limited(model, state, ws.motion_slot_goal);
        out.met = out.met && out.limited_count == 0;
    }
    store_accelerations(model, state, ws);
    return out;
}

}  // namespace kj
