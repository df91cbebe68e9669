#include "joint_readout.hpp"

#include "../joints/joint_type.hpp"
#include "../math/portable_math.hpp"
#include "../model/joint_values.hpp"

#include <algorithm>
#include <cmath>

namespace kj {

JointReadout read_joint(const Model& model, const State& state, int joint, double length_scale) {
    const Joint& j = model.joints()[joint];
    const Frame a = state.frame(j.spec.body_a), b = state.frame(j.spec.body_b);
    JointReadout r;
    r.anchor_a = a.rotation * j.geometry.anchor_a + a.position;
    r.anchor_b = b.rotation * j.geometry.anchor_b + b.position;
    r.axis_a = a.rotation * j.geometry.axis_a;
    r.axis_b = b.rotation * j.geometry.axis_b;
    r.axes_angle_rad = portable::atan2(r.axis_a.cross(r.axis_b).norm(), r.axis_a.dot(r.axis_b));
    // The joint's own rows, measured as the solve's report measures all of them together.
    RowBlock rows;
    joint_type_ops(j.spec.type).structure(j.geometry, a, b, length_scale, rows);
    double position_sq = 0.0, misalignment_sq = 0.0;
    for (int k = 0; k < rows.count; ++k) {
        const double square = rows.residual(k) * rows.residual(k);
        (((rows.angular >> k) & 1u) ? misalignment_sq : position_sq) += square;
    }
    r.residual_mm = std::sqrt(position_sq);
    r.residual_rad = portable::asin(std::min(1.0, std::sqrt(misalignment_sq) / length_scale));
    const double tolerance = solve_tolerance_mm(model.settings(), length_scale);
    r.open = r.residual_mm > tolerance || std::sqrt(misalignment_sq) > tolerance;
    r.coordinate_count = joint_coordinates(model, state, joint, r.coordinates);
    return r;
}

}  // namespace kj
