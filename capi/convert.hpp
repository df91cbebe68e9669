// Between the ABI's structs and the core's. The model takes the ABI's units (mm, degrees) as given;
// the core's readouts (rad or mm) convert with caller_unit and value_unit (src/model/units.hpp).
#pragma once

#include "../src/joints/joint_type.hpp"
#include "guard.hpp"
#include "output.hpp"
#include "registry.hpp"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <numbers>

namespace kj::api {

constexpr uint32_t kBodyDefCookie = 0x4b4a4244u;           // "KJBD"
constexpr uint32_t kJointDefCookie = 0x4b4a4a44u;          // "KJJD"
constexpr uint32_t kSettingsCookie = 0x4b4a5353u;          // "KJSS"
constexpr uint32_t kCouplingDefCookie = 0x4b4a4344u;       // "KJCD"
constexpr uint32_t kAssemblySettingsCookie = 0x4b4a4153u;  // "KJAS"

// The sizes an input struct has had in a release: today's, and for kj_joint_def ABI 1 and 2's (its
// fields since then read as their defaults from such a def).
template <class Def>
constexpr bool is_served_size(uint32_t size) {
    return size == sizeof(Def);
}
template <>
constexpr bool is_served_size<kj_joint_def>(uint32_t size) {
    return size == sizeof(kj_joint_def) || size == KJ_JOINT_DEF_SIZE_ABI_2;
}

inline Vec3 to_core(const kj_vec3& v) { return Vec3(v.x, v.y, v.z); }
inline kj_vec3 to_abi(const Vec3& v) { return kj_vec3{v.x(), v.y(), v.z()}; }
inline Pose to_core(const kj_pose& p) { return Pose{to_core(p.position), Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)}; }
inline kj_pose to_abi(const Pose& p) {
    return kj_pose{to_abi(p.position), kj_quat{p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w()}};
}

template <class Def>
void require_initialised(const Def* def, uint32_t cookie, const char* name) {
    require_pointer(def, name);
    if (!is_served_size<Def>(def->struct_size) || def->internal_cookie != cookie) {
        throw ApiError(KJ_ERROR_STRUCT_SIZE, std::string(name) + " was not prepared by its _init function (struct_size " +
                                                 std::to_string(def->struct_size) + ", expected " + std::to_string(sizeof(Def)) + ")");
    }
}

template <class Def>
void require_struct_size(Def* def, uint32_t struct_size, const char* name) {
    require_pointer(def, name);
    if (!is_served_size<Def>(struct_size)) {
        throw ApiError(KJ_ERROR_STRUCT_SIZE, std::string(name) + ": struct_size " + std::to_string(struct_size) +
                                                 " is not sizeof = " + std::to_string(sizeof(Def)) + " (header and library disagree)");
    }
}

// The core words the fact (Mechanism::require_joint/require_body); the guard maps it to KJ_ERROR_OUT_OF_RANGE.
inline void require_joint_index(const Mechanism& m, int32_t joint) { m.model().require_joint(joint); }
inline void require_body_index(const Mechanism& m, int32_t body) { m.model().require_body(body, "body"); }

inline void require_capacity(int32_t capacity, size_t needed, const char* name) {
    if (capacity < 0 || static_cast<size_t>(capacity) < needed) {
        throw ApiError(KJ_ERROR_CAPACITY, std::string(name) + ": capacity " + std::to_string(capacity) + " is too small, " +
                                              std::to_string(needed) + " needed");
    }
}

inline std::string name_of(const char* text) { return text == nullptr ? std::string() : std::string(text); }

inline kj_solve_report to_abi_report(const SolveReport& r) {
    kj_solve_report out{};
    out.converged = r.converged ? 1 : 0;
    out.termination = static_cast<int32_t>(r.termination);
    out.iterations = r.iterations;
    out.factorizations = r.factorizations;
    out.substeps = r.substeps;
    out.active_limit_count = r.active_limit_count;
    out.clamped_drive_count = r.clamped_drive_count;
    out.worst_joint = r.worst_joint;
    out.residual_mm = r.residual_mm;
    out.structural_residual_mm = r.structural_residual_mm;
    out.drive_residual_mm = r.drive_residual_mm;
    out.solve_time_ms = r.solve_time_ms;
    out.singularity_measure = r.singularity_measure;
    out.reachable = r.reachable ? 1 : 0;
    out.target_count = r.target_count;
    out.target_distance_mm = r.target_distance_mm;
    out.structural_position_mm = r.structural_position_mm;
    out.structural_angle_deg = r.structural_angle_deg;
    out.drive_position_mm = r.drive_position_mm;
    out.drive_angle_deg = r.drive_angle_deg;
    out.constraint_singularity = r.constraint_singularity;
    return out;
}

}  // namespace kj::api
