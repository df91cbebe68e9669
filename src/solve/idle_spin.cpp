#include "idle_spin.hpp"

#include <algorithm>

namespace kj {

bool idle_spin(const Model& model, const SolverWorkspace& ws, int body, const std::vector<int>& joints, Eigen::Matrix<double, 6, 1>& spin) {
    if (joints.size() < 2) return false;
    const Frame& f = ws.linearization.frames[body];
    const auto anchor = [&](int j) {
        const Joint& joint = model.joints()[j];
        return Vec3(f.position + f.rotation * (joint.spec.body_a == body ? joint.geometry.anchor_a : joint.geometry.anchor_b));
    };
    const Vec3 first = anchor(joints[0]);
    Vec3 axis = Vec3::Zero();
    for (size_t k = 1; k < joints.size() && axis.norm() < 1e-9; ++k) axis = anchor(joints[k]) - first;
    if (axis.norm() < 1e-9) return false;
    axis.normalize();
    spin << -axis.cross(first - f.position), axis * ws.length_scale;
    double largest = 0.0;
    for (int j : joints) {
        const JointRows& rows = ws.linearization.rows[j];
        const auto& jac = model.joints()[j].spec.body_a == body ? rows.block.jac_a : rows.block.jac_b;
        largest = std::max(largest, (jac.topRows(rows.structural) * spin).cwiseAbs().maxCoeff());
    }
    return largest < 1e-9 * ws.length_scale;
}

}  // namespace kj
