// Spherical: point coincidence only; coordinates = rotation vector of B relative to A since assembly.
#include "rows.hpp"

#include <numbers>

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    g.anchor_a = spec.anchor_a;
    g.anchor_b = spec.anchor_b;
    g.relative_at_assembly = Quat(a.rotation.transpose() * b.rotation).normalized();
}

template <class Rows>
void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& out) {
    rows::point_coincidence(rows::anchor(a, g.anchor_a), rows::anchor(b, g.anchor_b), length_scale, out);
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[kMaxJointCoordinates]) {
    const Quat relative(a.rotation.transpose() * b.rotation);
    // Rotation since assembly, expressed in A's frame.
    const Vec3 v = quat_log(relative * g.relative_at_assembly.conjugate());
    out[0] = v.x();
    out[1] = v.y();
    out[2] = v.z();
    return 3;
}

// The value: the rotation angle since assembly.
double rotation_angle(const double c[3]) { return Vec3(c[0], c[1], c[2]).norm(); }

int motion_axes(const JointGeometry&, const Frame&, const Frame&, MotionAxis out[kMaxJointCoordinates]) {
    for (int k = 0; k < 3; ++k) out[k] = MotionAxis{true, Vec3::Unit(k)};
    return 3;
}

}  // namespace

extern const JointTypeOps kSphericalOps{.name = "spherical",
                                        .structural_rows = 3,
                                        .coordinate_count = 3,
                                        .coordinate = {{"rotation_x", Quantity::Angle, 0.5 * std::numbers::pi},
                                                       {"rotation_y", Quantity::Angle, 0.5 * std::numbers::pi},
                                                       {"rotation_z", Quantity::Angle, 0.5 * std::numbers::pi}},
                                        .uses_axis_a = false,
                                        .freeze = freeze,
                                        .structure = structure<RowBlock>,
                                        .moving_structure = structure<MovingRowBlock>,
                                        .coordinates = coordinates,
                                        .primary_value = rotation_angle,
                                        .motion_axes = motion_axes,
                                        .rotation_vector_coordinates = true,
                                        .aligned_rotation = rows::free_rotation,
                                        .scalar_coordinates = 0};

}  // namespace kj
