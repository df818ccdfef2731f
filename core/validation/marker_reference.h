#pragma once
// The reference pose of each IMU from the marker recording (stereophotogrammetry, SP) and
// the calibrated putter model (docs/VALIDATION.md): per frame, a rigid fit (rigid_fit.h) of
// the model's markers to the measured ones, and the sensor's pose in the fitted body.
//
// Markers are matched by name after the last ':' of the recording's names ("Putter:heel" ->
// the model's "heel"). Two ways to fit a frame:
// - Plate: the markers on the sensor's own link (its plate, and for the shaft IMU the shaft
//   markers). They see the sensor directly, so a model error elsewhere in the putter does not
//   enter.
// - Whole putter: every marker of the rigid putter (links >= the model's revolute count, which
//   the joint rows do not move). A fallback when plate markers are occluded; it relies on the
//   calibration of the links between the markers and the sensor.
//
// Output on the SP clock (time_s = frame / rate_hz, frame 0 of the recording at 0), lab frame.
// Pure functions, safe on any thread.

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

#include "core/common/settings_schema.h"
#include "core/data/marker_recording.h"
#include "core/data/trajectory.h"
#include "core/model/putter_model.h"

namespace puttkin::validation {

/// Which markers may be fitted.
enum class ReferenceMode {
  PlateOnly,
  WholePutterOnly,
  /// The plate when it gives an acceptable fit, else the whole putter (the default).
  PlateThenWholePutter,
};

/// How the reference poses are fitted. Each field's range and default are declared once, in
/// markerReferenceOptionsSchema(); docs/SETTINGS.md shows them and why.
struct MarkerReferenceOptions {
  ReferenceMode mode = ReferenceMode::PlateThenWholePutter;
  /// A fit whose RMS marker residual exceeds this is refused, m.
  double maxFitRms_m = 0.002;
  /// Visible markers a fit needs, in either mode.
  std::size_t minMarkers = 3;
  /// -3 dB frequency of the zero-phase low-pass (low_pass.h) of each sensor's fitted poses,
  /// Hz; 0 keeps every frame's own fit.
  double lowPassCutoff_hz = 12.0;
};

/// The descriptor of every field of MarkerReferenceOptions (the "validation.reference"
/// section of the settings file). Declared with the other validation settings in
/// validation_settings.cpp.
const settings::Schema<MarkerReferenceOptions>& markerReferenceOptionsSchema();

/// How one frame of one sensor was obtained.
enum class FitSource { Skipped, Plate, WholePutter };

/// The reference of one sensor (model.sensors order).
struct SensorReference {
  std::string name;
  /// time_s = frame / rate_hz; orientation sensor-to-lab, position and velocity of the sensor
  /// origin in the lab frame; `valid` per frame. Invalid frames hold NaN. Velocity is the
  /// central difference of the frames before and after, NaN unless both are valid (also at
  /// the first and last frame).
  Trajectory trajectory;
  std::vector<FitSource> source;         ///< per frame
  std::vector<double> fitRms_m;          ///< per frame, of the accepted fit; NaN when skipped
  std::vector<std::size_t> markersUsed;  ///< per frame, in the accepted fit; 0 when skipped
  std::size_t framesByPlate = 0;
  std::size_t framesByWholePutter = 0;
  std::size_t framesSkipped = 0;
  /// |w| (rad/s) per frame over MarkerReference::angularSpeedBaseline_s, for the time sync:
  /// angle(R[j-h]^T R[j+h]) / (t[j+h] - t[j-h]) as angularSpeed_rad_s() computes it, with both
  /// ends from the same fit, the best one the options allow:
  /// - the whole-putter fit, when it is acceptable at both ends and the sensor is on the rigid
  ///   putter. |w| is the same at every point of a rigid body and in every frame fixed to it,
  ///   so this is the sensor's own |w| without relying on the calibration of the links between
  ///   the markers and the sensor (only on the model's marker positions, whose fixed error is
  ///   a constant rotation of the fit that cancels in R[j-h]^T R[j+h]). Its many, widely spread
  ///   markers make it less noisy than a plate (measured: docs/VALIDATION.md).
  /// - else the plate, when both ends were fitted to the plate.
  /// - else NaN: a plate and a whole-putter orientation differ by the model's calibration
  ///   error, which a difference of the two would turn into a speed. NaN also within h frames
  ///   of either end of the recording.
  std::vector<double> angularSpeed_rad_s;
};

struct MarkerReference {
  double rate_hz = 0.0;
  /// The baseline of every SensorReference::angularSpeed_rad_s, s (0: neighbouring frames).
  double angularSpeedBaseline_s = 0.0;
  std::vector<SensorReference> sensors;
  /// For people: recording markers not in the model, model markers not in the recording, a
  /// sensor without plate markers or off the rigid putter.
  std::vector<std::string> notes;
};

/// The reference of every sensor of `model` from `markers`, with the angular speeds over
/// `angularSpeedBaseline_s` (s; see angularSpeed_rad_s(); the time sync of a trial uses
/// ValidationSettings::syncSpeedBaseline_s, trial_validation.h). Throws std::invalid_argument
/// when the model is invalid (model::findProblem), the recording's rate is not positive, its
/// position matrix does not have 3 columns per name, the options break
/// markerReferenceOptionsSchema(), the baseline is negative or not finite, or two
/// recording markers match one model marker.
MarkerReference computeMarkerReference(const model::PutterModel& model,
                                       const MarkerRecording& markers,
                                       const MarkerReferenceOptions& options = {},
                                       double angularSpeedBaseline_s = 0.0);

/// Angular speed |w| (rad/s) at each sample over a baseline of `baseline_s` (s): from the
/// orientations h samples before and after, angle(q[k-h]^-1 q[k+h]) / (t[k+h] - t[k-h]),
/// with h = max(1, round(baseline_s / 2 / T)) and T the mean sample period. NaN unless both
/// are valid (so within h samples of either end too). A baseline below 3 periods,
/// including the default 0, uses the neighbouring samples (h = 1).
///
/// Why a baseline: differencing divides the orientation noise by the baseline while the
/// stroke's speed changes over tenths of a second, so a wider baseline keeps the stroke and
/// loses the noise (up to about 0.1 s; time_sync.h). The difference is symmetric about t[k],
/// so it smooths the speed without shifting it in time.
///
/// Throws std::invalid_argument when baseline_s is negative or not finite, or the
/// trajectory's orientations and times differ in count.
std::vector<double> angularSpeed_rad_s(const Trajectory& trajectory, double baseline_s = 0.0);

}  // namespace puttkin::validation
