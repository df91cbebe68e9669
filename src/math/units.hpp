// Units: the caller's (lengths in mm, angles in degrees) and the core's (mm and radians). The model
// keeps every number as the caller gave it and converts it once, here, into the core's units.
#pragma once

#include <numbers>

namespace kj {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// What a coordinate measures: an angle (rad inside, degrees at the caller) or a length (mm in both).
enum class Quantity { Angle, Length };

// The caller's units per core unit: degrees per radian for angles, 1 for lengths.
constexpr double caller_unit(Quantity quantity) { return quantity == Quantity::Angle ? kDegPerRad : 1.0; }

}  // namespace kj
