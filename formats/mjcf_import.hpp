// MJCF (MuJoCo's XML) into a mechanism: the body tree with its hinge, slide and ball joints, and
// <equality><connect> loop closures as spherical joints. What the solver cannot represent yet
// (joint couplings, welds, ball-joint cones) is listed in the notes, never dropped silently.
#pragma once

#include "kinematic_joints/kj.h"

#include <string>
#include <string_view>

namespace kj::formats {

// Builds the model into `mechanism`, a fresh one, and returns the notes (one sentence per line,
// each with its line number). With a keyframe name, the bodies are then placed at that key's qpos.
// Throws FormatError(KJ_ERROR_PARSE) naming the line.
std::string import_mjcf(std::string_view text, const char* keyframe, kj_mechanism_id mechanism);

}  // namespace kj::formats
