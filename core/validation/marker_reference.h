#pragma once
// The reference pose of each IMU from the marker recording (stereophotogrammetry, SP) and
// the calibrated putter model (METHOD.md section 7): per frame, a rigid fit (rigid_fit.h) of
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

struct MarkerReferenceOptions {
  ReferenceMode mode = ReferenceMode::PlateThenWholePutter;
  /// A fit whose RMS marker residual exceeds this (m) is refused (a mislabelled or knocked
  /// marker); with PlateThenWholePutter the whole putter is tried next. Default 2 mm, the
  /// calibration's usable limit; 0.3 mm marker noise gives about 0.4 mm.
  double maxFitRms_m = 0.002;
  /// Visible markers a fit needs, in either mode; at least 3.
  std::size_t minMarkers = 3;
};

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
  /// |w| (rad/s) per frame from the reference orientations (angularSpeed_rad_s()), for the
  /// time sync.
  std::vector<double> angularSpeed_rad_s;
};

struct MarkerReference {
  double rate_hz = 0.0;
  std::vector<SensorReference> sensors;
  /// For people: recording markers not in the model, model markers not in the recording, a
  /// sensor without plate markers or off the rigid putter.
  std::vector<std::string> notes;
};

/// The reference of every sensor of `model` from `markers`. Throws std::invalid_argument when
/// the model is invalid (model::findProblem), the recording's rate is not positive, its
/// position matrix does not have 3 columns per name, the options are out of range
/// (minMarkers < 3, maxFitRms_m not positive), or two recording markers match one model
/// marker.
MarkerReference computeMarkerReference(const model::PutterModel& model,
                                       const MarkerRecording& markers,
                                       const MarkerReferenceOptions& options = {});

/// Angular speed |w| (rad/s) at each sample from the orientations of the samples before and
/// after: angle(q[k-1]^-1 q[k+1]) / (t[k+1] - t[k-1]). NaN unless both neighbours are valid
/// (so at the first and last sample too).
std::vector<double> angularSpeed_rad_s(const Trajectory& trajectory);

}  // namespace puttkin::validation
