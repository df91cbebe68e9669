// Mechanism files through the C ABI: JSON in, JSON out, never a half-built mechanism.
#include "convert.hpp"
#include "json_format.hpp"

#include <algorithm>
#include <cstring>

using namespace kj;
using namespace kj::api;

namespace {

void copy_message(const char* message, char* buffer, size_t capacity) {
    if (buffer == nullptr || capacity == 0) return;
    const size_t n = std::min(std::strlen(message), capacity - 1);
    std::memcpy(buffer, message, n);
    buffer[n] = '\0';
}

}  // namespace

extern "C" {

KJ_API kj_status kj_mechanism_load_json(const char* text, size_t length, kj_mechanism_id* out_mechanism, char* error_buffer,
                                        size_t capacity) {
    if (error_buffer != nullptr && capacity > 0) error_buffer[0] = '\0';
    kj_mechanism_id built = KJ_NULL_MECHANISM;
    const kj_status status = guarded(__func__, [&] {
        require_pointer(text, "text");
        require_pointer(out_mechanism, "out_mechanism");
        if (kj_mechanism_create(&built) != KJ_OK) throw ApiError(KJ_ERROR_INTERNAL, kj_last_error_message());
        try {
            load_json(std::string_view(text, length), built);
        } catch (...) {
            kj_mechanism_destroy(built);  // never a half-built mechanism
            built = KJ_NULL_MECHANISM;
            throw;
        }
        *out_mechanism = built;
    });
    if (status != KJ_OK) copy_message(kj_last_error_message(), error_buffer, capacity);
    return status;
}

KJ_API kj_status kj_mechanism_save_json(kj_mechanism_id mechanism, char* buffer, size_t capacity, size_t* out_needed) {
    return guarded(__func__, [&] {
        require_pointer(out_needed, "out_needed");
        const std::string text = save_json(lookup(mechanism));
        *out_needed = text.size() + 1;
        if (capacity < text.size() + 1) {
            throw ApiError(KJ_ERROR_CAPACITY, "the buffer holds " + std::to_string(capacity) + " bytes, the text needs " +
                                                  std::to_string(text.size() + 1));
        }
        require_pointer(buffer, "buffer");
        std::memcpy(buffer, text.c_str(), text.size() + 1);
    });
}

}  // extern "C"
