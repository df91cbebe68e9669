// Closed-form Delta kinematics for delta19, the independent reference of the forward and inverse tests.
#pragma once

#include "support.hpp"

namespace kjtest {

struct DeltaGeometry {
    Vec3 u[3], t[3], motor[3];
};

inline DeltaGeometry geometry() {
    DeltaGeometry g;
    for (int i = 0; i < 3; ++i) {
        const double phi = 2 * M_PI * i / 3;
        g.u[i] = Vec3(std::cos(phi), std::sin(phi), 0);
        g.t[i] = Vec3(-std::sin(phi), std::cos(phi), 0);
        g.motor[i] = KJREF_DELTA_BASE_RADIUS * g.u[i];
    }
    return g;
}

// Elbow of arm i for motor angle q: the arm turns about t_i, so a positive q lowers it.
inline Vec3 elbow(const DeltaGeometry& g, int i, double q_deg) {
    const double angle = KJREF_DELTA_ARM_ANGLE_DEG * kDeg + q_deg * kDeg;
    return g.motor[i] + KJREF_DELTA_ARM_LENGTH * (std::cos(angle) * g.u[i] - std::sin(angle) * Vec3::UnitZ());
}

// Closed-form forward kinematics: the platform centre is the lower intersection of three spheres
// of radius Lr about E_i - rp u_i (the parallelograms keep the platform's orientation).
inline Vec3 delta_forward(const DeltaGeometry& g, const double q_deg[3]) {
    Vec3 s[3];
    for (int i = 0; i < 3; ++i) s[i] = elbow(g, i, q_deg[i]) - KJREF_DELTA_PLATFORM_RADIUS * g.u[i];
    const double r = KJREF_DELTA_ROD_LENGTH;
    const Vec3 ex = (s[1] - s[0]).normalized();
    const double d = (s[1] - s[0]).norm();
    const double i_ = ex.dot(s[2] - s[0]);
    const Vec3 ey = (s[2] - s[0] - i_ * ex).normalized();
    const Vec3 ez = ex.cross(ey);
    const double j_ = ey.dot(s[2] - s[0]);
    const double x = d / 2;
    const double y = (i_ * i_ + j_ * j_) / (2 * j_) - (i_ / j_) * x;
    const double z = std::sqrt(r * r - x * x - y * y);
    const Vec3 a = s[0] + x * ex + y * ey + z * ez, b = s[0] + x * ex + y * ey - z * ez;
    return a.z() < b.z() ? a : b;
}

// Closed-form inverse kinematics: arm i's motor angle (deg) that puts the platform centre at c.
// |E_i(a) - S| = Lr with S = c + rp u_i: in the arm's plane dx cos a - dz sin a = K, on the assembled elbow branch.
inline double delta_inverse_deg(const DeltaGeometry& g, int i, const Vec3& c) {
    const double La = KJREF_DELTA_ARM_LENGTH, Lr = KJREF_DELTA_ROD_LENGTH;
    const Vec3 d = c + KJREF_DELTA_PLATFORM_RADIUS * g.u[i] - g.motor[i];
    const double dx = d.dot(g.u[i]), dz = d.z();
    const double K = (La * La + d.squaredNorm() - Lr * Lr) / (2 * La);
    const double R = std::hypot(dx, dz), phi = std::atan2(dz, dx);
    const double alpha = KJREF_DELTA_ARM_ANGLE_DEG * kDeg;
    const double a1 = -phi + std::acos(K / R), a2 = -phi - std::acos(K / R);
    const double a = std::abs(std::remainder(a1 - alpha, 2 * M_PI)) < std::abs(std::remainder(a2 - alpha, 2 * M_PI)) ? a1 : a2;
    return std::remainder(a - alpha, 2 * M_PI) / kDeg;
}

// The Delta's Jacobian at platform centre p and motor angles q (deg): each rod's direction
// s_i = p + rp u_i - E_i is normal to the rod's motion, so s_i . p' = s_i . dE_i/dq_i q_i'. Rows s_i
// in `jx`, and the per-degree factors s_i . dE_i/dq_i in `d`: jx p' = diag(d) q'.
struct DeltaJacobian {
    Eigen::Matrix3d jx;
    Vec3 d;
};
inline DeltaJacobian delta_jacobian(const DeltaGeometry& g, const Vec3& p, const double q_deg[3]) {
    DeltaJacobian j;
    for (int i = 0; i < 3; ++i) {
        const Vec3 s = p + KJREF_DELTA_PLATFORM_RADIUS * g.u[i] - elbow(g, i, q_deg[i]);
        const double angle = (KJREF_DELTA_ARM_ANGLE_DEG + q_deg[i]) * kDeg;
        j.jx.row(i) = s.transpose();
        j.d(i) = s.dot(KJREF_DELTA_ARM_LENGTH * (-std::sin(angle) * g.u[i] - std::cos(angle) * Vec3::UnitZ()) * kDeg);
    }
    return j;
}

}  // namespace kjtest
