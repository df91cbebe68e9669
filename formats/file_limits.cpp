#include "file_limits.hpp"

#include "format_error.hpp"

#include <cctype>
#include <string>

namespace kj::formats {

namespace {

[[noreturn]] void refuse(const std::string& sentence) { throw FormatError(KJ_ERROR_PARSE, sentence); }

size_t line_at(std::string_view text, size_t offset) {
    size_t line = 1;
    for (size_t k = 0; k < offset && k < text.size(); ++k) line += text[k] == '\n' ? 1 : 0;
    return line;
}

// Elements named `name` in the text: "<name" followed by a space, '>' or '/'. Comments count too,
// which only makes the check stricter.
size_t count_elements(std::string_view text, std::string_view name) {
    size_t count = 0;
    for (size_t at = text.find('<'); at != std::string_view::npos; at = text.find('<', at + 1)) {
        if (text.substr(at + 1, name.size()) != name) continue;
        const size_t after = at + 1 + name.size();
        if (after >= text.size() || std::isspace(static_cast<unsigned char>(text[after])) || text[after] == '>' || text[after] == '/') {
            ++count;
        }
    }
    return count;
}

}  // namespace

void check_file_size(std::string_view text) {
    if (text.size() > static_cast<size_t>(KJ_MAX_FILE_BYTES)) {
        refuse("the file is " + std::to_string(text.size()) + " bytes, beyond the limit of " + std::to_string(KJ_MAX_FILE_BYTES >> 20) +
               " MiB (KJ_MAX_FILE_BYTES)");
    }
}

void check_json_nesting(std::string_view text) {
    int depth = 0;
    bool in_string = false;
    for (size_t k = 0; k < text.size(); ++k) {
        const char c = text[k];
        if (in_string) {
            if (c == '\\')
                ++k;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > KJ_MAX_JSON_DEPTH) {
                refuse("line " + std::to_string(line_at(text, k)) + ": arrays and objects nest deeper than " +
                       std::to_string(KJ_MAX_JSON_DEPTH) + " levels (KJ_MAX_JSON_DEPTH)");
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

void check_sdformat_text(std::string_view text) {
    if (count_elements(text, "include") > 0) {
        refuse("the file has an <include>: SDFormat import reads one self-contained file and never other files or model servers");
    }
    for (const char* name : {"link", "joint"}) {
        const size_t count = count_elements(text, name);
        if (count > static_cast<size_t>(KJ_MAX_SDFORMAT_LINKS)) {
            refuse("the file has " + std::to_string(count) + " <" + name + "> elements, beyond the limit of " +
                   std::to_string(KJ_MAX_SDFORMAT_LINKS) +
                   " (KJ_MAX_SDFORMAT_LINKS): libsdformat's time and memory grow with them; larger models load as URDF or JSON");
        }
    }
}

}  // namespace kj::formats
