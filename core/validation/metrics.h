#pragma once
// Errors of an estimate against the reference (docs/VALIDATION.md): the orientation error
// angle of R_ref^T R_est, the position distance |p_ref - p_est| and the velocity distance
// |v_ref - v_est|, per sample and as RMS over a window (the swing phase) and over the whole
// trial. Both trajectories must be on one time base (the reference resampled onto the IMU
// clock, resample.h) and in one frame (the estimate aligned, frame_alignment.h). SI inside (rad,
// m, m/s); orientation_deg() for reports. Pure functions, safe on any thread.

#include <cstddef>
#include <limits>
#include <vector>

#include "core/data/trajectory.h"

namespace puttkin::validation {

/// Per-sample errors (for plots). A sample is NaN unless valid in both trajectories with
/// finite values of that quantity (a reference's velocity may be NaN where its pose is not).
struct ErrorSeries {
  std::vector<double> orientation_rad;  ///< angle of R_ref^T R_est, in [0, pi]
  std::vector<double> position_m;       ///< |p_ref - p_est|
  std::vector<double> velocity_m_s;     ///< |v_ref - v_est|

  std::size_t size() const { return orientation_rad.size(); }
};

/// RMS of each error over the samples where it is defined (not NaN), and how many those
/// were. An RMS over no samples is NaN.
struct RmsErrors {
  double orientation_rad = std::numeric_limits<double>::quiet_NaN();
  double position_m = std::numeric_limits<double>::quiet_NaN();
  double velocity_m_s = std::numeric_limits<double>::quiet_NaN();
  std::size_t orientationSamples = 0;
  std::size_t positionSamples = 0;
  std::size_t velocitySamples = 0;

  double orientation_deg() const;
};

struct ValidationMetrics {
  RmsErrors window;      ///< over [begin, end), the swing phase
  RmsErrors wholeTrial;  ///< over every sample
  ErrorSeries series;
};

/// Per-sample errors of `estimate` against `reference`. Throws std::invalid_argument when
/// their sizes differ, a trajectory's containers disagree in size, or their times differ by
/// more than 1 us at some sample (they are not on one time base).
ErrorSeries errorSeries(const Trajectory& reference, const Trajectory& estimate);

/// RMS errors over samples [begin, end) of `series`. Throws std::invalid_argument when
/// begin > end or end > series.size().
RmsErrors rmsErrors(const ErrorSeries& series, std::size_t begin, std::size_t end);

/// errorSeries(), and rmsErrors() over [windowBegin, windowEnd) and over the whole trial.
/// Throws as those do.
ValidationMetrics validationMetrics(const Trajectory& reference, const Trajectory& estimate,
                                    std::size_t windowBegin, std::size_t windowEnd);

}  // namespace puttkin::validation
