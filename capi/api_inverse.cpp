// Inverse mode: Cartesian targets in, active-joint values out.
#include "convert.hpp"

#include "../src/solve/inverse.hpp"
#include "../src/solve/solver.hpp"

using namespace kj;
using namespace kj::api;

namespace {

Target target_from(int32_t link, const kj_vec3& local_point, const kj_vec3& world_target) {
    Target t;
    t.body = link;
    t.local_point = to_core(local_point);
    t.world_point = to_core(world_target);
    return t;
}

// An active slot's value in ABI units.
double abi_value(const Mechanism& m, int slot, double value) { return value * caller_unit(m.model().coordinate_slots()[slot].quantity); }

// Each active slot's joint, or its coordinate, into `out` (the caller's buffer of `capacity`).
template <typename Field>
void list_active(kj_mechanism_id mechanism, int32_t* out, int32_t capacity, int32_t* out_count, const char* what, Field field) {
    const Mechanism& m = lookup(mechanism).mechanism;
    const std::vector<int> active = active_slots(m.state());
    if (out_count) *out_count = static_cast<int32_t>(active.size());
    if (out == nullptr) {
        require_pointer(out_count, (std::string("out_count (") + what + " is NULL, so only the count can be returned)").c_str());
        return;
    }
    require_capacity(capacity, active.size(), what);
    for (size_t k = 0; k < active.size(); ++k) out[k] = field(m.model().coordinate_slots()[active[k]]);
}

}  // namespace

extern "C" {

KJ_API kj_status kj_mechanism_active_joint_count(kj_mechanism_id mechanism, int32_t* out_count) {
    return guarded(__func__, [&] {
        require_pointer(out_count, "out_count");
        *out_count = static_cast<int32_t>(active_slots(lookup(mechanism).mechanism.state()).size());
    });
}

KJ_API kj_status kj_mechanism_get_active_joints(kj_mechanism_id mechanism, int32_t* joints, int32_t capacity, int32_t* out_count) {
    return guarded(__func__,
                   [&] { list_active(mechanism, joints, capacity, out_count, "joints", [](const CoordinateSlot& s) { return s.joint; }); });
}

KJ_API kj_status kj_mechanism_get_active_coordinates(kj_mechanism_id mechanism, int32_t* coordinates, int32_t capacity,
                                                     int32_t* out_count) {
    return guarded(__func__, [&] {
        list_active(mechanism, coordinates, capacity, out_count, "coordinates", [](const CoordinateSlot& s) { return s.coordinate; });
    });
}

KJ_API kj_status kj_mechanism_solve_inverse(kj_mechanism_id mechanism, int32_t link, kj_vec3 local_point, kj_vec3 world_target,
                                            double* out_values, int32_t capacity, int32_t* out_reachable) {
    return guarded(__func__, [&] {
        require_pointer(out_values, "out_values");
        Entry& e = lookup(mechanism);
        Mechanism& m = e.mechanism;
        const Target target = target_from(link, local_point, world_target);
        m.model().check_target(target);
        const std::vector<int> active = active_slots(m.state());
        if (active.empty()) throw ApiError(KJ_ERROR_INVALID_STATE, "the mechanism has no active (driven) joint; set a drive first");
        require_capacity(capacity, active.size(), "out_values");
        std::vector<double> values;
        const InverseOutcome outcome = query_inverse(m.model(), m.mutable_state(), e.workspaces, target, values);
        for (size_t k = 0; k < active.size(); ++k) out_values[k] = abi_value(m, active[k], values[k]);
        if (out_reachable) *out_reachable = outcome.reachable ? 1 : 0;
    });
}

KJ_API kj_status kj_mechanism_drive_to_position(kj_mechanism_id mechanism, int32_t link, kj_vec3 local_point, kj_vec3 world_target,
                                                int32_t* out_reachable) {
    return guarded(__func__, [&] {
        Entry& e = lookup(mechanism);
        const SolveReport& report =
            drive_to_position(e.mechanism.model(), e.mechanism.mutable_state(), e.workspaces, target_from(link, local_point, world_target));
        if (out_reachable) *out_reachable = report.reachable ? 1 : 0;
    });
}

KJ_API kj_status kj_mechanism_set_target(kj_mechanism_id mechanism, int32_t link, kj_vec3 local_point, kj_vec3 world_target) {
    return guarded(__func__, [&] { lookup(mechanism).mechanism.set_target(target_from(link, local_point, world_target)); });
}

KJ_API kj_status kj_mechanism_set_target_pose(kj_mechanism_id mechanism, int32_t link, kj_vec3 local_point, const kj_pose* world_pose) {
    return guarded(__func__, [&] {
        require_pointer(world_pose, "world_pose");
        Target t = target_from(link, local_point, world_pose->position);
        t.has_orientation = true;
        t.world_rotation = to_core(*world_pose).rotation;
        lookup(mechanism).mechanism.set_target(t);
    });
}

KJ_API kj_status kj_mechanism_clear_target(kj_mechanism_id mechanism, int32_t link) {
    return guarded(__func__, [&] { lookup(mechanism).mechanism.clear_target(link); });
}

}  // extern "C"
