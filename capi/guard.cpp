#include "guard.hpp"

#include "../formats/format_error.hpp"
#include "../src/model/error.hpp"

#include <new>

namespace kj::api {

thread_local std::string last_error;

namespace {

kj_status status_of(ErrorCode code) {
    switch (code) {
        case ErrorCode::InvalidArgument:
            return KJ_ERROR_INVALID_ARGUMENT;
        case ErrorCode::OutOfRange:
            return KJ_ERROR_OUT_OF_RANGE;
        case ErrorCode::NotFound:
            return KJ_ERROR_NOT_FOUND;
        case ErrorCode::DuplicateName:
            return KJ_ERROR_DUPLICATE_NAME;
        case ErrorCode::InvalidState:
            return KJ_ERROR_INVALID_STATE;
        case ErrorCode::NumericFailure:
            return KJ_ERROR_NUMERIC;
    }
    return KJ_ERROR_INTERNAL;
}

}  // namespace

void set_last_error(kj_status status, const char* function, const std::string& message) {
    try {
        last_error = std::string(function) + ": " + message + " (" + kj_status_string(status) + ")";
    } catch (...) {
        last_error.clear();
    }
}

kj_status status_from_current_exception(const char* function) {
    try {
        throw;
    } catch (const ApiError& e) {
        set_last_error(e.status(), function, e.what());
        return e.status();
    } catch (const formats::FormatError& e) {
        set_last_error(e.status(), function, e.what());
        return e.status();
    } catch (const Error& e) {
        const kj_status status = status_of(e.code());
        set_last_error(status, function, e.what());
        return status;
    } catch (const std::bad_alloc&) {
        set_last_error(KJ_ERROR_OUT_OF_MEMORY, function, "out of memory");
        return KJ_ERROR_OUT_OF_MEMORY;
    } catch (const std::exception& e) {
        set_last_error(KJ_ERROR_INTERNAL, function, e.what());
        return KJ_ERROR_INTERNAL;
    } catch (...) {
        set_last_error(KJ_ERROR_INTERNAL, function, "unknown internal error");
        return KJ_ERROR_INTERNAL;
    }
}

}  // namespace kj::api

extern "C" KJ_API const char* kj_last_error_message(void) { return kj::api::last_error.c_str(); }
