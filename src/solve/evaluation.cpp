#include "evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace kj {

namespace {

// Target point (3 rows) and orientation (3 rows, rotation vector times L) against the world.
void evaluate_target_rows(const State& state, SolverWorkspace& ws, double weight, ResidualNorms& norms) {
    const auto& targets = state.targets();
    if (ws.linearization.target_rows.size() != targets.size())
        ws.linearization.target_rows.resize(targets.size());  // once per target change
    const double L = ws.length_scale;
    for (size_t t = 0; t < targets.size(); ++t) {
        const Target& target = targets[t];
        TargetRows& out = ws.linearization.target_rows[t];
        const Frame& f = ws.linearization.frames[target.body];
        out.block = ws.moving_index[target.body];
        out.count = target.has_orientation ? 6 : 3;
        out.jacobian.setZero();
        out.residual.setZero();
        const Vec3 lever = f.rotation * target.local_point;
        out.residual.head<3>() = f.position + lever - target.world_point;
        out.jacobian.block<3, 3>(0, 0) = Mat3::Identity();
        out.jacobian.block<3, 3>(0, 3) = -skew(lever) / L;
        if (target.has_orientation) {
            const Quat q(f.rotation);
            out.residual.tail<3>() = L * quat_log(q * target.world_rotation.conjugate());
            out.jacobian.block<3, 3>(3, 3) = Mat3::Identity();  // exact at the goal, where it matters
        }
        out.weight = weight;
        norms.target = std::max(norms.target, out.residual.head<3>().norm());
        if (target.has_orientation) norms.target = std::max(norms.target, out.residual.tail<3>().cwiseAbs().maxCoeff());
        norms.cost += weight * out.residual.squaredNorm();
    }
}

// A slot's drive or limit row, after the joint's rows so far. A limit wins over a drive: in inverse
// mode active joints are outputs held within their limits.
void add_extra_row(size_t slot, bool angle, const JointValueRow& row, double value, const JointState& state, const SolverWorkspace& ws,
                   double drive_weight, JointRows& out) {
    ExtraRow kind = ExtraRow::None;
    double target = 0.0;
    if (state.limit_active) {
        kind = ExtraRow::Limit;
        target = state.limit_bound;
    } else if (state.driven) {
        kind = ExtraRow::Drive;
        target = ws.step_target[slot];
    }
    if (kind == ExtraRow::None) return;
    const int k = append_value_row(out.block, row, value, target);
    out.weight(k) = kind == ExtraRow::Drive ? drive_weight : 1.0;
    out.extra_is_angle[out.extra_count] = angle;
    out.extra_slot[out.extra_count] = static_cast<int>(slot);
    out.extra_scale[out.extra_count] = row.row_scale;
    out.extra[out.extra_count++] = kind;
}

}  // namespace

