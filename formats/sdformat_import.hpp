// SDFormat import: libsdformat resolves every frame (relative_to, attached_to, the 1.6 conventions).
// Each link is a body and each joint a joint, so a joint graph with loops, such as a link with two
// parent joints, needs no spanning tree: the declared poses are the assembled pose. The work is done
// by a plugin next to this library (libkinematic_joints_sdformat.so), loaded on first use, so that
// libsdformat's load cost falls only on those who import SDFormat.
#pragma once

#include "kinematic_joints/kj.h"

#include <string>
#include <string_view>

namespace kj::formats {

// Builds the first model of the file into `mechanism`, a fresh one; returns the notes. Throws
// FormatError: KJ_ERROR_PARSE with libsdformat's message and line, KJ_ERROR_INVALID_STATE without the plugin.
std::string import_sdformat(std::string_view text, kj_mechanism_id mechanism);

}  // namespace kj::formats
