// The reference four-bar in closed form: Freudenstein's equation for the rocker, and the loop
// equation differentiated once for the angular velocities and twice for the angular accelerations
// (the independent references of the tests).
#pragma once

#include "support.hpp"

#include <complex>

namespace kjtest {

// Freudenstein: A tan^2(t4/2) + B tan(t4/2) + C = 0 for crank angle t2; `sign` picks the branch.
inline double freudenstein_rocker_deg(double crank_deg, double sign) {
    const double a = KJREF_FOURBAR_CRANK, b = KJREF_FOURBAR_COUPLER, c = KJREF_FOURBAR_ROCKER, d = KJREF_FOURBAR_GROUND;
    const double t2 = crank_deg * kDeg;
    const double k1 = d / a, k2 = d / c, k3 = (a * a - b * b + c * c + d * d) / (2 * a * c);
    const double A = std::cos(t2) - k1 - k2 * std::cos(t2) + k3;
    const double B = -2 * std::sin(t2);
    const double C = k1 - (k2 + 1) * std::cos(t2) + k3;
    return 2 * std::atan2(-B + sign * std::sqrt(B * B - 4 * A * C), 2 * A) / kDeg;
}

// The Freudenstein root that the assembled pose of this branch is on.
inline double branch_sign(double assembled_rocker_deg) {
    const double plus = std::abs(wrap_deg(freudenstein_rocker_deg(60.0, 1.0) - assembled_rocker_deg));
    const double minus = std::abs(wrap_deg(freudenstein_rocker_deg(60.0, -1.0) - assembled_rocker_deg));
    return plus < minus ? 1.0 : -1.0;
}

// The coupler's absolute angle (rad) for crank angle t2 and rocker angle t4 (rad): from the crank
// pin A = a (cos t2, sin t2) to the rocker pin B = O4 + c (cos t4, sin t4).
inline double fourbar_coupler_angle(double t2, double t4) {
    const double bx = KJREF_FOURBAR_GROUND + KJREF_FOURBAR_ROCKER * std::cos(t4) - KJREF_FOURBAR_CRANK * std::cos(t2);
    const double by = KJREF_FOURBAR_ROCKER * std::sin(t4) - KJREF_FOURBAR_CRANK * std::sin(t2);
    return std::atan2(by, bx);
}

// The loop a e^(i t2) + b e^(i t3) = d + c e^(i t4) differentiated: the coupler's and the rocker's
// angular velocities for the crank's w2 (any unit; angles in rad).
inline double fourbar_coupler_rate(double t2, double t3, double t4, double w2) {
    return KJREF_FOURBAR_CRANK * w2 * std::sin(t4 - t2) / (KJREF_FOURBAR_COUPLER * std::sin(t3 - t4));
}
inline double fourbar_rocker_rate(double t2, double t3, double t4, double w2) {
    return KJREF_FOURBAR_CRANK * w2 * std::sin(t2 - t3) / (KJREF_FOURBAR_ROCKER * std::sin(t4 - t3));
}

// The loop differentiated twice, each term x e^(i t) giving x (i a - w^2) e^(i t):
// i b a3 e^(i t3) - i c a4 e^(i t4) = R, R = a (w2^2 - i a2) e^(i t2) + b w3^2 e^(i t3) - c w4^2 e^(i t4);
// its real parts after multiplying by e^(-i t4) and by e^(-i t3) give the coupler's and the rocker's
// angular accelerations (rad/s^2 from rad/s and rad/s^2).
struct FourbarAccelerations {
    double coupler = 0.0, rocker = 0.0;
};
inline FourbarAccelerations fourbar_accelerations(double t2, double t3, double t4, double w2, double w3, double w4, double a2) {
    using C = std::complex<double>;
    const C i(0.0, 1.0);
    const double a = KJREF_FOURBAR_CRANK, b = KJREF_FOURBAR_COUPLER, c = KJREF_FOURBAR_ROCKER;
    const C r = a * (w2 * w2 - i * a2) * std::exp(i * t2) + b * w3 * w3 * std::exp(i * t3) - c * w4 * w4 * std::exp(i * t4);
    return FourbarAccelerations{-std::real(r * std::exp(-i * t4)) / (b * std::sin(t3 - t4)),
                                std::real(r * std::exp(-i * t3)) / (c * std::sin(t4 - t3))};
}

}  // namespace kjtest
