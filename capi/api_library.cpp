// Versions, statuses and mechanism lifetime.
#include "convert.hpp"

using namespace kj;
using namespace kj::api;

extern "C" {

KJ_API int32_t kj_version_number(void) { return KJ_VERSION_NUMBER; }

KJ_API const char* kj_version_string(void) {
#define KJ_STRINGIFY_(x) #x
#define KJ_STRINGIFY(x) KJ_STRINGIFY_(x)
    return KJ_STRINGIFY(KJ_VERSION_MAJOR) "." KJ_STRINGIFY(KJ_VERSION_MINOR) "." KJ_STRINGIFY(KJ_VERSION_PATCH);
}

KJ_API kj_status kj_check_abi(int32_t header_abi_version) {
    return guarded(__func__, [&] {
        // Layouts only grow by appended fields, so a caller built for an older ABI is served (its output
        // structs say their size); a caller built for a newer one expects fields this library lacks.
        if (header_abi_version < KJ_ABI_OLDEST_SERVED || header_abi_version > KJ_ABI_VERSION) {
            throw ApiError(KJ_ERROR_ABI_MISMATCH, "the caller was built for ABI " + std::to_string(header_abi_version) +
                                                      ", this library has ABI " + std::to_string(KJ_ABI_VERSION) + " and serves ABI " +
                                                      std::to_string(KJ_ABI_OLDEST_SERVED) + " to " + std::to_string(KJ_ABI_VERSION));
        }
    });
}

KJ_API const char* kj_termination_string(int32_t termination) {
    switch (termination) {
        case KJ_TERMINATION_CONVERGED:
            return "converged";
        case KJ_TERMINATION_UNREACHABLE:
            return "unreachable";
        case KJ_TERMINATION_SINGULAR:
            return "singular";
        case KJ_TERMINATION_FAILED:
            return "failed";
        case KJ_TERMINATION_NO_SOLVE:
            return "no solve";
        case KJ_TERMINATION_BUDGET_SPENT:
            return "budget spent";
        default:
            return "unknown termination";
    }
}

KJ_API const char* kj_status_string(kj_status status) {
    switch (status) {
        case KJ_OK:
            return "ok";
        case KJ_ERROR_INVALID_ARGUMENT:
            return "invalid argument";
        case KJ_ERROR_NULL_POINTER:
            return "null pointer";
        case KJ_ERROR_INVALID_HANDLE:
            return "invalid mechanism handle";
        case KJ_ERROR_OUT_OF_RANGE:
            return "index out of range";
        case KJ_ERROR_NOT_FOUND:
            return "not found";
        case KJ_ERROR_DUPLICATE_NAME:
            return "duplicate name";
        case KJ_ERROR_CAPACITY:
            return "buffer too small";
        case KJ_ERROR_STRUCT_SIZE:
            return "struct not initialised or of the wrong size";
        case KJ_ERROR_INVALID_STATE:
            return "not applicable in this state";
        case KJ_ERROR_NUMERIC:
            return "numerical failure";
        case KJ_ERROR_OUT_OF_MEMORY:
            return "out of memory";
        case KJ_ERROR_ABI_MISMATCH:
            return "ABI version mismatch";
        case KJ_ERROR_INTERNAL:
            return "internal error";
        case KJ_ERROR_PARSE:
            return "malformed mechanism file";
        case KJ_ERROR_VALIDATION:
            return "validation failed";
        default:
            return "unknown status";
    }
}

KJ_API kj_status kj_joint_type_name(int32_t type, const char** out_name) {
    return guarded(__func__, [&] {
        require_pointer(out_name, "out_name");
        if (type < 0 || type >= kJointTypeCount) {
            throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "joint type " + std::to_string(type) + " is not a known joint type (" +
                                                          joint_type_names() + " are 0 to " + std::to_string(kJointTypeCount - 1) + ")");
        }
        *out_name = joint_type_ops(static_cast<JointType>(type)).name;
    });
}

KJ_API kj_status kj_joint_type_get_info(int32_t type, kj_joint_type_info* out_info) {
    return guarded(__func__, [&] {
        require_pointer(out_info, "out_info");
        if (type < 0 || type >= kJointTypeCount) {
            throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "joint type " + std::to_string(type) + " is not a known joint type (" +
                                                          joint_type_names() + " are 0 to " + std::to_string(kJointTypeCount - 1) + ")");
        }
        const JointTypeOps& ops = joint_type_ops(static_cast<JointType>(type));
        const auto unit_of = [](Quantity q) { return q == Quantity::Angle ? KJ_UNIT_DEG : KJ_UNIT_MM; };
        kj_joint_type_info info{};
        info.type = type;
        info.name = ops.name;
        info.structural_rows = ops.structural_rows;
        info.coordinate_count = ops.coordinate_count;
        info.scalar_coordinate_count = ops.scalar_coordinates;
        info.value_coordinate = ops.value_coordinate;
        info.value_unit = unit_of(ops.value_quantity());
        info.value_wraps = ops.value_wraps() ? 1 : 0;
        info.axis_a_use = ops.uses_axis_a ? KJ_AXIS_REQUIRED : KJ_AXIS_UNUSED;
        info.axis_b_use = ops.axis_b_role ? KJ_AXIS_REQUIRED : ops.reads_axis_b ? KJ_AXIS_OPTIONAL : KJ_AXIS_UNUSED;
        info.axes_perpendicular = ops.axes_perpendicular ? 1 : 0;
        static_assert(kMaxJointCoordinates >= KJ_MAX_JOINT_COORDINATES);
        for (int c = 0; c < KJ_MAX_JOINT_COORDINATES; ++c) {
            const bool has = c < ops.coordinate_count;
            info.coordinate_names[c] = has ? ops.coordinate[c].name : nullptr;
            info.coordinate_units[c] = has ? unit_of(ops.coordinate[c].quantity) : -1;
        }
        write_output(out_info, info);
    });
}

KJ_API kj_status kj_rotation_about_axis(kj_vec3 axis, double angle_deg, kj_quat* out_rotation) {
    return guarded(__func__, [&] {
        require_pointer(out_rotation, "out_rotation");
        const Vec3 direction = to_core(axis);
        if (!direction.allFinite() || !std::isfinite(angle_deg))
            throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "axis or angle_deg is not finite");
        if (direction.squaredNorm() == 0.0) throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "axis is the zero vector");
        const Quat q = axis_angle(angle_deg / kDegPerRad, direction.normalized());
        *out_rotation = kj_quat{q.x(), q.y(), q.z(), q.w()};
    });
}

KJ_API kj_status kj_mechanism_create(kj_mechanism_id* out_mechanism) {
    return guarded(__func__, [&] {
        require_pointer(out_mechanism, "out_mechanism");
        *out_mechanism = register_entry(std::make_unique<Entry>());
    });
}

KJ_API kj_status kj_mechanism_destroy(kj_mechanism_id mechanism) {
    return guarded(__func__, [&] { unregister_entry(mechanism).reset(); });
}

}  // extern "C"
