#pragma once
// Validation of one trial's estimates against the marker system (docs/VALIDATION.md), end to
// end: the reference pose of every IMU from the markers, the IMU-to-SP clock offset, the
// reference resampled onto the IMU clock, and for each pipeline the lab alignment from the
// first static window and the RMS errors over the swing and the whole trial.
//
// Sync. Both IMUs share one clock, so a trial has one offset. Each sensor's gyro speed is
// correlated with its own SP angular speed (findTimeOffset), and the trial takes the ok result
// with the highest peak correlation; the others are named in its message. Why not one signal
// of all sensors (a sum of squared speeds): r^2 is the share of the SP speed's variance the
// IMU explains, so the highest r is the cleanest pair, whereas a sum would mix a bad sensor (a
// noisy plate fallback, a clipped or ringing IMU, a gap) into the good one and lose every
// frame where one sensor is unknown (and all of them with one IMU missing). When both sensors
// are on the rigid putter their SP speeds are the same whole-putter speed (marker_reference.h)
// and the candidates differ only by IMU noise, so little is lost (measured: docs/VALIDATION.md).
//
// Validation consumes estimation results (trajectories, phases); estimation never reads
// this. Pure functions, safe on any thread.

#include <cstddef>
#include <string>
#include <vector>

#include "core/data/imu_recording.h"
#include "core/data/marker_recording.h"
#include "core/data/trajectory.h"
#include "core/estimation/phase_segmentation.h"
#include "core/model/putter_model.h"
#include "core/validation/frame_alignment.h"
#include "core/validation/marker_reference.h"
#include "core/validation/metrics.h"
#include "core/validation/resample.h"
#include "core/validation/time_sync.h"
#include "core/validation/validation_settings.h"

namespace puttkin::validation {

/// The reference side of a trial, independent of any pipeline.
struct TrialReference {
  MarkerReference markers;  ///< per sensor, on the SP clock
  TimeSyncResult sync;      ///< t_sp = t_imu - sync.offset_s
  /// Per sensor (model order), the reference at the IMU sample times (IMU clock, lab frame);
  /// all samples invalid when the sync failed.
  std::vector<Trajectory> onImuClock;
};

/// One sensor of one pipeline against its reference.
struct SensorValidation {
  std::string sensor;
  /// The estimate mapped by the alignment (IMU clock); all samples invalid when it failed.
  Trajectory estimateInLab;
  ValidationMetrics metrics;  ///< window = the swing phase
};

struct PipelineValidation {
  FrameAlignment alignment;               ///< one for all sensors of the pipeline
  std::vector<SensorValidation> sensors;  ///< model order
};

/// The reference of every model sensor from `markers` and the clock offset to the IMUs
/// (`imus` in model sensor order, sample-aligned; the IMU clock is the first one's time_s). A
/// sync that fails on the data (any status but Ok, including Ambiguous and PeakAtSearchLimit)
/// is reported in `sync`, not thrown, and leaves every onImuClock sample invalid. Throws
/// std::invalid_argument as computeMarkerReference(), findTimeOffset() and
/// estimation::checkSensorCount() (the estimates it is for need at least two sensors) do for
/// invalid input, and when an IMU has no gyroscope row per sample, the IMUs are not
/// sample-aligned (count, rate or times), or `settings` break validationSettingsSchema().
TrialReference prepareReference(const model::PutterModel& model, const MarkerRecording& markers,
                                const std::vector<ImuRecording>& imus,
                                const ValidationSettings& settings = {});

/// Aligns and scores one pipeline's estimates (`estimates` in model sensor order, one
/// navigation frame shared by all sensors, on the IMU clock) against `reference`. The
/// alignment is fitted to all sensors jointly over the samples of the first static window of
/// `phases` only, [staticBefore.begin, staticBefore.end); the metrics' window is the swing,
/// [swing.begin, swing.end). When the alignment fails (e.g. the sync failed, so no reference
/// sample is valid) no estimateInLab sample is valid and every error is NaN: an estimate that
/// is not in the lab is not scored. Throws std::invalid_argument when the counts or time bases
/// disagree: the number of estimates and reference sensors, a trajectory's sample count or
/// times (more than 1 us from the reference's), the phases' samples beyond the trajectories
/// or their times off the time base, an empty first static window, or a trajectory whose
/// containers disagree in size.
PipelineValidation validateEstimates(const TrialReference& reference,
                                     const std::vector<Trajectory>& estimates,
                                     const estimation::PhaseSegmentation& phases);

}  // namespace puttkin::validation
