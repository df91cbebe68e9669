// The checks every number and name that comes into the model passes, each worded once: they throw
// Error with a sentence that names the input.
#pragma once

#include "../math/math.hpp"
#include "error.hpp"

#include <string>

namespace kj {

// Every number that comes in (positions, anchors, targets, drive values, limits, rates) lies within
// +-kMaxMagnitude: far beyond any mechanism (1000 km, or 160 million turns), and far enough inside
// double's range that no norm or product of two overflows.
constexpr double kMaxMagnitude = 1e9;

[[noreturn]] void fail(ErrorCode code, const std::string& message);
// Finite and within +-kMaxMagnitude (mm, or deg for an angle).
void require_value(double x, const std::string& what);
// Positions, anchors and points: finite and within +-kMaxMagnitude, so that no norm or product overflows.
void require_finite(const Vec3& v, const std::string& what);
// A direction of any finite non-zero length, returned as a unit vector.
Vec3 checked_direction(const Vec3& v, const std::string& what);
Quat checked_rotation(const Quat& q, const std::string& what);
// At most kMaxNameBytes of well-formed UTF-8.
void require_name(const std::string& name, const char* what);
void require_limits(double lower, double upper);

}  // namespace kj
