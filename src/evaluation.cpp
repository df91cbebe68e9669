#include "evaluation.hpp"

#include <cmath>

namespace kj {

namespace {

// Continuous value of a drivable joint from its raw coordinate, near its last accepted value.
double continuous_value(const Joint& joint, double raw) {
    const double value = raw + joint.spec.value_at_assembly;
    if (joint.spec.type != JointType::Revolute) return value;
    return joint.state.value + wrap_angle(value - joint.state.value);
}

}  // namespace

ResidualNorms evaluate_rows(const Mechanism& m, SolverWorkspace& ws, double drive_weight) {
    const auto& bodies = m.bodies();
    for (size_t b = 0; b < bodies.size(); ++b) ws.frames[b] = frame_of(bodies[b].pose);
    const Frame ground;
    const double L = ws.length_scale;

    ResidualNorms norms;
    double worst = -1.0;
    const auto& joints = m.joints();
    for (size_t j = 0; j < joints.size(); ++j) {
        const Joint& joint = joints[j];
        const JointTypeOps& ops = joint_type_ops(joint.spec.type);
        const Frame& fa = joint.spec.body_a == kGround ? ground : ws.frames[joint.spec.body_a];
        const Frame& fb = joint.spec.body_b == kGround ? ground : ws.frames[joint.spec.body_b];
        JointRows& out = ws.rows[j];
        RowBlock& block = out.block;
        block.count = 0;
        block.residual.setZero();
        block.jac_a.setZero();
        block.jac_b.setZero();
        ops.structure(joint.geometry, fa, fb, L, block);
        out.structural = block.count;
        out.extra = ExtraRow::None;
        out.weight.setZero();
        out.weight.head(block.count).setOnes();

        if (ops.drivable) {
            JointValueRow value_row;
            ops.value_row(joint.geometry, fa, fb, L, value_row);
            out.value = continuous_value(joint, value_row.value);
            double target = 0.0;
            if (joint.state.driven) {
                out.extra = ExtraRow::Drive;
                target = ws.step_target[j];
            } else if (joint.state.limit_active) {
                out.extra = ExtraRow::Limit;
                target = joint.state.limit_bound;
            }
            if (out.extra != ExtraRow::None) {
                const int k = block.count++;
                block.residual(k) = value_row.row_scale * (out.value - target);
                block.jac_a.row(k) = value_row.jac_a;
                block.jac_b.row(k) = value_row.jac_b;
                out.weight(k) = out.extra == ExtraRow::Drive ? drive_weight : 1.0;
            }
        }

        double joint_worst = 0.0;
        for (int k = 0; k < block.count; ++k) {
            const double r = std::abs(block.residual(k));
            const bool is_drive = k >= out.structural && out.extra == ExtraRow::Drive;
            if (is_drive) {
                norms.drive = std::max(norms.drive, r);
            } else {
                norms.structural = std::max(norms.structural, r);
            }
            joint_worst = std::max(joint_worst, r);
            norms.cost += out.weight(k) * r * r;
        }
        if (joint_worst > worst) {
            worst = joint_worst;
            norms.worst_joint = static_cast<int>(j);
        }
    }
    return norms;
}

void assemble_normal_equations(const Mechanism& m, SolverWorkspace& ws) {
    for (Mat6& d : ws.diagonal) d.setZero();
    for (Mat6& o : ws.off_diagonal) o.setZero();
    const size_t joint_count = m.joints().size();
    for (size_t j = 0; j < joint_count; ++j) {
        const JointRows& rows = ws.rows[j];
        const auto& w = rows.weight;
        const Eigen::Matrix<double, kMaxJointRows, 6> wa = w.asDiagonal() * rows.block.jac_a;
        const Eigen::Matrix<double, kMaxJointRows, 6> wb = w.asDiagonal() * rows.block.jac_b;
        const int a = ws.joint_block_a[j];
        const int b = ws.joint_block_b[j];
        if (a >= 0) ws.diagonal[a].noalias() += rows.block.jac_a.transpose() * wa;
        if (b >= 0) ws.diagonal[b].noalias() += rows.block.jac_b.transpose() * wb;
        const int off = ws.joint_off_block[j];
        if (off >= 0) {
            if (ws.joint_off_transposed[j]) {
                ws.off_diagonal[off].noalias() += rows.block.jac_b.transpose() * wa;
            } else {
                ws.off_diagonal[off].noalias() += rows.block.jac_a.transpose() * wb;
            }
        }
    }
}

void assemble_gradient(const Mechanism& m, SolverWorkspace& ws) {
    ws.gradient.setZero();
    const size_t joint_count = m.joints().size();
    for (size_t j = 0; j < joint_count; ++j) {
        const JointRows& rows = ws.rows[j];
        const Eigen::Matrix<double, kMaxJointRows, 1> wr = rows.weight.cwiseProduct(rows.block.residual);
        const int a = ws.joint_block_a[j];
        const int b = ws.joint_block_b[j];
        if (a >= 0) ws.gradient.segment<6>(6 * a).noalias() += rows.block.jac_a.transpose() * wr;
        if (b >= 0) ws.gradient.segment<6>(6 * b).noalias() += rows.block.jac_b.transpose() * wr;
    }
}

}  // namespace kj
