#pragma once
// Angle units. Core computes in radians; degrees appear only where people read or write them
// (files, tables, the settings panel, log messages): docs/ARCHITECTURE.md, "Conventions".

namespace puttkin {

inline constexpr double kPi = 3.14159265358979323846;
/// Multiply radians by this to get degrees (divide degrees by it to get radians).
inline constexpr double kRadToDeg = 180.0 / kPi;
/// Multiply degrees by this to get radians.
inline constexpr double kDegToRad = kPi / 180.0;

}  // namespace puttkin
