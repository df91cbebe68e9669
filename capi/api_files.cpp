// Mechanism files through the C ABI: JSON in, JSON out, never a half-built mechanism.
#include "../formats/file_limits.hpp"
#include "../formats/json_format.hpp"
#include "../formats/mjcf_import.hpp"
#include "../formats/sdformat_import.hpp"
#include "../formats/urdf_import.hpp"
#include "convert.hpp"

#include <algorithm>
#include <cstring>

using namespace kj;
using namespace kj::api;
using namespace kj::formats;

namespace {

void copy_message(const char* message, char* buffer, size_t capacity) {
    if (buffer == nullptr || capacity == 0) return;
    const size_t n = std::min(std::strlen(message), capacity - 1);
    std::memcpy(buffer, message, n);
    buffer[n] = '\0';
}

// A new mechanism from a file's text, or none: `build` fills a fresh mechanism and returns its notes.
// On failure the message, on success the notes, go to the caller's buffer.
template <class Build>
kj_status build_from_text(const char* function, const char* text, size_t length, kj_mechanism_id* out_mechanism, char* buffer,
                          size_t capacity, Build build) {
    if (buffer != nullptr && capacity > 0) buffer[0] = '\0';
    std::string notes;
    const kj_status status = guarded(function, [&] {
        require_pointer(text, "text");
        require_pointer(out_mechanism, "out_mechanism");
        check_file_size(std::string_view(text, length));
        kj_mechanism_id built = KJ_NULL_MECHANISM;
        if (kj_mechanism_create(&built) != KJ_OK) throw ApiError(KJ_ERROR_INTERNAL, kj_last_error_message());
        try {
            notes = build(std::string_view(text, length), built);
        } catch (...) {
            kj_mechanism_destroy(built);  // never a half-built mechanism
            throw;
        }
        *out_mechanism = built;
    });
    copy_message(status == KJ_OK ? notes.c_str() : kj_last_error_message(), buffer, capacity);
    return status;
}

}  // namespace

extern "C" {

KJ_API kj_status kj_mechanism_load_json(const char* text, size_t length, kj_mechanism_id* out_mechanism, char* error_buffer,
                                        size_t capacity) {
    return build_from_text(__func__, text, length, out_mechanism, error_buffer, capacity, [](std::string_view t, kj_mechanism_id m) {
        check_json_nesting(t);
        load_json(t, m);
        return std::string();
    });
}

KJ_API kj_status kj_mechanism_import_mjcf(const char* text, size_t length, const char* keyframe, kj_mechanism_id* out_mechanism,
                                          char* message_buffer, size_t capacity) {
    return build_from_text(__func__, text, length, out_mechanism, message_buffer, capacity,
                           [keyframe](std::string_view t, kj_mechanism_id m) { return import_mjcf(t, keyframe, m); });
}

KJ_API kj_status kj_mechanism_import_urdf(const char* text, size_t length, kj_mechanism_id* out_mechanism, char* message_buffer,
                                          size_t capacity) {
    return build_from_text(__func__, text, length, out_mechanism, message_buffer, capacity, import_urdf);
}

KJ_API kj_status kj_mechanism_import_sdformat(const char* text, size_t length, kj_mechanism_id* out_mechanism, char* message_buffer,
                                              size_t capacity) {
    return build_from_text(__func__, text, length, out_mechanism, message_buffer, capacity, import_sdformat);
}

KJ_API kj_status kj_mechanism_save_json(kj_mechanism_id mechanism, char* buffer, size_t capacity, size_t* out_needed) {
    return guarded(__func__, [&] {
        require_pointer(out_needed, "out_needed");
        const std::string text = save_json(mechanism);
        *out_needed = text.size() + 1;
        if (capacity < text.size() + 1) {
            throw ApiError(KJ_ERROR_CAPACITY,
                           "the buffer holds " + std::to_string(capacity) + " bytes, the text needs " + std::to_string(text.size() + 1));
        }
        require_pointer(buffer, "buffer");
        std::memcpy(buffer, text.c_str(), text.size() + 1);
    });
}

}  // extern "C"
