// Building a mechanism: bodies, joints, drives, limits and settings.
#include "convert.hpp"

#include "../src/model/error.hpp"

using namespace kj;
using namespace kj::api;

static_assert(kMaxBodies == KJ_MAX_BODIES && kMaxJoints == KJ_MAX_JOINTS && kMaxNameBytes == KJ_MAX_NAME_BYTES,
              "kj.h states the core's limits");
static_assert(static_cast<int>(LinearBackend::BlockCholesky) == KJ_LINEAR_BACKEND_BLOCK_CHOLESKY &&
                  static_cast<int>(LinearBackend::Cholmod) == KJ_LINEAR_BACKEND_CHOLMOD &&
                  static_cast<int>(LinearBackend::Dense) == KJ_LINEAR_BACKEND_DENSE && kLinearBackendCount == 3,
              "kj.h's backend values are the core's");
static_assert(static_cast<int>(JointType::Distance) == KJ_JOINT_DISTANCE && kJointTypeCount == KJ_JOINT_DISTANCE + 1 &&
                  static_cast<int>(JointType::Cylindrical) == KJ_JOINT_CYLINDRICAL &&
                  static_cast<int>(JointType::Planar) == KJ_JOINT_PLANAR && static_cast<int>(JointType::Screw) == KJ_JOINT_SCREW &&
                  static_cast<int>(JointType::PointOnLine) == KJ_JOINT_POINT_ON_LINE &&
                  static_cast<int>(JointType::PointInPlane) == KJ_JOINT_POINT_IN_PLANE,
              "kj.h's joint types are the core's");

namespace {

JointSpec joint_spec_from(const kj_joint_def& def) {
    if (def.type < KJ_JOINT_REVOLUTE || def.type > KJ_JOINT_DISTANCE) {
        throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "type = " + std::to_string(def.type) + " is not a KJ_JOINT_* type");
    }
    JointSpec spec;
    spec.name = name_of(def.name);
    spec.type = static_cast<JointType>(def.type);
    spec.body_a = def.body_a;
    spec.body_b = def.body_b;
    spec.anchor_a = to_core(def.anchor_a);
    spec.anchor_b = to_core(def.anchor_b);
    spec.axis_a = to_core(def.axis_a);
    spec.axis_b = to_core(def.axis_b);
    spec.use_limits = def.use_limits != 0;
    spec.lower_limit = def.lower_limit;
    spec.upper_limit = def.upper_limit;
    spec.value_at_assembly = def.value_at_assembly;
    if (def.struct_size > KJ_JOINT_DEF_SIZE_ABI_2) {
        spec.lead = def.lead;
        spec.distance = def.distance;
    }
    return spec;
}

// use_dense_backend (ABI 1's switch) and linear_backend name one backend, or disagree.
LinearBackend linear_backend_of(const kj_solver_settings& s) {
    if (s.use_dense_backend != 0 && s.linear_backend != KJ_LINEAR_BACKEND_BLOCK_CHOLESKY && s.linear_backend != KJ_LINEAR_BACKEND_DENSE) {
        throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "use_dense_backend = 1 asks for the dense backend, linear_backend = " +
                                                      std::to_string(s.linear_backend) + " for another");
    }
    return static_cast<LinearBackend>(s.use_dense_backend != 0 ? KJ_LINEAR_BACKEND_DENSE : s.linear_backend);
}

}  // namespace

