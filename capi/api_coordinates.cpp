// A joint's scalar coordinates one by one: drives, limits and their state (cylindrical and planar
// joints have several; Model::coordinate_slots).
#include "convert.hpp"
#include "output.hpp"

namespace kj::api {
namespace {

int slot_of(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate) {
    return lookup(mechanism).mechanism.model().coordinate_slot(joint, coordinate);
}

}  // namespace
}  // namespace kj::api

using namespace kj;
using namespace kj::api;

extern "C" {

KJ_API kj_status kj_joint_scalar_coordinate_count(kj_mechanism_id mechanism, int32_t joint, int32_t* out_count) {
    return guarded(__func__, [&] {
        require_pointer(out_count, "out_count");
        const Mechanism& m = lookup(mechanism).mechanism;
        m.model().require_joint(joint);
        const JointTypeOps& ops = joint_type_ops(m.model().joints()[joint].spec.type);
        *out_count = ops.drivable() ? ops.scalar_coordinates : 0;
    });
}

KJ_API kj_status kj_joint_coordinate_name(int32_t type, int32_t coordinate, const char** out_name) {
    return guarded(__func__, [&] {
        require_pointer(out_name, "out_name");
        if (type < 0 || type >= kJointTypeCount)
            throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "joint type " + std::to_string(type) + " is not a known joint type (" +
                                                          joint_type_names() + " are 0 to " + std::to_string(kJointTypeCount - 1) + ")");
        const JointTypeOps& ops = joint_type_ops(static_cast<JointType>(type));
        const char* type_name = ops.name;
        if (coordinate < 0 || coordinate >= ops.coordinate_count) {
            throw ApiError(KJ_ERROR_OUT_OF_RANGE, "coordinate = " + std::to_string(coordinate) + ": a " + type_name + " joint has " +
                                                      std::to_string(ops.coordinate_count) +
                                                      (ops.coordinate_count == 1 ? " coordinate" : " coordinates"));
        }
        *out_name = ops.coordinate[coordinate].name;
    });
}

KJ_API kj_status kj_joint_set_coordinate_drive(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate, double value) {
    return guarded(__func__, [&] { lookup(mechanism).mechanism.set_drive(slot_of(mechanism, joint, coordinate), value); });
}

KJ_API kj_status kj_joint_clear_coordinate_drive(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate) {
    return guarded(__func__, [&] { lookup(mechanism).mechanism.clear_drive(slot_of(mechanism, joint, coordinate)); });
}

KJ_API kj_status kj_joint_set_coordinate_limits(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate, int32_t use_limits,
                                                double lower, double upper) {
    return guarded(__func__,
                   [&] { lookup(mechanism).mechanism.set_limits(slot_of(mechanism, joint, coordinate), use_limits != 0, lower, upper); });
}

KJ_API kj_status kj_joint_get_coordinate_state(kj_mechanism_id mechanism, int32_t joint, int32_t coordinate,
                                               kj_coordinate_state* out_state) {
    return guarded(__func__, [&] {
        require_pointer(out_state, "out_state");
        const Mechanism& m = lookup(mechanism).mechanism;
        const int slot = slot_of(mechanism, joint, coordinate);
        const CoordinateSlot& model = m.model().coordinate_slots()[slot];
        const JointState& state = m.state().joint_states()[slot];
        const double unit = caller_unit(model.quantity);
        kj_coordinate_state s{};
        s.is_angle = model.quantity == Quantity::Angle ? 1 : 0;
        s.driven = state.driven ? 1 : 0;
        s.drive_clamped = state.drive_clamped ? 1 : 0;
        s.limit_active = state.limit_active ? 1 : 0;
        s.use_limits = model.use_limits ? 1 : 0;
        s.value = slot_value(m.model(), m.state(), slot) * unit;
        s.drive_request = state.drive_request_as_given;
        s.drive_target = state.drive_target * unit;
        s.lower_limit = model.lower_as_given;
        s.upper_limit = model.upper_as_given;
        write_output(out_state, s);
    });
}

}  // extern "C"
