#pragma once
// Time synchronisation of an IMU recording with the marker system (SP, docs/VALIDATION.md):
// the two are started and stopped separately, so their clocks differ by an unknown offset.
// It is found by cross-correlating the IMU's gyro speed |w| with the SP's angular speed (from
// the reference orientations, marker_reference.h).
//
// Convention (as the simulator's truth): t_sp = t_imu - offset_s, each clock 0 at its first
// sample; the SP usually starts later, so offset_s > 0 is the IMU time of SP frame 0.
//
// Method. For a candidate offset every SP frame with a finite speed whose IMU time
// t_sp + offset_s lies within the IMU recording is paired with the IMU speed interpolated
// there; the score is the normalised cross-correlation (Pearson's r) of the pairs. Offsets
// are scanned on a grid of one IMU sample period, then the best is refined on the continuous
// correlation by golden-section search. The IMU signal is interpolated with a cubic
// (Catmull-Rom) interpolant: linear interpolation smooths the signal between samples, which
// lowers the correlation off the sample grid and snaps the peak to whole samples.
//
// Noise. The SP speed is differentiated orientation noise plus the motion, and the norm folds
// that noise into the stroke's frequencies, where no later filter can take it out: give this a
// speed from low-noise orientations, differenced over a baseline as prepareReference()
// (trial_validation.h) does. What noise and baseline cost: docs/VALIDATION.md.
//
// Pure functions, safe on any thread.

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "core/common/settings_schema.h"

namespace puttkin::validation {

/// The search and acceptance thresholds of syncClocks(). Each field's range and default are
/// declared once, in timeSyncSettingsSchema(); docs/SETTINGS.md shows them and why.
struct TimeSyncSettings {
  /// Lowest offset searched, s; a peak at either end is PeakAtSearchLimit.
  double minOffset_s = -2.0;
  /// Highest offset searched, s.
  double maxOffset_s = 5.0;
  /// An offset counts only if the recordings overlap at least this long, s...
  double minOverlap_s = 1.0;
  /// ...and at least this fraction of the shorter recording.
  double minOverlapFraction = 0.5;
  /// A signal whose standard deviation is below this has nothing to correlate (FlatSignal),
  /// rad/s.
  double minSpeedStd_rad_s = 0.01;
  /// Another local maximum of the correlation at least this far from the best competes, s...
  double minPeakSeparation_s = 0.1;
  /// ...and if it comes within this of the best, the result is Ambiguous.
  double minPeakMargin = 0.05;
};

/// The descriptor of every field of TimeSyncSettings (the "validation.sync" section of the
/// settings file), with the check minOffset_s < maxOffset_s. Declared with the other
/// validation settings in validation_settings.cpp.
const settings::Schema<TimeSyncSettings>& timeSyncSettingsSchema();

enum class TimeSyncStatus {
  Ok,
  /// Either signal varies less than minSpeedStd_rad_s, or one side is constant over every
  /// overlap.
  FlatSignal,
  /// No offset in the search range overlaps the recordings enough (or a recording is too
  /// short).
  TooLittleOverlap,
  /// The best offset is at the end of the range that could be evaluated: the true one may lie
  /// outside. offset_s holds that end.
  PeakAtSearchLimit,
  /// A separated second peak comes within minPeakMargin of the best.
  Ambiguous,
};

/// "ok", "flat signal", "too little overlap", "peak at search limit", "ambiguous".
const char* toString(TimeSyncStatus status);

struct TimeSyncResult {
  TimeSyncStatus status = TimeSyncStatus::TooLittleOverlap;
  std::string message;  ///< for people: why it failed, or a one-line summary
  /// t_sp = t_imu - offset_s. The best offset found (also for PeakAtSearchLimit and
  /// Ambiguous); NaN for FlatSignal and TooLittleOverlap.
  double offset_s = std::numeric_limits<double>::quiet_NaN();
  /// Normalised cross-correlation at offset_s (1 = identical up to scale and offset).
  double peakCorrelation = std::numeric_limits<double>::quiet_NaN();
  /// The best competing peak (see minPeakSeparation_s); NaN when there is none.
  double secondPeakCorrelation = std::numeric_limits<double>::quiet_NaN();
  /// Standard error of offset_s (s) from the curvature of the correlation at the peak,
  /// sqrt((1 - r^2) / ((n - 3) r |r''|)): the least-squares error of a fit
  /// sp = a * imu(t + offset) + b with independent residuals. Residuals of a marker-derived
  /// speed are correlated in time, so take it as a lower bound. NaN when not computed.
  double offsetStandardError_s = std::numeric_limits<double>::quiet_NaN();
  std::size_t overlapFrames = 0;  ///< SP frames paired at offset_s

  bool ok() const { return status == TimeSyncStatus::Ok; }
};

/// The offset between the IMU clock and the SP clock. `imuSpeed_rad_s` is |w| per IMU sample
/// at `imuRate_hz` (sample k at t_imu = k / imuRate_hz); a NaN sample makes the SP frames
/// interpolated from it unknown. `spSpeed_rad_s` is the SP angular speed per frame at
/// `spRate_hz` (frame j at t_sp = j / spRate_hz), NaN where unknown. Failures of the data are a
/// status, not an exception. Throws std::invalid_argument when a rate is not positive or the
/// settings break timeSyncSettingsSchema().
TimeSyncResult findTimeOffset(const std::vector<double>& imuSpeed_rad_s, double imuRate_hz,
                              const std::vector<double>& spSpeed_rad_s, double spRate_hz,
                              const TimeSyncSettings& settings = {});

/// |w| (rad/s) of each row of a gyro matrix (ImuRecording::gyro_rad_s); NaN rows stay NaN.
std::vector<double> gyroSpeed_rad_s(const Eigen::MatrixX3d& gyro_rad_s);

}  // namespace puttkin::validation
