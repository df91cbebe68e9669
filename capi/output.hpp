// Output structs and their caller-set size (docs/c-api.md, "ABI rules"): a struct written for a
// caller holds only as many bytes as the caller's own header gave it, so that a library with fields
// appended since never writes past an older caller's struct.
#pragma once

#include "kinematic_joints/kj.h"

#include <cstdint>
#include <cstring>

namespace kj::api {

// The size each output struct had in its first release (KJ_ABI_VERSION 1): the least any caller's
// struct holds. When fields are appended, the sizes of the releases in between join output_size.
template <class T>
inline constexpr uint32_t kFirstReleaseSize = 0;
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_solve_report> = 96;
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_assembly_report> = 40;
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_joint_state> = 72;
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_validation_report> = 56;
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_message> = 280;
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_coordinate_state> = 64;  // since ABI 3
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_solver_settings> = 64;
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_velocity_report> = 32;  // since ABI 3
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_joint_type_info> = 120;  // since ABI 3  // read back by kj_mechanism_get_solver_settings
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_singularity_report> = 136;  // since ABI 4
template <>
inline constexpr uint32_t kFirstReleaseSize<kj_joint_readout> = 312;  // since ABI 4

// A size a struct had in a release between its first and today's (0: none): kj_solve_report's
// 128 bytes of ABI 2 and 3, before the constraint singularity was appended in ABI 4.
template <class T>
inline constexpr uint32_t kBetweenReleaseSize = 0;
template <>
inline constexpr uint32_t kBetweenReleaseSize<kj_solve_report> = 128;

// The bytes to write into a caller's struct whose struct_size field says `asked`: that size when it
// is one the struct has had in a release (its first, today's, or one between), else (0, or a value
// an older caller left unset) the first release's size.
template <class T>
constexpr uint32_t output_size(uint32_t asked) {
    static_assert(kFirstReleaseSize<T> > 0 && sizeof(T) >= kFirstReleaseSize<T>, "an output struct needs its first release's size");
    if (asked == sizeof(T)) return static_cast<uint32_t>(sizeof(T));
    if (kBetweenReleaseSize < T >> 0 && asked == kBetweenReleaseSize<T>) return kBetweenReleaseSize<T>;
    return kFirstReleaseSize<T>;
}

// Writes `value` into `out` as the caller's size allows; struct_size then says how much was written.
template <class T>
void write_output(T* out, T value, uint32_t size) {
    value.struct_size = size;
    std::memcpy(static_cast<void*>(out), &value, size);
}
template <class T>
void write_output(T* out, T value) {
    write_output(out, value, output_size<T>(out->struct_size));
}

// Arrays of output structs (kj_solve_batch): the caller's size of the first element is the stride.
template <class T>
T* output_element(T* first, uint32_t stride, int32_t index) {
    return reinterpret_cast<T*>(reinterpret_cast<unsigned char*>(first) + static_cast<size_t>(stride) * static_cast<size_t>(index));
}

}  // namespace kj::api
