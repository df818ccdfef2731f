#pragma once
// The SP reference (a Trajectory on the marker clock, marker_reference.h) resampled onto the
// IMU time base, so that it can be compared sample by sample with an estimate. Clocks:
// t_sp = t_imu - offset_s (the offset the time sync finds; the simulator's truth.json calls it
// sync.offset_s).
//
// Position and velocity: cubic Hermite through the two SP samples around t_sp with
// Catmull-Rom-like tangents: at each of the two, the slope of the parabola through it and its
// neighbours (the central difference for even spacing, still second order across a gap; the
// chord where a neighbour is missing). Orientation: the same cubic on rotation vectors in the
// tangent space at the interval's first sample, mapped back with the exponential. Slerp is only
// second-order accurate (about 0.01 deg at swing accelerations and 100 Hz); the cubic
// reduces to slerp exactly when neither neighbour is available.
// Pure function, safe on any thread.

#include <vector>

#include "core/common/settings_schema.h"
#include "core/data/trajectory.h"

namespace puttkin::validation {

/// How the reference is resampled. The field's range and default are declared once, in
/// resampleOptionsSchema(); docs/SETTINGS.md shows them and why.
struct ResampleOptions {
  /// Longest time between the two valid SP samples around t_sp across which to interpolate, s.
  double maxGap_s = 0.05;
};

/// The descriptor of the field of ResampleOptions (the "validation.resample" section of the
/// settings file). Declared with the other validation settings in validation_settings.cpp.
const settings::Schema<ResampleOptions>& resampleOptionsSchema();

/// `reference` at the IMU times `imuTime_s` (s), with t_sp = t_imu - offset_s. The result has
/// time_s = imuTime_s; a sample is valid when the reference has valid samples on both sides of
/// t_sp at most maxGap_s apart (or one at t_sp, within 1 ns): so invalid before the SP starts,
/// after it stops and inside long gaps. Invalid samples hold NaN. Velocity is NaN also where
/// the reference's velocity is not finite around t_sp. Throws std::invalid_argument when the
/// reference's containers disagree in size, its times do not increase strictly, or the
/// options break resampleOptionsSchema().
Trajectory resampleOntoImuClock(const Trajectory& reference, const std::vector<double>& imuTime_s,
                                double offset_s, const ResampleOptions& options = {});

}  // namespace puttkin::validation
