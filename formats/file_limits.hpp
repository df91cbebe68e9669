// Checks on a mechanism file's text before any parser builds a tree from it: its size, JSON nesting,
// and the element counts libsdformat's cost grows with. Each refusal names its limit (kj.h).
#pragma once

#include <string_view>

namespace kj::formats {

void check_file_size(std::string_view text);
void check_json_nesting(std::string_view text);
// Also refuses <include>, which would make libsdformat read other files on the host's behalf.
void check_sdformat_text(std::string_view text);

}  // namespace kj::formats
