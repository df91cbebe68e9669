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

// Every body's twist (`bodies`: kj_mechanism_get_body_velocities or ..._accelerations) and each
// coordinate's (`value` for a joint's value, `coordinate_value` for a scalar coordinate) into `out`.
inline bool read_motion(kj_mechanism_id m, kj_status (*bodies)(kj_mechanism_id, kj_twist*, int32_t, int32_t*),
                        kj_status (*value)(kj_mechanism_id, int32_t, double*),
                        kj_status (*coordinate_value)(kj_mechanism_id, int32_t, int32_t, double*), const std::vector<Coordinate>& read,
                        Motion& out) {
    int32_t count = 0;
    kj_mechanism_body_count(m, &count);
    std::vector<kj_twist> twists(count);
    if (bodies(m, twists.data(), count, &count) != KJ_OK) return false;
    out = Motion{};
    for (const kj_twist& twist : twists) {
        out.linear.push_back(to_eigen(twist.linear));
        out.angular.push_back(to_eigen(twist.angular));
    }
    for (const Coordinate& c : read) {
        double x = NAN;
        if ((c.coordinate < 0 ? value(m, c.joint, &x) : coordinate_value(m, c.joint, c.coordinate, &x)) != KJ_OK) return false;
        out.coordinates.push_back(x);
    }
    return true;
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
    return read_motion(m, kj_mechanism_get_body_velocities, kj_joint_get_rate, kj_joint_get_coordinate_rate, read, out);
}

// The accelerations the library gives at t = 0 of that trajectory, in the same layout.
inline bool accelerations_at_start(kj_mechanism_id m, const std::vector<Coordinate>& drives, const std::vector<double>& q0,
                                   const std::vector<double>& w, const std::vector<double>& a, const std::vector<Coordinate>& read,
                                   Motion& out) {
    Motion velocities;
    if (!motion_at(m, drives, q0, w, a, 0.0, read, velocities)) return false;
    if (solve_accelerations(m, a).met != 1) return false;
    return read_motion(m, kj_mechanism_get_body_accelerations, kj_joint_get_acceleration, kj_joint_get_coordinate_acceleration, read, out);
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

// The reference four-bar (branch 1) with its rocker limited 2 deg past where it was assembled and
// the crank turned until the rocker is held there; false if it never is.
inline bool hold_rocker_at_its_limit(kj_mechanism_id m, kjref_fourbar& fb) {
    if (kjref_build_fourbar(m, 1, &fb) != KJ_OK) return false;
    const double rocker = joint_value(m, fb.rocker_ground);
    if (kj_joint_set_limits(m, fb.rocker_ground, 1, rocker - 50.0, rocker + 2.0) != KJ_OK) return false;
    for (double crank = 60.0; crank <= 160.0; crank += 5.0) {
        kj_joint_set_drive(m, fb.ground_crank, crank);
        solve(m);
        kj_joint_state s{};
        s.struct_size = sizeof s;
        if (kj_joint_get_state(m, fb.rocker_ground, &s) == KJ_OK && s.limit_active != 0) return true;
    }
    return false;
}

}  // namespace kjtest
