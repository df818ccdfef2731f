#pragma once
// Degrees to radians as the simulator rounds them: its files were generated with these
// roundings, and kDegToRad (units.h) differs in the last bit, which would change every one.

#include "core/common/units.h"

namespace puttkin::sim {

/// The 15-digit pi the IMU error model's default magnitudes were written with.
inline constexpr double kErrorModelPi = 3.14159265358979;

/// `angle_deg` in radians, rounded as (angle_deg * pi) / 180; `pi` is kPi except for the IMU
/// error model's defaults (kErrorModelPi).
constexpr double simulatorRadians(double angle_deg, double pi = kPi) {
  return angle_deg * pi / 180.0;
}

}  // namespace puttkin::sim
