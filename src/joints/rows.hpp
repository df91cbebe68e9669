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

// a_B - a_A = 0 (three rows).
inline void point_coincidence(const Anchor& a, const Anchor& b, double length_scale, RowBlock& out) {
    const int k = out.count;
    out.residual.segment<3>(k) = b.world - a.world;
    out.jac_a.block<3, 3>(k, 0) = -Mat3::Identity();
    out.jac_a.block<3, 3>(k, 3) = skew(a.lever) / length_scale;
    out.jac_b.block<3, 3>(k, 0) = Mat3::Identity();
    out.jac_b.block<3, 3>(k, 3) = -skew(b.lever) / length_scale;
    out.count += 3;
}

// L * (n_A . w_B) = 0 for an A-fixed direction n and a B-fixed direction w.
inline void direction_dot(const Vec3& n_a, const Vec3& w_b, double length_scale, RowBlock& out) {
    const int k = out.count;
    out.residual(k) = length_scale * n_a.dot(w_b);
    out.jac_a.row(k) << 0.0, 0.0, 0.0, n_a.cross(w_b).transpose();
    out.jac_b.row(k) << 0.0, 0.0, 0.0, w_b.cross(n_a).transpose();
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

inline void point_on_line(const Vec3& u_a, const Anchor& a, const Anchor& b, double length_scale, RowBlock& out) {
    Eigen::Matrix<double, 1, 6> ja, jb;
    const int k = out.count;
    out.residual(k) = separation_along(u_a, a, b, length_scale, ja, jb);
    out.jac_a.row(k) = ja;
    out.jac_b.row(k) = jb;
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

}  // namespace kj::rows
