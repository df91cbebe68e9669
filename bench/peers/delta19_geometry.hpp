// delta19 of docs/reference-mechanisms.md in metres, for the peers (SI inside, as their users model it).
#pragma once

#include <array>
#include <cmath>

namespace kjbench::delta19 {

struct V3 {
    double x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline V3 normalized(V3 a) { return (1.0 / norm(a)) * a; }

constexpr double kBaseRadius = 0.200, kArm = 0.350, kRod = 0.800, kHalfSpacing = 0.040, kPlatformRadius = 0.060;
constexpr double kArmAngle = 30.0 * M_PI / 180.0;

struct Arm {
    V3 radial, tangential, motor, elbow, platform_point;
    V3 rod_top[2], rod_bottom[2];  // [a, b] = +h t, -h t
    V3 universal_second_axis;
};

struct Geometry {
    double platform_z = 0;
    std::array<Arm, 3> arms;
};

inline Geometry geometry() {
    Geometry g;
    const double reach = kBaseRadius + kArm * std::cos(kArmAngle) - kPlatformRadius;
    const double drop = kArm * std::sin(kArmAngle);
    g.platform_z = -drop - std::sqrt(kRod * kRod - reach * reach);
    for (int i = 0; i < 3; ++i) {
        const double phi = 2.0 * M_PI * i / 3.0;
        Arm& a = g.arms[i];
        a.radial = {std::cos(phi), std::sin(phi), 0};
        a.tangential = {-std::sin(phi), std::cos(phi), 0};
        a.motor = kBaseRadius * a.radial;
        a.elbow = a.motor + kArm * std::cos(kArmAngle) * a.radial + V3{0, 0, -drop};
        a.platform_point = V3{0, 0, g.platform_z} + kPlatformRadius * a.radial;
        for (int s = 0; s < 2; ++s) {
            const double sign = s == 0 ? 1.0 : -1.0;
            a.rod_top[s] = a.elbow + (sign * kHalfSpacing) * a.tangential;
            a.rod_bottom[s] = a.platform_point + (sign * kHalfSpacing) * a.tangential;
        }
        a.universal_second_axis = normalized(cross(a.tangential, a.platform_point - a.elbow));
    }
    return g;
}

// Joint targets of forward step k (radians), the trajectory of docs/reference-mechanisms.md.
inline void forward_targets(int k, double motors[3], double* tcp) {
    for (int i = 0; i < 3; ++i) motors[i] = 20.0 * M_PI / 180.0 * std::sin(2 * M_PI * k / 200.0 + 2 * M_PI * i / 3.0);
    *tcp = 90.0 * M_PI / 180.0 * std::sin(2 * M_PI * k / 400.0);
}

constexpr double kFixedUpdate = 0.02;  // s per trajectory step

}  // namespace kjbench::delta19