ResidualNorms evaluate_rows(const Model& model, const State& state, SolverWorkspace& ws, Phase phase) {
    const PhasePolicy& weights = policy(phase);
    const double drive_weight = weights.drive;
    const auto& poses = state.poses();
    Linearization& lin = ws.linearization;
    for (size_t b = 0; b < poses.size(); ++b) lin.frames[b] = frame_of(poses[b]);
    const Frame ground;
    const double L = ws.length_scale;

    // Accumulated in a local the loop never takes the address of, so that it stays in registers.
    ResidualNorms sums;
    double worst = -1.0;
    const auto& joints = model.joints();
    const auto& slots = model.coordinate_slots();
    const auto& states = state.joint_states();
    for (size_t j = 0; j < joints.size(); ++j) {
        const Joint& joint = joints[j];
        const JointTypeOps& ops = joint_type_ops(joint.spec.type);
        const Frame& fa = joint.spec.body_a == kGround ? ground : lin.frames[joint.spec.body_a];
        const Frame& fb = joint.spec.body_b == kGround ? ground : lin.frames[joint.spec.body_b];
        JointRows& out = lin.rows[j];
        RowBlock& block = out.block;
        block.count = 0;
        block.angular = 0;
        block.residual.setZero();
        block.jac_a.setZero();
        block.jac_b.setZero();
        ops.structure(joint.geometry, fa, fb, L, block);
        out.structural = block.count;
        out.extra_count = 0;
        out.weight.setZero();
        out.weight.head(block.count).setOnes();

        if (ops.drivable()) {
            // The value's slot from the joint and its type (what every joint reads anyway), the
            // other coordinates' (cylindrical, planar) from their slots.
            ops.value_row(joint.geometry, fa, fb, L, out.value_row);
            const double value =
                continuous_value(joint.geometry.value_at_assembly, joint.value_wraps, states[j].value, out.value_row.value);
            lin.slot_values[j] = value;
            add_extra_row(j, joint.value_is_angle, out.value_row, value, states[j], ws, drive_weight, out);
            for (int k = 0; ops.scalar_coordinates > 1 && k < joint.other_slot_count; ++k) {
                const int slot = static_cast<int>(joints.size()) + joint.first_other_slot + k;
                const CoordinateSlot& slot_info = slots[slot];
                JointValueRow& row = lin.other_slot_rows[slot - joints.size()];
                ops.coordinate_row(joint.geometry, fa, fb, L, slot_info.coordinate, row);
                lin.slot_values[slot] = continuous_value(slot_info, states[slot].value, row.value);
                add_extra_row(slot, slot_info.quantity == Quantity::Angle, row, lin.slot_values[slot], states[slot], ws, drive_weight, out);
            }
        }

        double joint_worst = 0.0;
        // The joint's positional rows together (the distance its anchors miss by) and its axis rows
        // together (L times the sine of its misalignment), as squares. A structural row's weight is 1.
        double position_sq = 0.0, misalignment_sq = 0.0;
        for (int k = 0; k < out.structural; ++k) {
            const double r = std::abs(block.residual(k));
            const double square = r * r;
            const bool angular = (block.angular >> k) & 1u;
            position_sq += angular ? 0.0 : square;
            misalignment_sq += angular ? square : 0.0;
            joint_worst = std::max(joint_worst, r);
            sums.cost += square;
        }
        sums.structural = std::max(sums.structural, joint_worst);
        sums.structural_position_sq = std::max(sums.structural_position_sq, position_sq);
        sums.structural_misalignment_sq = std::max(sums.structural_misalignment_sq, misalignment_sq);
        for (int e = 0; e < out.extra_count; ++e) {
            const int k = out.structural + e;
            const double r = std::abs(block.residual(k));
            const bool angle = out.extra_is_angle[e];
            if (out.extra[e] == ExtraRow::Drive) {
                sums.drive = std::max(sums.drive, r);
                if (angle)
                    sums.drive_angle = std::max(sums.drive_angle, r);
                else
                    sums.drive_position = std::max(sums.drive_position, r);
            } else {
                sums.structural = std::max(sums.structural, r);
                if (angle)
                    sums.limit_angle = std::max(sums.limit_angle, r);
                else
                    sums.limit_position = std::max(sums.limit_position, r);
            }
            joint_worst = std::max(joint_worst, r);
            sums.cost += out.weight(k) * r * r;
        }
        if (joint_worst > worst) {
            worst = joint_worst;
            sums.worst_joint = static_cast<int>(j);
        }
    }
    ResidualNorms norms = sums;
    evaluate_coupling_rows(model, ws, norms);
    lin.rows_epoch = state.epoch();
    lin.rows_phase = phase;
    ws.targets_evaluated = weights.include_targets && !state.targets().empty();
    if (ws.targets_evaluated) evaluate_target_rows(state, ws, weights.target, norms);
    return norms;
}

namespace {

// One joint's J^T W J on its `Rows` rows (the rest of the block is zero): the products shrink with
// the row count, and summing fewer zero terms leaves every bit of the result as it was.
template <int Rows>
void add_joint_normal_blocks(const JointRows& rows, Mat6* diagonal_a, Mat6* diagonal_b, Mat6* off_diagonal, bool transposed) {
    // J^T held column-major, so each product runs down contiguous columns (Eigen vectorises along them).
    const Eigen::Matrix<double, 6, Rows> ta = rows.block.jac_a.topRows<Rows>().transpose();
    const Eigen::Matrix<double, 6, Rows> tb = rows.block.jac_b.topRows<Rows>().transpose();
    const auto w = rows.weight.head<Rows>();
    const Eigen::Matrix<double, Rows, 6> wa = w.asDiagonal() * rows.block.jac_a.topRows<Rows>();
    const Eigen::Matrix<double, Rows, 6> wb = w.asDiagonal() * rows.block.jac_b.topRows<Rows>();
    if (diagonal_a) diagonal_a->noalias() += ta * wa;
    if (diagonal_b) diagonal_b->noalias() += tb * wb;
    if (off_diagonal) {
        if (transposed)
            off_diagonal->noalias() += tb * wa;
        else
            off_diagonal->noalias() += ta * wb;
    }
}

using AddNormalBlocks = void (*)(const JointRows&, Mat6*, Mat6*, Mat6*, bool);
constexpr AddNormalBlocks kAddNormalBlocks[kMaxJointRows + 1] = {nullptr,
                                                                 add_joint_normal_blocks<1>,
                                                                 add_joint_normal_blocks<2>,
                                                                 add_joint_normal_blocks<3>,
                                                                 add_joint_normal_blocks<4>,
                                                                 add_joint_normal_blocks<5>,
                                                                 add_joint_normal_blocks<6>};
static_assert(kMaxJointRows == 6, "one specialisation per row count");

}  // namespace

