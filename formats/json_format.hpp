// The kinematic-joints JSON format (docs/file-format.md): a mechanism's definition, drives and
// solver settings, read into a fresh mechanism through the same calls a caller would make.
#pragma once

#include "kinematic_joints/kj.h"

#include <string>
#include <string_view>

namespace kj::formats {

// The whole mechanism as JSON text, in mm and degrees, read through the public calls.
std::string save_json(kj_mechanism_id mechanism);
// Builds the file into `mechanism`, a fresh one. Throws FormatError(KJ_ERROR_PARSE) naming the position.
void load_json(std::string_view text, kj_mechanism_id mechanism);

}  // namespace kj::formats
