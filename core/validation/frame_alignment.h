#pragma once
// Alignment of an estimate's navigation frame to the lab (the marker system's frame) before
// comparing them (docs/VALIDATION.md). Without a magnetometer the estimate's heading is
// arbitrary and its position starts at 0, so the two frames differ by a rotation about the
// vertical and a translation. Both are fixed from the FIRST STATIC WINDOW ONLY: fitting them
// over the stroke would absorb the very drift the validation is meant to measure.
//
// Yaw. Per sample the rotation labFromNav_k = R_ref R_est^T is what the estimate would need;
// the yaw is that of the rotation about z closest (Frobenius) to their sum:
// atan2(sum(M10 - M01), sum(M00 + M11)). This is the least-squares heading difference of all
// three sensor axes projected on the horizontal, each weighted by its horizontal length (a
// near-vertical axis, whose heading is ill-defined, counts little), so it needs no choice of
// a "forward" axis. A tilt error of the estimate about a horizontal axis leaves it exact.
// Translation: mean reference position minus the rotated mean estimated position.
//
// Frames: orientations sensor-to-frame (Hamilton), z up in both frames. Pure functions, safe
// on any thread.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <limits>
#include <vector>

#include "core/data/trajectory.h"

namespace puttkin::validation {

/// One sensor's estimate (navigation frame) and reference (lab frame) on a common time base:
/// the same sample count and times (the reference resampled at the estimate's times).
struct SensorTrajectories {
  const Trajectory& estimate;
  const Trajectory& reference;
};

/// The first static window, on the common time base (s): samples with
/// start_s <= time_s <= end_s.
struct StaticWindow {
  double start_s = 0.0;
  double end_s = 0.0;
};

enum class FrameAlignmentStatus {
  Ok,
  /// No sample in the window is valid with finite values in both the estimate and the
  /// reference.
  NoSamples,
  /// The samples fix no heading: the estimate is upside down relative to the reference
  /// (tilt beyond about 120 deg), or the samples' headings cancel.
  HeadingUndefined,
};

/// "ok", "no samples", "heading undefined" (for messages).
const char* toString(FrameAlignmentStatus status);

struct FrameAlignment {
  FrameAlignmentStatus status = FrameAlignmentStatus::NoSamples;
  /// x_lab = labFromNav * x_nav: a rotation about z by yaw_rad, then a translation (m).
  /// Identity when the alignment failed.
  Eigen::Isometry3d labFromNav = Eigen::Isometry3d::Identity();
  /// The rotation of labFromNav about z, in (-pi, pi]; NaN when the alignment failed.
  double yaw_rad = std::numeric_limits<double>::quiet_NaN();
  std::size_t samplesUsed = 0;  ///< over all sensors
  /// Over the used samples, after alignment: RMS of each sample's own yaw minus yaw_rad
  /// (rad) and RMS of |p_ref - labFromNav p_est| (m). Large values mean the window was not
  /// static or the estimate drifted within it. NaN when the alignment failed.
  double headingResidualRms_rad = std::numeric_limits<double>::quiet_NaN();
  double positionResidualRms_m = std::numeric_limits<double>::quiet_NaN();

  bool ok() const { return status == FrameAlignmentStatus::Ok; }
};

/// The yaw and translation mapping the estimates' navigation frame onto the lab, from the
/// samples of every sensor in `window` (both sensors jointly share one navigation frame). The
/// poses of samples outside the window are never read (times must increase). Throws
/// std::invalid_argument when `sensors` is empty, a trajectory's containers disagree in size,
/// or an estimate and its reference are not on a common time base (different sizes, or times
/// more than 1 us apart).
FrameAlignment alignFrames(const std::vector<SensorTrajectories>& sensors,
                           const StaticWindow& window);

/// The same for one sensor.
FrameAlignment alignFrames(const Trajectory& estimate, const Trajectory& reference,
                           const StaticWindow& window);

/// `trajectory` expressed in the lab: orientations rotated, positions transformed,
/// velocities rotated by `labFromNav` (a rigid transform); times and validity kept, NaN stays
/// NaN. Throws std::invalid_argument when the trajectory's containers disagree in size.
Trajectory toLabFrame(const Trajectory& trajectory, const Eigen::Isometry3d& labFromNav);

}  // namespace puttkin::validation
