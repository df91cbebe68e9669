// Velocities and accelerations through the C ABI (docs/motion.md): solved from the active
// coordinates' rates and accelerations, then read back per body, per point and per joint coordinate.
#include "convert.hpp"
#include "output.hpp"

#include "../src/model/input_checks.hpp"
#include "../src/motion/acceleration.hpp"
#include "../src/motion/velocity.hpp"

#include <string>

using namespace kj;
using namespace kj::api;

namespace {

// The velocities of the state as it is, or a refusal that says why there are none.
const Velocities& current_velocities(const Mechanism& m) {
    const Velocities& v = m.state().velocities();
    if (v.of_epoch != m.state().epoch()) {
        throw ApiError(KJ_ERROR_INVALID_STATE, v.bodies.empty() ? "no velocities yet: kj_mechanism_solve_velocities first"
                                                                : "the velocities are of an earlier state (the mechanism changed since): "
                                                                  "kj_mechanism_solve_velocities again");
    }
    return v;
}

// The accelerations of the state as it is, or a refusal that says why there are none.
const Accelerations& current_accelerations(const Mechanism& m) {
    const Accelerations& a = m.state().accelerations();
    if (a.of_epoch != m.state().epoch()) {
        throw ApiError(KJ_ERROR_INVALID_STATE, a.bodies.empty() ? "no accelerations yet: kj_mechanism_solve_accelerations first"
                                                                : "the accelerations are of an earlier state or other velocities: "
                                                                  "kj_mechanism_solve_accelerations again");
    }
    return a;
}

kj_twist twist_in_abi_units(const Eigen::Matrix<double, 6, 1>& twist) {
    return kj_twist{to_abi(Vec3(twist.head<3>())), to_abi(Vec3(twist.tail<3>() * kDegPerRad))};
}

// A Jacobian of `rows` rows into the caller's buffer, or its column count alone.
void write_jacobian(kj_mechanism_id mechanism, int32_t body, const kj_vec3* local_point, size_t rows, double* jacobian, int32_t capacity,
                    int32_t* out_columns) {
    Entry& e = lookup(mechanism);
    Mechanism& m = e.mechanism;
    require_body_index(m, body);
    const size_t columns = active_count(m.state());
    if (jacobian == nullptr) {
        require_pointer(out_columns, "out_columns (jacobian is NULL, so only the columns can be returned)");
        *out_columns = static_cast<int32_t>(columns);
        return;
    }
    require_capacity(capacity, rows * columns, "jacobian");
    Vec3 point = Vec3::Zero();
    if (local_point) {
        point = to_core(*local_point);
        require_finite(point, "local_point");
    }
    drive_jacobian(m.model(), m.mutable_state(), e.workspaces, body, local_point ? &point : nullptr, jacobian,
                   static_cast<size_t>(capacity));
    if (out_columns) *out_columns = static_cast<int32_t>(columns);
}

double slot_rate_in_abi_units(const Mechanism& m, int slot) {
    return current_velocities(m).slot_rates[slot] * caller_unit(m.model().coordinate_slots()[slot].quantity);
}

double slot_acceleration_in_abi_units(const Mechanism& m, int slot) {
    return current_accelerations(m).slot_accelerations[slot] * caller_unit(m.model().coordinate_slots()[slot].quantity);
}

int value_slot_of(const Mechanism& m, int32_t joint, const char* call) {
    m.model().value_slot(joint, call);
    return m.model().coordinate_slot(joint, joint_type_ops(m.model().joints()[joint].spec.type).value_coordinate);
}

kj_velocity_report report_in_abi(const MotionOutcome& outcome) {
    kj_velocity_report r{};
    r.met = outcome.met ? 1 : 0;
    r.limited_count = outcome.limited_count;
    r.refinements = outcome.refinements;
    r.factorized = outcome.factorized ? 1 : 0;
    r.residual = outcome.residual;
    return r;
}

// Per-body twists (velocities or accelerations) into the caller's array, or their count alone.
void write_body_twists(kj_mechanism_id mechanism, kj_twist* twists, int32_t capacity, int32_t* out_count,
                       const std::vector<Eigen::Matrix<double, 6, 1>>& (*of)(const Mechanism&)) {
    const Mechanism& m = lookup(mechanism).mechanism;
    const size_t count = m.model().bodies().size();
    if (twists == nullptr) {
        require_pointer(out_count, "out_count (the array is NULL, so only the count can be returned)");
        *out_count = static_cast<int32_t>(count);
        return;
    }
    require_capacity(capacity, count, "twists");
    const auto& bodies = of(m);
    if (out_count) *out_count = static_cast<int32_t>(count);
    for (size_t b = 0; b < count; ++b) twists[b] = twist_in_abi_units(bodies[b]);
}

const std::vector<Eigen::Matrix<double, 6, 1>>& body_velocities(const Mechanism& m) { return current_velocities(m).bodies; }
const std::vector<Eigen::Matrix<double, 6, 1>>& body_accelerations(const Mechanism& m) { return current_accelerations(m).bodies; }

// The caller's per-active-coordinate array checked for its pointer and count.
void require_active_values(const double* values, int32_t count, const char* name) {
    if (count < 0) throw ApiError(KJ_ERROR_INVALID_ARGUMENT, std::string(name) + " count = " + std::to_string(count) + " is negative");
    if (count > 0) require_pointer(values, name);
}

}  // namespace

