#pragma once
// Phase segmentation of one putting stroke from the two IMUs' own signals (no markers, no
// truth): the static window at address, the swing, the static window at the finish, the top
// of the backswing and the impact. The pipelines need the static windows for the filter's
// initial tilt and gyro offset and for their constraints (docs/PIPELINES.md), the swing
// for the head-height constraint and the swing-phase errors, and the events for tempo and
// impact metrics (docs/STROKE_METRICS.md).
//
// How:
//  - Static: the centred moving mean of the gyro norm |w| of BOTH IMUs is below a threshold.
//    A static window is a run of such samples, less a margin on the side towards the swing
//    (where the putter starts or stops moving more slowly than any threshold can see), at
//    least a minimum duration long after the trim.
//  - Swing: the fastest moving-mean shaft rate must exceed a swing threshold. The static
//    window before the swing is the last long-enough run ending before that sample, the one
//    after is the first starting after it; the swing is everything between the two trimmed
//    windows, so [staticBefore, swing, staticAfter] are contiguous.
//  - Top of the backswing: the swing-plane rate is the shaft gyro (less its mean over the
//    static window before) projected on its dominant principal axis over the swing, signed
//    so that the fastest rate is forward (a putter comes through faster than it goes back).
//    The top is its last sign change from back to forward before the fastest forward rate.
//  - Impact: the ball contact and the ringing of the head after it make jumps in the head's
//    specific force. Near the fastest forward rate, the impact sample is the earliest whose
//    jerk |f_k - f_{k-1}| / dt reaches a fraction of the largest jerk there, looking back
//    at most a short time before the largest. On the simulator it lands within 1.7 samples
//    of the contact (about 95 % within one sample; tests/core/test_phase_segmentation.cpp): the
//    3 ms contact lies inside one sample, and the ring can cancel part of its jump there.
//
// Samples are taken as interval means (MTw, docs/PIPELINES.md): sample k stands for
// [t_k - dt/2, t_k + dt/2].
//
// Threads: a pure function; call it from any thread.

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/common/settings_schema.h"
#include "core/data/imu_recording.h"

namespace puttkin::estimation {

/// Every threshold and margin of segmentPhases(). SI units. Each field's range and default
/// are declared once, in phaseSegmentationSettingsSchema(); docs/SETTINGS.md shows them and
/// says why each default is what it is.
struct PhaseSegmentationSettings {
  /// Length of the centred moving mean of the gyro norm the static and swing tests use, s.
  double rateSmoothingWindow_s = 0.1;
  /// A sample is static when the moving-mean gyro norm of both IMUs is below this, rad/s.
  double staticRateThreshold_rad_s = 0.05;
  /// Trimmed off each static window on the side towards the swing, s.
  double staticMargin_s = 0.3;
  /// Shortest static window (after the trim) accepted before and after the swing, s.
  double minimumStaticDuration_s = 1.0;
  /// A recording holds a swing when its fastest moving-mean shaft rate exceeds this, rad/s.
  double minimumSwingRate_rad_s = 0.2;
  /// The impact is looked for within this time of the fastest forward rate, s.
  double impactSearchHalfWidth_s = 0.1;
  /// The impact's onset is the earliest sample, at most impactOnsetLookback_s before the
  /// largest jerk, whose jerk is at least this fraction of the largest.
  double impactOnsetFraction = 0.5;
  /// How far before the largest jerk its onset may lie, s.
  double impactOnsetLookback_s = 0.02;
};

/// The descriptor of every field of PhaseSegmentationSettings (the "estimation.phases"
/// section of the settings file), with the check minimumSwingRate_rad_s >
/// staticRateThreshold_rad_s. Declared with the other estimation settings in
/// pipeline_settings.cpp.
const settings::Schema<PhaseSegmentationSettings>& phaseSegmentationSettingsSchema();

/// Samples [begin, end) of the recording. begin_s is the time of sample `begin`; end_s that
/// of sample `end` (one period past the last sample when the range ends the recording), so
/// end_s - begin_s is the duration.
struct SampleRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  double begin_s = 0.0;
  double end_s = 0.0;

  std::size_t size() const { return end - begin; }
  double duration_s() const { return end_s - begin_s; }
};

/// One instant of the stroke: the nearest sample and the time on the IMU clock (s).
struct PhaseEvent {
  std::size_t sample = 0;
  double time_s = 0.0;
};

