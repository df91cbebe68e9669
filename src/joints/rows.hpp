// Row builders shared by the joint types (docs/solver-design.md, "Rows per joint").
#pragma once

#include "joint_type.hpp"

namespace kj::rows {

// World anchor of a body-fixed point and its lever arm r = R s.
struct Anchor {
    Vec3 lever;
    Vec3 world;
};

inline Anchor anchor(const Frame& f, const Vec3& local) {
    const Vec3 lever = f.rotation * local;
    return Anchor{lever, f.position + lever};
}

// Velocity products (MovingRowBlock): second time derivatives as the bodies move with their
// velocities and no acceleration (joints/velocity_products.cpp).
// d = a_B - a_A: its rate, and its second derivative.
Vec3 separation_rate(const RowMotion& m, const Anchor& a, const Anchor& b);
Vec3 separation_product(const RowMotion& m, const Anchor& a, const Anchor& b);
// Of d . u for an A-fixed direction u.
double separation_along_product(const RowMotion& m, const Vec3& u_a, const Anchor& a, const Anchor& b);
// Of L * (n_A . w_B).
double direction_dot_product(const RowMotion& m, const Vec3& n_a, const Vec3& w_b, double length_scale);
// Of turn_about_axis (rad/s^2), exact at any pose.
double turn_product(const JointGeometry& g, const Frame& a, const Frame& b, const RowMotion& m);

// a_B - a_A = 0 (three rows).
// (The templates write through a RowBlock& so that Eigen's member templates need no `template`.)
template <class Rows>
inline void point_coincidence(const Anchor& a, const Anchor& b, double length_scale, Rows& rows) {
    RowBlock& out = rows;
    const int k = out.count;
    out.residual.segment<3>(k) = b.world - a.world;
    out.jac_a.block<3, 3>(k, 0) = -Mat3::Identity();
    out.jac_a.block<3, 3>(k, 3) = skew(a.lever) / length_scale;
    out.jac_b.block<3, 3>(k, 0) = Mat3::Identity();
    out.jac_b.block<3, 3>(k, 3) = -skew(b.lever) / length_scale;
    if constexpr (kMovingRows<Rows>) rows.velocity_product.segment(k, 3) = separation_product(rows.motion, a, b);
    out.count += 3;
}

// L * (n_A . w_B) = 0 for an A-fixed direction n and a B-fixed direction w.
template <class Rows>
inline void direction_dot(const Vec3& n_a, const Vec3& w_b, double length_scale, Rows& rows) {
    RowBlock& out = rows;
    const int k = out.count;
    out.residual(k) = length_scale * n_a.dot(w_b);
    out.jac_a.row(k) << 0.0, 0.0, 0.0, n_a.cross(w_b).transpose();
    out.jac_b.row(k) << 0.0, 0.0, 0.0, w_b.cross(n_a).transpose();
    if constexpr (kMovingRows<Rows>) rows.velocity_product(k) = direction_dot_product(rows.motion, n_a, w_b, length_scale);
    out.angular |= 1u << k;
    out.count += 1;
}

// (a_B - a_A) . u = target for an A-fixed direction u; Jacobian returned through the two rows.
inline double separation_along(const Vec3& u_a, const Anchor& a, const Anchor& b, double length_scale, Eigen::Matrix<double, 1, 6>& jac_a,
                               Eigen::Matrix<double, 1, 6>& jac_b) {
    const Vec3 d = b.world - a.world;
    jac_a << -u_a.transpose(), (u_a.cross(d) - a.lever.cross(u_a)).transpose() / length_scale;
    jac_b << u_a.transpose(), b.lever.cross(u_a).transpose() / length_scale;
    return d.dot(u_a);
}

template <class Rows>
inline void point_on_line(const Vec3& u_a, const Anchor& a, const Anchor& b, double length_scale, Rows& rows) {
    RowBlock& out = rows;
    Eigen::Matrix<double, 1, 6> ja, jb;
    const int k = out.count;
    out.residual(k) = separation_along(u_a, a, b, length_scale, ja, jb);
    out.jac_a.row(k) = ja;
    out.jac_b.row(k) = jb;
    if constexpr (kMovingRows<Rows>) rows.velocity_product(k) = separation_along_product(rows.motion, u_a, a, b);
    out.count += 1;
}

// Rotation taking unit vector `from` to unit vector `to` (a half turn when they are opposite).
inline Quat aligning(const Vec3& from, const Vec3& to) { return Quat::FromTwoVectors(from, to); }

// Signed angle from u to v about unit axis n.
inline double angle_about(const Vec3& n, const Vec3& u, const Vec3& v) { return portable::atan2(u.cross(v).dot(n), u.dot(v)); }

// B-local copies of A's perpendicular pair at assembly, made exactly perpendicular to B's axis.
inline void freeze_axis_pair(const Frame& a, const Frame& b, JointGeometry& g) {
    const Mat3 a_to_b = b.rotation.transpose() * a.rotation;
    const Vec3 c1 = a_to_b * g.perp_a1;
    g.perp_b1 = (c1 - c1.dot(g.axis_b) * g.axis_b).normalized();
    g.perp_b2 = g.axis_b.cross(g.perp_b1);
}

// Axis A normalised, its perpendicular pair, and axis B (given, or as assembled).
inline void freeze_axes(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    g.anchor_a = spec.anchor_a;
    g.anchor_b = spec.anchor_b;
    g.axis_a = spec.axis_a.normalized();
    perpendicular_basis(g.axis_a, g.perp_a1, g.perp_a2);
    if (spec.axis_b.squaredNorm() > 0.0) {
        g.axis_b = spec.axis_b.normalized();
    } else {
        g.axis_b = b.rotation.transpose() * (a.rotation * g.axis_a);
    }
    g.relative_at_assembly = Quat(a.rotation.transpose() * b.rotation).normalized();
}

// L * (n_A . w_B) = 0 for B's two frozen perpendiculars: B's axis stays on A's (two rows).
template <class Rows>
inline void axis_alignment(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Rows& out) {
    const Vec3 n = a.rotation * g.axis_a;
    direction_dot(n, b.rotation * g.perp_b1, length_scale, out);
    direction_dot(n, b.rotation * g.perp_b2, length_scale, out);
}

// The turn of B about A's axis since assembly (rad, wrapped), with the axes aligned.
inline double turn_about_axis(const JointGeometry& g, const Frame& a, const Frame& b) {
    return angle_about(a.rotation * g.axis_a, a.rotation * g.perp_a1, b.rotation * g.perp_b1);
}

// B's axis on A's line through A's anchor: axis alignment and B's anchor on the line (four rows).
template <class Rows>
inline void axis_on_line(const JointGeometry& g, const Frame& a, const Frame& b, const Anchor& anchor_a, const Anchor& anchor_b,
                         double length_scale, Rows& out) {
    axis_alignment(g, a, b, length_scale, out);
    point_on_line(a.rotation * g.perp_a1, anchor_a, anchor_b, length_scale, out);
    point_on_line(a.rotation * g.perp_a2, anchor_a, anchor_b, length_scale, out);
}

// The gradients of turn_about_axis by A's and B's small rotations, exact at any pose (the value row's
// n is exact only while the axes are aligned): with u, v, n as there, s = (u x v) . n, c = u . v.
inline void turn_gradients(const JointGeometry& g, const Frame& a, const Frame& b, Vec3& by_a, Vec3& by_b) {
    const Vec3 n = a.rotation * g.axis_a;
    const Vec3 u = a.rotation * g.perp_a1;
    const Vec3 v = b.rotation * g.perp_b1;
    const Vec3 uv = u.cross(v);
    const double s = uv.dot(n), c = u.dot(v);
    const double inverse = 1.0 / (s * s + c * c);
    by_b = inverse * (c * v.cross(n.cross(u)) + s * uv);
    by_a = inverse * (c * (u.cross(v.cross(n)) + n.cross(uv)) - s * uv);
}

// The turn as a joint value and its row: exact while the axes are aligned, which the structural rows keep.
template <class Row>
inline void turn_value_row(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Row& row) {
    JointValueRow& out = row;
    const Vec3 n = a.rotation * g.axis_a;
    out.value = turn_about_axis(g, a, b);
    out.row_scale = length_scale;
    out.jac_a << 0.0, 0.0, 0.0, -n.transpose();
    out.jac_b << 0.0, 0.0, 0.0, n.transpose();
    if constexpr (kMovingRows<Row>) row.velocity_product = length_scale * turn_product(g, a, b, row.motion);
}

// The separation of the anchors along an A-fixed direction (world), less its value at assembly.
inline double slide_along(const Vec3& u_world, const JointGeometry& g, const Frame& a, const Frame& b, double at_assembly) {
    return (anchor(b, g.anchor_b).world - anchor(a, g.anchor_a).world).dot(u_world) - at_assembly;
}

// The slide along an A-fixed direction as a coordinate and its row (mm, exact at any pose).
template <class Row>
inline void slide_row(const Vec3& u_world, const JointGeometry& g, const Frame& a, const Frame& b, double at_assembly, double length_scale,
                      Row& row) {
    JointValueRow& out = row;
    const Anchor anchor_a = anchor(a, g.anchor_a), anchor_b = anchor(b, g.anchor_b);
    out.value = separation_along(u_world, anchor_a, anchor_b, length_scale, out.jac_a, out.jac_b) - at_assembly;
    out.row_scale = 1.0;
    if constexpr (kMovingRows<Row>) row.velocity_product = separation_along_product(row.motion, u_world, anchor_a, anchor_b);
}

// The slide along A's axis since assembly as a value and its row (prismatic, point-on-line, cylindrical).
template <class Row>
inline void axis_slide_row(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, Row& out) {
    slide_row(a.rotation * g.axis_a, g, a, b, g.offset_at_assembly, length_scale, out);
}

// The moving body turned so that B's axis lies on A's, the least turn.
inline Quat axis_aligned_rotation(const JointGeometry& g, const Frame& a, const Frame& b, bool moving_is_b, const Quat& moving_rotation) {
    const Vec3 na = a.rotation * g.axis_a;
    const Vec3 nb = b.rotation * g.axis_b;
    return ((moving_is_b ? aligning(nb, na) : aligning(na, nb)) * moving_rotation).normalized();
}

// B's rotation relative to A since assembly, as a rotation vector in A's frame (three coordinates).
inline void rotation_since_assembly(const JointGeometry& g, const Frame& a, const Frame& b, double* out) {
    const Vec3 v = quat_log(Quat(a.rotation.transpose() * b.rotation) * g.relative_at_assembly.conjugate());
    out[0] = v.x();
    out[1] = v.y();
    out[2] = v.z();
}

// Any rotation of the moving body holds the joint: it keeps its own.
inline Quat free_rotation(const JointGeometry&, const Frame&, const Frame&, bool, const Quat& moving_rotation) {
    return moving_rotation.normalized();
}

// Three rotations of B about its own anchor: B turns freely where its point is held.
inline void free_turns_about_anchor_b(MotionAxis* out) {
    for (int k = 0; k < 3; ++k) out[k] = MotionAxis{true, Vec3::Unit(k), 0.0, true};
}

}  // namespace kj::rows
