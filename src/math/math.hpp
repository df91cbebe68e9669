// Small rigid-body helpers shared by the joint constraint functions and the solver.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "portable_math.hpp"

#include <cmath>
#include <numbers>

namespace kj {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

struct Pose {
    Vec3 position = Vec3::Zero();
    Quat rotation = Quat::Identity();
};

// A body's world frame as the constraint functions need it: rotation as a matrix.
struct Frame {
    Vec3 position = Vec3::Zero();
    Mat3 rotation = Mat3::Identity();
};

inline Frame frame_of(const Pose& pose) { return Frame{pose.position, pose.rotation.toRotationMatrix()}; }

inline Mat3 skew(const Vec3& v) {
    Mat3 m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}

// Rotation by `angle` (rad) about the unit vector `axis`, as a quaternion; the portable sin and cos keep
// it the same on every platform (Eigen's AngleAxis would use the C runtime's).
inline Quat axis_angle(double angle, const Vec3& axis) {
    const portable::SinCos half = portable::sin_cos(0.5 * angle);
    return Quat(half.cos, half.sin * axis.x(), half.sin * axis.y(), half.sin * axis.z());
}

// Rotation by a world-frame rotation vector, as a quaternion (exact exponential map).
inline Quat quat_exp(const Vec3& rotation_vector) {
    const double angle = rotation_vector.norm();
    if (angle < 1e-12) {
        return Quat(1.0, 0.5 * rotation_vector.x(), 0.5 * rotation_vector.y(), 0.5 * rotation_vector.z()).normalized();
    }
    return axis_angle(angle, rotation_vector / angle);
}

// Rotation vector of a unit quaternion (inverse of quat_exp), angle in [0, pi].
inline Vec3 quat_log(Quat q) {
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const double s = q.vec().norm();
    if (s < 1e-12) return 2.0 * q.vec();
    return (2.0 * portable::atan2(s, q.w()) / s) * q.vec();
}

// Two unit vectors completing `axis` to a right-handed orthonormal basis, chosen deterministically.
inline void perpendicular_basis(const Vec3& axis, Vec3& u1, Vec3& u2) {
    const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    u1 = axis.cross(helper).normalized();
    u2 = axis.cross(u1);
}

inline double wrap_angle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

inline bool all_finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace kj