/// What segmentPhases() finds. Indices are samples of the recordings given to it.
struct PhaseSegmentation {
  SampleRange staticBefore;  ///< still at address, margin trimmed
  SampleRange swing;         ///< from staticBefore.end to staticAfter.begin
  SampleRange staticAfter;   ///< still at the finish, margin trimmed
  /// Top of the backswing: time_s is the zero crossing of the swing-plane rate, interpolated
  /// linearly between the two samples around it; sample is the one nearer to it.
  PhaseEvent top;
  /// Ball contact: the first sample whose interval holds the contact's jump in the head's
  /// specific force; time_s is that sample's time.
  PhaseEvent impact;
  /// Dominant axis of the shaft's rotation during the swing, unit vector in the shaft's
  /// sensor frame, signed so that the forward swing turns positively about it.
  Eigen::Vector3d swingAxis_shaft = Eigen::Vector3d::UnitX();
};

/// A recording that does not hold a stroke segmentPhases() can accept: no swing, no long
/// enough static window before or after it, or no top of the backswing. what() says which,
/// with the numbers, e.g. "no static phase of at least 1.0 s before the swing (longest:
/// 0.4 s after trimming 0.3 s next to the swing)".
class PhaseError : public std::runtime_error {
 public:
  explicit PhaseError(const std::string& reason) : std::runtime_error(reason) {}
};

/// Segments the stroke recorded by the shaft and head IMUs, which must be aligned sample by
/// sample (the same clock, rate and number of samples; dropped packets filled).
/// Throws std::invalid_argument when the settings are out of the ranges documented on
/// them, a recording lacks gyroscope data (the head also accelerometer data) or holds a
/// non-finite value, or the two differ in sample count or rate; PhaseError when the
/// recordings hold no stroke as described above.
PhaseSegmentation segmentPhases(const ImuRecording& shaft, const ImuRecording& head,
                                const PhaseSegmentationSettings& settings = {});

/// Phase boundaries a person set by hand (the workstation's drag of a boundary, or a
/// session file's "phases" of a trial), times on the IMU clock, s. NaN keeps the detected
/// boundary. The boundaries, in the order they must come:
///   addressBegin_s  staticBefore.begin
///   swingBegin_s    staticBefore.end = swing.begin (the takeaway side of the address window)
///   top_s           top of the backswing
///   impact_s        ball contact
///   swingEnd_s      swing.end = staticAfter.begin
///   finishEnd_s     staticAfter.end
struct PhaseOverride {
  double addressBegin_s = std::numeric_limits<double>::quiet_NaN();
  double swingBegin_s = std::numeric_limits<double>::quiet_NaN();
  double top_s = std::numeric_limits<double>::quiet_NaN();
  double impact_s = std::numeric_limits<double>::quiet_NaN();
  double swingEnd_s = std::numeric_limits<double>::quiet_NaN();
  double finishEnd_s = std::numeric_limits<double>::quiet_NaN();

  /// True when no boundary is set.
  bool empty() const;
};

/// Which boundary of a PhaseOverride, in time order.
enum class PhaseBoundary { AddressBegin, SwingBegin, Top, Impact, SwingEnd, FinishEnd };
/// "address begin", "swing begin", "top", "impact", "swing end", "finish end".
const char* toString(PhaseBoundary boundary);
/// The boundary's field of `phaseOverride` (NaN when it is not set).
double& boundaryTime(PhaseOverride& phaseOverride, PhaseBoundary boundary);
double boundaryTime(const PhaseOverride& phaseOverride, PhaseBoundary boundary);
/// The boundary's time in `phases`, s.
double boundaryTime(const PhaseSegmentation& phases, PhaseBoundary boundary);

/// `detected` with the boundaries set in `phaseOverride` moved to the samples of `clock`
/// (the recording the phases were segmented on) nearest to their times. A range boundary
/// moves to the nearest sample edge; the top keeps its time as given (it is interpolated
/// when detected) with the nearest sample; the impact takes its sample's time. The swing
/// axis stays the detected one. Throws std::invalid_argument naming the boundary when a time
/// is not finite (infinity) or outside the recording, or the boundaries are then out of
/// order: each static window must keep two samples or more, and staticBefore.end < top <
/// impact < staticAfter.begin.
PhaseSegmentation applyPhaseOverride(const PhaseSegmentation& detected,
                                     const PhaseOverride& phaseOverride, const ImuRecording& clock);

}  // namespace puttkin::estimation