extern "C" {

KJ_API kj_status kj_body_def_init(kj_body_def* def, uint32_t struct_size) {
    return guarded(__func__, [&] {
        require_struct_size(def, struct_size, "def");
        std::memset(def, 0, sizeof *def);
        def->struct_size = sizeof *def;
        def->internal_cookie = kBodyDefCookie;
        def->pose.rotation.w = 1.0;
    });
}

KJ_API kj_status kj_mechanism_add_body(kj_mechanism_id mechanism, const kj_body_def* def, int32_t* out_body) {
    return guarded(__func__, [&] {
        require_initialised(def, kBodyDefCookie, "def");
        const int body = lookup(mechanism).mechanism.add_body(name_of(def->name), to_core(def->pose), def->fixed != 0);
        if (out_body) *out_body = body;
    });
}

KJ_API kj_status kj_mechanism_find_body(kj_mechanism_id mechanism, const char* name, int32_t* out_body) {
    return guarded(__func__, [&] {
        require_pointer(name, "name");
        require_pointer(out_body, "out_body");
        const int body = lookup(mechanism).mechanism.model().find_body(name);
        if (body == kNotFound) throw ApiError(KJ_ERROR_NOT_FOUND, std::string("no body is named '") + name + "'");
        *out_body = body;
    });
}

KJ_API kj_status kj_joint_def_init(kj_joint_def* def, uint32_t struct_size) {
    return guarded(__func__, [&] {
        require_struct_size(def, struct_size, "def");
        std::memset(def, 0, struct_size);  // an ABI 2 caller's def ends before lead
        def->struct_size = struct_size;
        def->internal_cookie = kJointDefCookie;
        def->type = KJ_JOINT_REVOLUTE;
        def->body_a = KJ_WORLD;
        def->body_b = KJ_WORLD;
        def->axis_a.z = 1.0;
    });
}

KJ_API kj_status kj_mechanism_add_joint(kj_mechanism_id mechanism, const kj_joint_def* def, int32_t* out_joint) {
    return guarded(__func__, [&] {
        require_initialised(def, kJointDefCookie, "def");
        const JointSpec spec = joint_spec_from(*def);
        const int joint = lookup(mechanism).mechanism.add_joint(spec);
        if (out_joint) *out_joint = joint;
    });
}

KJ_API kj_status kj_mechanism_get_body_def(kj_mechanism_id mechanism, int32_t body, kj_body_def* out_def) {
    return guarded(__func__, [&] {
        require_initialised(out_def, kBodyDefCookie, "out_def");
        const Mechanism& m = lookup(mechanism).mechanism;
        require_body_index(m, body);
        const Body& b = m.model().bodies()[body];
        out_def->name = b.name.c_str();
        out_def->pose = to_abi(b.assembled_pose);
        out_def->fixed = b.fixed ? 1 : 0;
    });
}

KJ_API kj_status kj_mechanism_get_joint_def(kj_mechanism_id mechanism, int32_t joint, kj_joint_def* out_def) {
    return guarded(__func__, [&] {
        require_initialised(out_def, kJointDefCookie, "out_def");
        const Mechanism& m = lookup(mechanism).mechanism;
        require_joint_index(m, joint);
        const JointSpec& spec = m.model().joints()[joint].spec;
        out_def->name = spec.name.c_str();
        out_def->type = static_cast<int32_t>(spec.type);
        out_def->body_a = spec.body_a;
        out_def->body_b = spec.body_b;
        out_def->use_limits = spec.use_limits ? 1 : 0;
        out_def->anchor_a = to_abi(spec.anchor_a);
        out_def->anchor_b = to_abi(spec.anchor_b);
        out_def->axis_a = to_abi(spec.axis_a);
        out_def->axis_b = to_abi(spec.axis_b);
        out_def->lower_limit = spec.lower_limit;
        out_def->upper_limit = spec.upper_limit;
        out_def->value_at_assembly = spec.value_at_assembly;
        if (out_def->struct_size > KJ_JOINT_DEF_SIZE_ABI_2) {
            out_def->lead = spec.lead;
            out_def->distance = spec.distance;
        }
    });
}

KJ_API kj_status kj_mechanism_find_joint(kj_mechanism_id mechanism, const char* name, int32_t* out_joint) {
    return guarded(__func__, [&] {
        require_pointer(name, "name");
        require_pointer(out_joint, "out_joint");
        const int joint = lookup(mechanism).mechanism.model().find_joint(name);
        if (joint == kNotFound) throw ApiError(KJ_ERROR_NOT_FOUND, std::string("no joint is named '") + name + "'");
        *out_joint = joint;
    });
}

KJ_API kj_status kj_joint_set_drive(kj_mechanism_id mechanism, int32_t joint, double value) {
    return guarded(__func__, [&] {
        Mechanism& m = lookup(mechanism).mechanism;
        m.set_drive(m.model().value_slot(joint, "kj_joint_set_coordinate_drive"), value);
    });
}

KJ_API kj_status kj_joint_clear_drive(kj_mechanism_id mechanism, int32_t joint) {
    return guarded(__func__, [&] {
        Mechanism& m = lookup(mechanism).mechanism;
        m.clear_drive(m.model().value_slot(joint, "kj_joint_clear_coordinate_drive"));
    });
}

KJ_API kj_status kj_mechanism_set_drive_values(kj_mechanism_id mechanism, const int32_t* joints, const double* values, int32_t count) {
    return guarded(__func__, [&] {
        Mechanism& m = lookup(mechanism).mechanism;
        if (count < 0) throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "count is negative");
        if (count == 0) return;
        require_pointer(joints, "joints");
        require_pointer(values, "values");
        // Check every entry before changing any: the checks set_drive makes, the entry named.
        for (int32_t k = 0; k < count; ++k) {
            try {
                m.model().check_drive(m.model().value_slot(joints[k], "kj_joint_set_coordinate_drive"), values[k]);
            } catch (const Error& error) {
                throw Error(error.code(), "entry " + std::to_string(k) + ": " + error.what());
            }
        }
        for (int32_t k = 0; k < count; ++k) m.set_drive(joints[k], values[k]);  // slot j is joint j's value
    });
}