void assemble_normal_equations(const Model& model, const State& state, SolverWorkspace& ws) {
    for (Mat6& d : ws.diagonal) d.setZero();
    for (Mat6& o : ws.off_diagonal) o.setZero();
    for (size_t t = 0; t < ws.active_target_count(state); ++t) {
        const TargetRows& rows = ws.linearization.target_rows[t];
        ws.diagonal[rows.block].noalias() += rows.weight * (rows.jacobian.transpose() * rows.jacobian);
    }
    const size_t joint_count = model.joints().size();
    for (size_t j = 0; j < joint_count; ++j) {
        const JointRows& rows = ws.linearization.rows[j];
        if (rows.block.count == 0) continue;
        const int a = ws.joint_block_a[j], b = ws.joint_block_b[j], off = ws.joint_off_block[j];
        kAddNormalBlocks[rows.block.count](rows, a >= 0 ? &ws.diagonal[a] : nullptr, b >= 0 ? &ws.diagonal[b] : nullptr,
                                           off >= 0 ? &ws.off_diagonal[off] : nullptr, ws.joint_off_transposed[j] != 0);
    }
    // A zero-residual row per coordinate of each floating group's first body: the group's rigid motion
    // changes no other row, so the step that meets the rows with that body still exists and is the one
    // taken, whatever this weight.
    add_coupling_normal_blocks(ws);
    for (int block : ws.floating_root_blocks) ws.diagonal[block].diagonal().array() += 1.0;
}

void assemble_gradient(const Model& model, const State& state, SolverWorkspace& ws) {
    ws.gradient.setZero();
    for (size_t t = 0; t < ws.active_target_count(state); ++t) {
        const TargetRows& rows = ws.linearization.target_rows[t];
        ws.gradient.segment<6>(6 * rows.block).noalias() += rows.weight * (rows.jacobian.transpose() * rows.residual);
    }
    const size_t joint_count = model.joints().size();
    for (size_t j = 0; j < joint_count; ++j) {
        const JointRows& rows = ws.linearization.rows[j];
        const Eigen::Matrix<double, kMaxJointRows, 1> wr = rows.weight.cwiseProduct(rows.block.residual);
        const int a = ws.joint_block_a[j];
        const int b = ws.joint_block_b[j];
        if (a >= 0) ws.gradient.segment<6>(6 * a).noalias() += rows.block.jac_a.transpose() * wr;
        if (b >= 0) ws.gradient.segment<6>(6 * b).noalias() += rows.block.jac_b.transpose() * wr;
    }
    add_coupling_gradient(ws);
}

double normal_quadratic_form(const SolverWorkspace& ws, const Eigen::VectorXd& v) {
    double sum = 0.0;
    for (size_t b = 0; b < ws.diagonal.size(); ++b) {
        const auto vb = v.segment<6>(6 * static_cast<Eigen::Index>(b));
        sum += vb.dot(ws.diagonal[b] * vb);
    }
    const auto& pairs = ws.pattern.off_diagonal;
    for (size_t k = 0; k < pairs.size(); ++k) {
        sum += 2.0 * v.segment<6>(6 * pairs[k].first).dot(ws.off_diagonal[k] * v.segment<6>(6 * pairs[k].second));
    }
    return std::max(0.0, sum);
}

void assemble_drive_change_gradient(SolverWorkspace& ws, const std::vector<double>& targets) {
    ws.gradient.setZero();
    const size_t joint_count = ws.linearization.rows.size();
    for (size_t j = 0; j < joint_count; ++j) {
        const JointRows& rows = ws.linearization.rows[j];
        for (int e = 0; e < rows.extra_count; ++e) {
            if (rows.extra[e] != ExtraRow::Drive) continue;
            const int k = rows.structural + e, slot = rows.extra_slot[e];
            const double change = rows.weight(k) * rows.extra_scale[e] * (ws.step_target[slot] - targets[slot]);
            const int a = ws.joint_block_a[j], b = ws.joint_block_b[j];
            if (a >= 0) ws.gradient.segment<6>(6 * a).noalias() += change * rows.block.jac_a.row(k).transpose();
            if (b >= 0) ws.gradient.segment<6>(6 * b).noalias() += change * rows.block.jac_b.row(k).transpose();
        }
    }
}

}  // namespace kj
