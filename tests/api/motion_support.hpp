// Helpers of the velocity and acceleration suites: solves and read-outs through the C ABI, and the
// motion of a mechanism at a time of a drive trajectory q(t) = q0 + w t + a t^2 / 2 (the second
// method the accelerations are checked against: velocities differenced along it).
#pragma once

#include "support.hpp"

#include <algorithm>
#include <vector>

namespace kjtest {

inline kj_velocity_report solve_velocities(kj_mechanism_id m, const std::vector<double>& rates) {
    kj_velocity_report r{};
    r.struct_size = sizeof r;
    EXPECT_EQ(kj_mechanism_solve_velocities(m, rates.data(), static_cast<int32_t>(rates.size()), &r), KJ_OK) << kj_last_error_message();
    return r;
}

inline kj_velocity_report solve_accelerations(kj_mechanism_id m, const std::vector<double>& accelerations) {
    kj_velocity_report r{};
    r.struct_size = sizeof r;
    EXPECT_EQ(kj_mechanism_solve_accelerations(m, accelerations.data(), static_cast<int32_t>(accelerations.size()), &r), KJ_OK)
        << kj_last_error_message();
    return r;
}

inline kj_twist twist_of(kj_mechanism_id m, int32_t body) {
    kj_twist t{};
    EXPECT_EQ(kj_body_get_velocity(m, body, &t), KJ_OK) << kj_last_error_message();
    return t;
}

inline kj_twist acceleration_of(kj_mechanism_id m, int32_t body) {
    kj_twist t{};
    EXPECT_EQ(kj_body_get_acceleration(m, body, &t), KJ_OK) << kj_last_error_message();
    return t;
}

inline double rate_of(kj_mechanism_id m, int32_t joint) {
    double rate = NAN;
    EXPECT_EQ(kj_joint_get_rate(m, joint, &rate), KJ_OK) << kj_last_error_message();
    return rate;
}

inline double joint_acceleration_of(kj_mechanism_id m, int32_t joint) {
    double acceleration = NAN;
    EXPECT_EQ(kj_joint_get_acceleration(m, joint, &acceleration), KJ_OK) << kj_last_error_message();
    return acceleration;
}

// A coordinate of a joint the motion reads: -1 its value, else a scalar coordinate.
struct Coordinate {
    int32_t joint = 0;
    int32_t coordinate = -1;
};

// Every body's twist (linear mm/s or mm/s^2, angular deg/s or deg/s^2) and the coordinates' rates.
struct Motion {
    std::vector<Vec3> linear, angular;
    std::vector<double> coordinates;
};

inline Motion operator-(const Motion& a, const Motion& b) {
    Motion out = a;
    for (size_t k = 0; k < out.linear.size(); ++k) {
        out.linear[k] -= b.linear[k];
        out.angular[k] -= b.angular[k];
    }
    for (size_t k = 0; k < out.coordinates.size(); ++k) out.coordinates[k] -= b.coordinates[k];
    return out;
}

inline Motion scaled(Motion m, double factor) {
    for (Vec3& v : m.linear) v *= factor;
    for (Vec3& v : m.angular) v *= factor;
    for (double& c : m.coordinates) c *= factor;
    return m;
}

// The drives of `drives` (deg or mm) at time t of q0 + w t + a t^2 / 2, solved, and the
// velocities at the rates w + a t read back; false where a solve does not close or the rates are not met.
inline bool motion_at(kj_mechanism_id m, const std::vector<Coordinate>& drives, const std::vector<double>& q0, const std::vector<double>& w,
                      const std::vector<double>& a, double t, const std::vector<Coordinate>& read, Motion& out) {
    std::vector<double> rates;
    for (size_t d = 0; d < drives.size(); ++d) {
        const double q = q0[d] + w[d] * t + 0.5 * a[d] * t * t;
        const kj_status status = drives[d].coordinate < 0 ? kj_joint_set_drive(m, drives[d].joint, q)
                                                          : kj_joint_set_coordinate_drive(m, drives[d].joint, drives[d].coordinate, q);
        if (status != KJ_OK) return false;
        rates.push_back(w[d] + a[d] * t);
    }
    if (!solve(m).converged || solve_velocities(m, rates).met != 1) return false;
    int32_t bodies = 0;
    kj_mechanism_body_count(m, &bodies);
    std::vector<kj_twist> twists(bodies);
    if (kj_mechanism_get_body_velocities(m, twists.data(), bodies, &bodies) != KJ_OK) return false;
    out = Motion{};
    for (const kj_twist& twist : twists) {
        out.linear.push_back(to_eigen(twist.linear));
        out.angular.push_back(to_eigen(twist.angular));
    }
    for (const Coordinate& c : read) {
        double rate = NAN;
        const kj_status status =
            c.coordinate < 0 ? kj_joint_get_rate(m, c.joint, &rate) : kj_joint_get_coordinate_rate(m, c.joint, c.coordinate, &rate);
        if (status != KJ_OK) return false;
        out.coordinates.push_back(rate);
    }
    return true;
}

// The accelerations the library gives at t = 0 of that trajectory, in the same layout.
inline bool accelerations_at_start(kj_mechanism_id m, const std::vector<Coordinate>& drives, const std::vector<double>& q0,
                                   const std::vector<double>& w, const std::vector<double>& a, const std::vector<Coordinate>& read,
                                   Motion& out) {
    Motion velocities;
    if (!motion_at(m, drives, q0, w, a, 0.0, read, velocities)) return false;
    if (solve_accelerations(m, a).met != 1) return false;
    int32_t bodies = 0;
    kj_mechanism_body_count(m, &bodies);
    std::vector<kj_twist> twists(bodies);
    if (kj_mechanism_get_body_accelerations(m, twists.data(), bodies, &bodies) != KJ_OK) return false;
    out = Motion{};
    for (const kj_twist& twist : twists) {
        out.linear.push_back(to_eigen(twist.linear));
        out.angular.push_back(to_eigen(twist.angular));
    }
    for (const Coordinate& c : read) {
        double value = NAN;
        const kj_status status = c.coordinate < 0 ? kj_joint_get_acceleration(m, c.joint, &value)
                                                  : kj_joint_get_coordinate_acceleration(m, c.joint, c.coordinate, &value);
        if (status != KJ_OK) return false;
        out.coordinates.push_back(value);
    }
    return true;
}

// Central differences of the velocities along the trajectory with step h: the accelerations at t = 0.
inline bool differenced_accelerations(kj_mechanism_id m, const std::vector<Coordinate>& drives, const std::vector<double>& q0,
                                      const std::vector<double>& w, const std::vector<double>& a, double h,
                                      const std::vector<Coordinate>& read, Motion& out) {
    Motion before, after;
    if (!motion_at(m, drives, q0, w, a, -h, read, before) || !motion_at(m, drives, q0, w, a, h, read, after)) return false;
    out = scaled(after - before, 1.0 / (2.0 * h));
    return true;
}

}  // namespace kjtest
