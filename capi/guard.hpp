// The boundary: every exported body runs inside guarded(), which turns any exception into a status
// and this thread's error message. Nothing throws, aborts or exits across the C ABI.
#pragma once

#include "kinematic_joints/kj.h"

#include <stdexcept>
#include <string>

namespace kj::api {

class ApiError : public std::runtime_error {
public:
    ApiError(kj_status status, const std::string& message) : std::runtime_error(message), status_(status) {}
    kj_status status() const { return status_; }

private:
    kj_status status_;
};

void set_last_error(kj_status status, const char* function, const std::string& message);
kj_status status_from_current_exception(const char* function);

// Ends this thread's hold on the mechanisms its call looked up (registry.cpp).
void release_lookups() noexcept;

// Calls nest where the file formats use the public ABI: the outermost one releases the lookups.
inline thread_local int guarded_depth = 0;

template <class Body>
kj_status guarded(const char* function, Body&& body) noexcept {
    struct Depth {
        Depth() { ++guarded_depth; }
        ~Depth() {
            if (--guarded_depth == 0) release_lookups();
        }
    } depth;
    try {
        body();
        return KJ_OK;
    } catch (...) {
        return status_from_current_exception(function);
    }
}

template <class T>
void require_pointer(const T* pointer, const char* name) {
    if (pointer == nullptr) throw ApiError(KJ_ERROR_NULL_POINTER, std::string(name) + " is NULL");
}

}  // namespace kj::api
