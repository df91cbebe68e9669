// The file formats' one error: a status of kj.h's (KJ_ERROR_PARSE for a malformed file) and a
// message naming where. The C ABI's boundary (capi/guard.cpp) turns it into that status.
#pragma once

#include "kinematic_joints/kj.h"

#include <stdexcept>
#include <string>

namespace kj::formats {

class FormatError : public std::runtime_error {
public:
    FormatError(kj_status status, const std::string& message) : std::runtime_error(message), status_(status) {}
    kj_status status() const { return status_; }

private:
    kj_status status_;
};

// A joint type's facts from the library's table (kj_joint_type_get_info); FormatError for an unknown type.
inline kj_joint_type_info joint_type_info(int32_t type) {
    kj_joint_type_info info;
    info.struct_size = sizeof info;
    const kj_status status = kj_joint_type_get_info(type, &info);
    if (status != KJ_OK) throw FormatError(status, kj_last_error_message());
    return info;
}

}  // namespace kj::formats
