// Fuzz target: one file reader (KJ_FUZZ_FORMAT selects JSON, MJCF, URDF or SDFormat) on arbitrary bytes.
// A refused file leaves a message and creates nothing; an accepted one is a live mechanism whose every
// number is finite, that validates and solves, and whose saved JSON loads again and saves to the same text.
#include "mechanism_snapshot.hpp"

#include <kinematic_joints/kj.h>

#include <cstring>
#include <string>
#include <vector>

namespace {

using kj_fuzz::violation;

constexpr kj_mechanism_id kUntouched = 0x5eed5eed5eedull;

kj_status read_file(const char* text, size_t length, kj_mechanism_id* out, char* message, size_t capacity) {
#if KJ_FUZZ_FORMAT == 1
    return kj_mechanism_load_json(text, length, out, message, capacity);
#elif KJ_FUZZ_FORMAT == 2
    return kj_mechanism_import_mjcf(text, length, nullptr, out, message, capacity);
#elif KJ_FUZZ_FORMAT == 3
    return kj_mechanism_import_urdf(text, length, out, message, capacity);
#elif KJ_FUZZ_FORMAT == 4
    return kj_mechanism_import_sdformat(text, length, out, message, capacity);
#else
#error "KJ_FUZZ_FORMAT must be 1 (JSON), 2 (MJCF), 3 (URDF) or 4 (SDFormat)"
#endif
}

std::string saved_text(kj_mechanism_id m) {
    size_t needed = 0;
    kj_mechanism_save_json(m, nullptr, 0, &needed);
    std::string text(needed, '\0');
    if (kj_mechanism_save_json(m, text.data(), text.size(), &needed) != KJ_OK) violation("an accepted file does not save");
    text.resize(needed - 1);
    return text;
}

void check_accepted(kj_mechanism_id m) {
    if (!kj_fuzz::take_snapshot(m).all_finite()) violation("an accepted file holds a non-finite number");
    kj_validation_report validation;
    const kj_status validated = kj_mechanism_validate(m, &validation);
    if (validated != KJ_OK && !(validated == KJ_ERROR_VALIDATION && validation.error_count > 0))
        violation("an accepted file does not validate:", kj_last_error_message());
    kj_solve_report report;
    const kj_status solved = kj_mechanism_solve(m, &report);
    if (solved != KJ_OK && kj_last_error_message()[0] == '\0') violation("a failed solve left no message");
    if (solved == KJ_OK && !kj_fuzz::take_snapshot(m).all_finite()) violation("a solve of an accepted file left a non-finite number");

    const std::string text = saved_text(m);
    kj_mechanism_id copy = KJ_NULL_MECHANISM;
    char message[256];
    if (kj_mechanism_load_json(text.data(), text.size(), &copy, message, sizeof message) != KJ_OK) {
        violation("an accepted file's saved JSON does not load:", message);
    }
    if (saved_text(copy) != text) violation("saving a reloaded mechanism gives other text");
    kj_mechanism_destroy(copy);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) { return 0; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // An exact-size copy, not NUL-terminated: a reader that runs past length is caught by ASan.
    std::vector<char> text(data, data + size);
    kj_mechanism_id m = kUntouched;
    char message[512];
    std::memset(message, 'x', sizeof message);
    const kj_status status = read_file(text.data(), text.size(), &m, message, sizeof message);
    const bool message_written = status != KJ_OK || KJ_FUZZ_FORMAT != 1;  // JSON writes it on failure only
    if (message_written && std::memchr(message, '\0', sizeof message) == nullptr) violation("the message buffer was left unterminated");
    if (status != KJ_OK) {
        if (m != kUntouched) violation("a refused file wrote the mechanism id");
        if (message[0] == '\0' || kj_last_error_message()[0] == '\0') violation("a refused file left no message");
        return 0;
    }
    check_accepted(m);
    if (kj_mechanism_destroy(m) != KJ_OK) violation("an accepted file's mechanism does not destroy");
    return 0;
}