extern "C" {

KJ_API kj_status kj_mechanism_solve_velocities(kj_mechanism_id mechanism, const double* drive_rates, int32_t rate_count,
                                               kj_velocity_report* out_report) {
    return guarded(__func__, [&] {
        require_active_values(drive_rates, rate_count, "drive_rates");
        Entry& e = lookup(mechanism);
        Mechanism& m = e.mechanism;
        const MotionOutcome outcome =
            solve_velocities(m.model(), m.mutable_state(), e.workspaces, drive_rates, static_cast<size_t>(rate_count));
        if (out_report) write_output(out_report, report_in_abi(outcome));
    });
}

KJ_API kj_status kj_body_get_velocity(kj_mechanism_id mechanism, int32_t body, kj_twist* out_twist) {
    return guarded(__func__, [&] {
        require_pointer(out_twist, "out_twist");
        const Mechanism& m = lookup(mechanism).mechanism;
        require_body_index(m, body);
        *out_twist = twist_in_abi_units(current_velocities(m).bodies[body]);
    });
}

KJ_API kj_status kj_mechanism_get_body_velocities(kj_mechanism_id mechanism, kj_twist* twists, int32_t capacity, int32_t* out_count) {
    return guarded(__func__, [&] { write_body_twists(mechanism, twists, capacity, out_count, body_velocities); });
}

KJ_API kj_status kj_body_get_point_velocity(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, kj_vec3* out_velocity) {
    return guarded(__func__, [&] {
        require_pointer(out_velocity, "out_velocity");
        const Mechanism& m = lookup(mechanism).mechanism;
        require_body_index(m, body);
        const Vec3 local = to_core(local_point);
        require_finite(local, "local_point");
        const Eigen::Matrix<double, 6, 1>& twist = current_velocities(m).bodies[body];
        const Vec3 arm = m.state().poses()[body].rotation * local;
        *out_velocity = to_abi(Vec3(twist.head<3>() + twist.tail<3>().cross(arm)));
    });
}

KJ_API kj_status kj_joint_get_rate(kj_mechanism_id mechanism, int32_t joint, double* out_rate) {
    return guarded(__func__, [&] {
        require_pointer(out_rate, "out_rate");
        const Mechanism& m = lookup(mechanism).mechanism;
        *out_rate = slot_rate_in_abi_units(m, value_slot_of(m, joint, "kj_joint_get_coordinate_rate"));
    });
}

KJ_API kj_status kj_joint_get_coordinate_rate(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate, double* out_rate) {
    return guarded(__func__, [&] {
        require_pointer(out_rate, "out_rate");
        const Mechanism& m = lookup(mechanism).mechanism;
        *out_rate = slot_rate_in_abi_units(m, m.model().coordinate_slot(joint, coordinate));
    });
}

KJ_API kj_status kj_mechanism_solve_accelerations(kj_mechanism_id mechanism, const double* drive_accelerations, int32_t acceleration_count,
                                                  kj_velocity_report* out_report) {
    return guarded(__func__, [&] {
        require_active_values(drive_accelerations, acceleration_count, "drive_accelerations");
        Entry& e = lookup(mechanism);
        Mechanism& m = e.mechanism;
        const MotionOutcome outcome =
            solve_accelerations(m.model(), m.mutable_state(), e.workspaces, drive_accelerations, static_cast<size_t>(acceleration_count));
        if (out_report) write_output(out_report, report_in_abi(outcome));
    });
}

KJ_API kj_status kj_body_get_acceleration(kj_mechanism_id mechanism, int32_t body, kj_twist* out_acceleration) {
    return guarded(__func__, [&] {
        require_pointer(out_acceleration, "out_acceleration");
        const Mechanism& m = lookup(mechanism).mechanism;
        require_body_index(m, body);
        *out_acceleration = twist_in_abi_units(current_accelerations(m).bodies[body]);
    });
}

KJ_API kj_status kj_mechanism_get_body_accelerations(kj_mechanism_id mechanism, kj_twist* accelerations, int32_t capacity,
                                                     int32_t* out_count) {
    return guarded(__func__, [&] { write_body_twists(mechanism, accelerations, capacity, out_count, body_accelerations); });
}

KJ_API kj_status kj_body_get_point_acceleration(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, kj_vec3* out_acceleration) {
    return guarded(__func__, [&] {
        require_pointer(out_acceleration, "out_acceleration");
        const Mechanism& m = lookup(mechanism).mechanism;
        require_body_index(m, body);
        const Vec3 local = to_core(local_point);
        require_finite(local, "local_point");
        const Eigen::Matrix<double, 6, 1>& acceleration = current_accelerations(m).bodies[body];
        const Vec3 angular = current_velocities(m).bodies[body].tail<3>();
        const Vec3 arm = m.state().poses()[body].rotation * local;
        // a_p = a_origin + alpha x r + w x (w x r)
        const Vec3 point = acceleration.head<3>() + acceleration.tail<3>().cross(arm) + angular.cross(angular.cross(arm));
        *out_acceleration = to_abi(point);
    });
}

KJ_API kj_status kj_joint_get_acceleration(kj_mechanism_id mechanism, int32_t joint, double* out_acceleration) {
    return guarded(__func__, [&] {
        require_pointer(out_acceleration, "out_acceleration");
        const Mechanism& m = lookup(mechanism).mechanism;
        *out_acceleration = slot_acceleration_in_abi_units(m, value_slot_of(m, joint, "kj_joint_get_coordinate_acceleration"));
    });
}

KJ_API kj_status kj_joint_get_coordinate_acceleration(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate,
                                                      double* out_acceleration) {
    return guarded(__func__, [&] {
        require_pointer(out_acceleration, "out_acceleration");
        const Mechanism& m = lookup(mechanism).mechanism;
        *out_acceleration = slot_acceleration_in_abi_units(m, m.model().coordinate_slot(joint, coordinate));
    });
}

KJ_API kj_status kj_mechanism_get_body_jacobian(kj_mechanism_id mechanism, int32_t body, double* jacobian, int32_t capacity,
                                                int32_t* out_columns) {
    return guarded(__func__, [&] { write_jacobian(mechanism, body, nullptr, 6, jacobian, capacity, out_columns); });
}

KJ_API kj_status kj_mechanism_get_point_jacobian(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, double* jacobian,
                                                 int32_t capacity, int32_t* out_columns) {
    return guarded(__func__, [&] { write_jacobian(mechanism, body, &local_point, 3, jacobian, capacity, out_columns); });
}

KJ_API kj_status kj_mechanism_drive_rates_for_point_velocity(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, kj_vec3 velocity,
                                                             double* out_rates, int32_t capacity, int32_t* out_reachable) {
    return guarded(__func__, [&] {
        Entry& e = lookup(mechanism);
        Mechanism& m = e.mechanism;
        require_body_index(m, body);
        const size_t columns = active_count(m.state());
        if (columns > 0) require_pointer(out_rates, "out_rates");
        require_capacity(capacity, columns, "out_rates");
        const PointRates result = drive_rates_for_point_velocity(m.model(), m.mutable_state(), e.workspaces, body, to_core(local_point),
                                                                 to_core(velocity), out_rates, static_cast<size_t>(capacity));
        if (out_reachable) *out_reachable = result.reachable ? 1 : 0;
    });
}

}  // extern "C"
