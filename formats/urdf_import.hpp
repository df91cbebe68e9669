// URDF into a mechanism, with Drake's <loop_joint> extension read explicitly (standard URDF parsers
// drop it silently): links become bodies, revolute/continuous/prismatic joints become joints, fixed
// joints weld links into one body, and each loop joint closes its loop as a revolute.
#pragma once

#include "kinematic_joints/kj.h"

#include <string>
#include <string_view>

namespace kj::formats {

// Builds the model into `mechanism`, a fresh one; returns the notes. Throws FormatError(KJ_ERROR_PARSE).
std::string import_urdf(std::string_view text, kj_mechanism_id mechanism);

}  // namespace kj::formats
