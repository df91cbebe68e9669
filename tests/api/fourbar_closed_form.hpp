// The reference four-bar in closed form: Freudenstein's equation for the rocker, and the loop
// equation differentiated for the angular velocities (the independent references of the tests).
#pragma once

#include "support.hpp"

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

}  // namespace kjtest