KJ_API kj_status kj_joint_set_limits(kj_mechanism_id mechanism, int32_t joint, int32_t use_limits, double lower, double upper) {
    return guarded(__func__, [&] {
        Mechanism& m = lookup(mechanism).mechanism;
        m.set_limits(m.model().value_slot(joint, "kj_joint_set_coordinate_limits"), use_limits != 0, lower, upper);
    });
}

KJ_API kj_status kj_solver_settings_init(kj_solver_settings* settings, uint32_t struct_size) {
    return guarded(__func__, [&] {
        require_struct_size(settings, struct_size, "settings");
        const SolverSettings d;
        std::memset(settings, 0, sizeof *settings);
        settings->struct_size = sizeof *settings;
        settings->internal_cookie = kSettingsCookie;
        settings->max_iterations = d.max_iterations;
        settings->max_substeps = d.max_substeps;
        settings->damping = d.damping;
        settings->tolerance_mm = d.tolerance_mm;
        settings->length_scale_mm = d.length_scale_mm;
        settings->max_drive_step_deg = d.max_drive_step_deg;
        settings->max_drive_step_mm = d.max_drive_step_mm;
        settings->linear_backend = static_cast<int32_t>(d.linear_backend);
    });
}

KJ_API kj_status kj_mechanism_set_solver_settings(kj_mechanism_id mechanism, const kj_solver_settings* settings) {
    return guarded(__func__, [&] {
        require_initialised(settings, kSettingsCookie, "settings");
        SolverSettings s;
        s.max_iterations = settings->max_iterations;
        s.max_substeps = settings->max_substeps;
        s.damping = settings->damping;
        s.tolerance_mm = settings->tolerance_mm;
        s.length_scale_mm = settings->length_scale_mm;
        s.max_drive_step_deg = settings->max_drive_step_deg;
        s.max_drive_step_mm = settings->max_drive_step_mm;
        s.linear_backend = linear_backend_of(*settings);
        lookup(mechanism).mechanism.set_settings(s);
    });
}

KJ_API kj_status kj_mechanism_get_solver_settings(kj_mechanism_id mechanism, kj_solver_settings* out_settings) {
    return guarded(__func__, [&] {
        require_pointer(out_settings, "out_settings");
        const SolverSettings& s = lookup(mechanism).mechanism.model().settings();
        kj_solver_settings out;
        kj_solver_settings_init(&out, sizeof out);
        out.max_iterations = s.max_iterations;
        out.max_substeps = s.max_substeps;
        out.damping = s.damping;
        out.tolerance_mm = s.tolerance_mm;
        out.length_scale_mm = s.length_scale_mm;
        out.max_drive_step_deg = s.max_drive_step_deg;
        out.max_drive_step_mm = s.max_drive_step_mm;
        out.use_dense_backend = s.linear_backend == LinearBackend::Dense ? 1 : 0;
        out.linear_backend = static_cast<int32_t>(s.linear_backend);
        write_output(out_settings, out);  // within the caller's size, as every output struct
    });
}

}  // extern "C"
