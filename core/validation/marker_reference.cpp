#include "core/validation/marker_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/validation/low_pass.h"
#include "core/validation/rigid_fit.h"

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The recording's column of every model marker (nothing when absent); notes what does not
/// match.
std::vector<std::optional<std::size_t>> matchMarkers(const model::PutterModel& model,
                                                     const MarkerRecording& markers,
                                                     std::vector<std::string>& notes) {
  std::vector<std::optional<std::size_t>> recordingIndexOfModel(model.markers.size());
  std::string ignored;
  for (std::size_t j = 0; j < markers.markerCount(); ++j) {
    const auto modelIndex = model.findMarker(model::markerNameInModel(markers.names[j]));
    if (!modelIndex) {
      ignored += (ignored.empty() ? "" : ", ") + markers.names[j];
      continue;
    }
    if (recordingIndexOfModel[*modelIndex]) {
      throw std::invalid_argument("recording markers '" +
                                  markers.names[*recordingIndexOfModel[*modelIndex]] + "' and '" +
                                  markers.names[j] + "' both match the model's marker '" +
                                  model.markers[*modelIndex].name + "'");
    }
    recordingIndexOfModel[*modelIndex] = j;
  }
  if (!ignored.empty()) notes.push_back("recording markers not in the model, ignored: " + ignored);
  for (std::size_t m = 0; m < model.markers.size(); ++m) {
    if (!recordingIndexOfModel[m]) {
      notes.push_back("model marker '" + model.markers[m].name + "' is not in the recording");
    }
  }
  return recordingIndexOfModel;
}

/// Markers fitted together: their recording columns and their positions in the putter's body
/// frame (frame 0 at zero joint angles, in which the whole rigid putter is fixed).
struct MarkerSet {
  std::vector<std::size_t> recordingIndex;
  Eigen::Matrix3Xd body_m;

  std::size_t size() const { return recordingIndex.size(); }
};

template <typename Predicate>
MarkerSet markerSet(const model::PutterModel& model, const model::PutterFrames& body,
                    const std::vector<std::optional<std::size_t>>& recordingIndexOfModel,
                    Predicate belongs) {
  MarkerSet set;
  std::vector<Eigen::Vector3d> positions;
  for (std::size_t m = 0; m < model.markers.size(); ++m) {
    if (!recordingIndexOfModel[m] || !belongs(model.markers[m])) continue;
    set.recordingIndex.push_back(*recordingIndexOfModel[m]);
    positions.push_back(body.markers_m[m]);
  }
  set.body_m.resize(3, static_cast<Eigen::Index>(positions.size()));
  for (std::size_t i = 0; i < positions.size(); ++i) {
    set.body_m.col(static_cast<Eigen::Index>(i)) = positions[i];
  }
  return set;
}

RigidFitResult fitFrame(const MarkerSet& set, const MarkerRecording& markers, std::size_t frame) {
  Eigen::Matrix3Xd measured_m(3, static_cast<Eigen::Index>(set.size()));
  for (std::size_t i = 0; i < set.size(); ++i) {
    measured_m.col(static_cast<Eigen::Index>(i)) = markers.position(frame, set.recordingIndex[i]);
  }
  return fitRigid(set.body_m, measured_m);
}

bool acceptable(const RigidFitResult& fit, const MarkerReferenceOptions& options) {
  return fit.ok() && fit.pointsUsed >= options.minMarkers && fit.rms_m <= options.maxFitRms_m;
}

void validate(const model::PutterModel& model, const MarkerRecording& markers,
              const MarkerReferenceOptions& options) {
  model::requireValid(model);
  if (!(markers.rate_hz > 0.0)) {
    throw std::invalid_argument("marker reference: the recording's rate must be positive");
  }
  if (markers.positions_m.cols() != static_cast<Eigen::Index>(3 * markers.markerCount())) {
    throw std::invalid_argument("marker reference: " + std::to_string(markers.markerCount()) +
                                " marker names but " + std::to_string(markers.positions_m.cols()) +
                                " position columns");
  }
  settings::requireValid(markerReferenceOptionsSchema(), options, "marker reference");
}

/// Frames [first, last) of the trajectory (valid, from one kind of fit) through the zero-phase
/// low-pass. The orientation's quaternion components are filtered after making each one the
/// same sign as the last (q and -q are one rotation) and normalised again: for the small
/// turn within the filter's few frames that is the rotation mean to well below the noise.
void lowPassRun(Trajectory& trajectory, std::size_t first, std::size_t last, double cutoff_hz,
                double rate_hz) {
  const auto n = static_cast<Eigen::Index>(last - first);
  Eigen::MatrixXd columns(n, 7);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t j = first + static_cast<std::size_t>(i);
    Eigen::Vector4d q = trajectory.orientation[j].coeffs();
    if (i > 0 && q.dot(columns.row(i - 1).head<4>().transpose()) < 0.0) q = -q;
    columns.row(i).head<4>() = q.transpose();
    columns.row(i).tail<3>() = trajectory.position_m.row(static_cast<Eigen::Index>(j));
  }
  for (Eigen::Index c = 0; c < columns.cols(); ++c) {
    columns.col(c) = lowPassZeroPhase(columns.col(c), cutoff_hz, rate_hz);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t j = first + static_cast<std::size_t>(i);
    const Eigen::Vector4d q = columns.row(i).head<4>().transpose();
    trajectory.orientation[j].coeffs() = q.normalized();
    trajectory.position_m.row(static_cast<Eigen::Index>(j)) = columns.row(i).tail<3>();
  }
}

/// Each run of consecutive frames with the same accepted kind of fit through lowPassRun. A
/// plate and a whole-putter fit differ by the model's calibration error, so a change of
/// source ends a run rather than being smoothed into a ramp.
void lowPassPoses(SensorReference& reference, double cutoff_hz, double rate_hz) {
  const std::size_t frames = reference.trajectory.size();
  std::size_t first = 0;
  while (first < frames) {
    const FitSource source = reference.source[first];
    std::size_t last = first + 1;
    while (last < frames && reference.source[last] == source) ++last;
    if (source != FitSource::Skipped && last - first >= 2) {
      lowPassRun(reference.trajectory, first, last, cutoff_hz, rate_hz);
    }
    first = last;
  }
}

/// An empty (all invalid) trajectory of `frames` frames on the SP clock.
Trajectory invalidTrajectory(std::size_t frames, double rate_hz) {
  Trajectory trajectory;
  for (std::size_t j = 0; j < frames; ++j)
    trajectory.time_s.push_back(static_cast<double>(j) / rate_hz);
  trajectory.orientation.assign(frames, Eigen::Quaterniond(kNaN, kNaN, kNaN, kNaN));
  trajectory.position_m.setConstant(static_cast<Eigen::Index>(frames), 3, kNaN);
  trajectory.velocity_m_s.setConstant(static_cast<Eigen::Index>(frames), 3, kNaN);
  trajectory.valid.assign(frames, false);
  return trajectory;
}

/// Central differences of the positions where both neighbours are valid.
void fillVelocity(Trajectory& trajectory) {
  for (std::size_t j = 1; j + 1 < trajectory.size(); ++j) {
    if (!trajectory.isValid(j - 1) || !trajectory.isValid(j + 1)) continue;
    const auto before = static_cast<Eigen::Index>(j - 1), after = static_cast<Eigen::Index>(j + 1);
    trajectory.velocity_m_s.row(static_cast<Eigen::Index>(j)) =
        (trajectory.position_m.row(after) - trajectory.position_m.row(before)) /
        (trajectory.time_s[j + 1] - trajectory.time_s[j - 1]);
  }
}

void validateBaseline(double baseline_s) {
  if (!(baseline_s >= 0.0) || !std::isfinite(baseline_s)) {
    throw std::invalid_argument("angular speed: the baseline must be finite and not negative");
  }
}

/// Samples before and after for a baseline at a sample period; `samples` (no sample has both)
/// when the baseline spans the whole recording.
std::size_t halfBaselineSamples(double baseline_s, double period_s, std::size_t samples) {
  const double half = period_s > 0.0 ? 0.5 * baseline_s / period_s : 0.0;
  if (!(half < static_cast<double>(samples))) return samples;
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(half)));
}

/// The rotation angle from `before` to `after` over their time difference.
double angularSpeed(const Eigen::Quaterniond& before, const Eigen::Quaterniond& after,
                    double before_s, double after_s) {
  return before.angularDistance(after) / (after_s - before_s);
}

}  // namespace

MarkerReference computeMarkerReference(const model::PutterModel& model,
                                       const MarkerRecording& markers,
                                       const MarkerReferenceOptions& options,
                                       double angularSpeedBaseline_s) {
  validate(model, markers, options);
  validateBaseline(angularSpeedBaseline_s);
  MarkerReference reference;
  reference.rate_hz = markers.rate_hz;
  reference.angularSpeedBaseline_s = angularSpeedBaseline_s;
  const std::vector<std::optional<std::size_t>> recordingIndexOfModel =
      matchMarkers(model, markers, reference.notes);
  const model::PutterFrames body = model::forwardKinematics(model, model::zeroPose(model));
  const std::size_t firstRigidLink = model.revoluteCount();
  const std::size_t frames = markers.frameCount();
  const bool lowPass = options.lowPassCutoff_hz > 0.0;
  const bool lowPassPossible =
      options.lowPassCutoff_hz < kMaxLowPassCutoffPerRate * markers.rate_hz;
  if (lowPass && !lowPassPossible) {
    reference.notes.push_back(
        "poses not low-passed: the " + std::to_string(options.lowPassCutoff_hz) +
        " Hz cutoff is not below 0.4 x the recording's " + std::to_string(markers.rate_hz) + " Hz");
  }

  const bool usePlate = options.mode != ReferenceMode::WholePutterOnly;
  const bool useWholePutter = options.mode != ReferenceMode::PlateOnly;
  // One whole-putter fit per frame serves every sensor.
  std::vector<RigidFitResult> wholePutterFits;
  if (useWholePutter) {
    const MarkerSet wholePutter = markerSet(
        model, body, recordingIndexOfModel,
        [firstRigidLink](const model::Marker& marker) { return marker.link >= firstRigidLink; });
    if (wholePutter.size() < options.minMarkers) {
      reference.notes.push_back("only " + std::to_string(wholePutter.size()) +
                                " markers of the rigid putter are in the recording");
    }
    for (std::size_t j = 0; j < frames; ++j)
      wholePutterFits.push_back(fitFrame(wholePutter, markers, j));
  }
  // The rigid putter's |w| from the whole-putter fits (angularSpeed_rad_s in the header): one
  // for every sensor on it.
  const std::size_t half =
      halfBaselineSamples(angularSpeedBaseline_s, 1.0 / markers.rate_hz, frames);
  const auto frameTime = [&markers](std::size_t j) { return markers.time_s(j); };
  std::vector<double> wholePutterSpeed(frames, kNaN);
  if (useWholePutter) {
    for (std::size_t j = half; j + half < frames; ++j) {
      const RigidFitResult& before = wholePutterFits[j - half];
      const RigidFitResult& after = wholePutterFits[j + half];
      if (!acceptable(before, options) || !acceptable(after, options)) continue;
      wholePutterSpeed[j] = angularSpeed(Eigen::Quaterniond(before.bodyToWorld.linear()),
                                         Eigen::Quaterniond(after.bodyToWorld.linear()),
                                         frameTime(j - half), frameTime(j + half));
    }
  }

  for (std::size_t s = 0; s < model.sensors.size(); ++s) {
    const model::Sensor& sensor = model.sensors[s];
    const Eigen::Isometry3d& sensorInBody = body.sensors[s];
    const MarkerSet plate =
        markerSet(model, body, recordingIndexOfModel,
                  [&sensor](const model::Marker& marker) { return marker.link == sensor.link; });
    if (usePlate && plate.size() < options.minMarkers) {
      reference.notes.push_back("sensor '" + sensor.name + "' has " + std::to_string(plate.size()) +
                                " plate markers in the recording");
    }
    // A sensor on a joint link does not move with the rigid putter.
    const bool onRigidPutter = sensor.link >= firstRigidLink;
    if (useWholePutter && !onRigidPutter) {
      reference.notes.push_back("sensor '" + sensor.name +
                                "' is not on the rigid putter: no whole-putter fit");
    }

    SensorReference sensorReference;
    sensorReference.name = sensor.name;
    sensorReference.trajectory = invalidTrajectory(frames, markers.rate_hz);
    sensorReference.source.assign(frames, FitSource::Skipped);
    sensorReference.fitRms_m.assign(frames, kNaN);
    sensorReference.markersUsed.assign(frames, 0);
    Trajectory& trajectory = sensorReference.trajectory;
    for (std::size_t j = 0; j < frames; ++j) {
      RigidFitResult fit;
      if (usePlate) fit = fitFrame(plate, markers, j);
      if (acceptable(fit, options)) {
        sensorReference.source[j] = FitSource::Plate;
        ++sensorReference.framesByPlate;
      } else if (useWholePutter && onRigidPutter && acceptable(wholePutterFits[j], options)) {
        fit = wholePutterFits[j];
        sensorReference.source[j] = FitSource::WholePutter;
        ++sensorReference.framesByWholePutter;
      } else {
        ++sensorReference.framesSkipped;
        continue;
      }
      const Eigen::Isometry3d sensorToLab = fit.bodyToWorld * sensorInBody;
      trajectory.orientation[j] = Eigen::Quaterniond(sensorToLab.linear());
      trajectory.position_m.row(static_cast<Eigen::Index>(j)) =
          sensorToLab.translation().transpose();
      trajectory.valid[j] = true;
      sensorReference.fitRms_m[j] = fit.rms_m;
      sensorReference.markersUsed[j] = fit.pointsUsed;
    }
    // The sync's speeds below come from the frames' own fits, as measured (time_sync.h).
    const std::vector<Eigen::Quaterniond> fittedOrientation = trajectory.orientation;
    if (lowPass && lowPassPossible) {
      lowPassPoses(sensorReference, options.lowPassCutoff_hz, markers.rate_hz);
    }
    fillVelocity(trajectory);
    std::vector<double>& speed = sensorReference.angularSpeed_rad_s;
    speed.assign(frames, kNaN);
    for (std::size_t j = half; j + half < frames; ++j) {
      if (useWholePutter && onRigidPutter && !std::isnan(wholePutterSpeed[j])) {
        speed[j] = wholePutterSpeed[j];
      } else if (sensorReference.source[j - half] == FitSource::Plate &&
                 sensorReference.source[j + half] == FitSource::Plate) {
        speed[j] = angularSpeed(fittedOrientation[j - half], fittedOrientation[j + half],
                                frameTime(j - half), frameTime(j + half));
      }
    }
    reference.sensors.push_back(std::move(sensorReference));
  }
  return reference;
}

std::vector<double> angularSpeed_rad_s(const Trajectory& trajectory, double baseline_s) {
  validateBaseline(baseline_s);
  const std::size_t samples = trajectory.size();
  requireConsistentShape(trajectory, "angular speed: the trajectory", kOrientationPart);
  std::vector<double> speed(samples, kNaN);
  if (samples < 3) return speed;
  const double period_s =
      (trajectory.time_s.back() - trajectory.time_s.front()) / static_cast<double>(samples - 1);
  const std::size_t half = halfBaselineSamples(baseline_s, period_s, samples);
  for (std::size_t k = half; k + half < samples; ++k) {
    if (!trajectory.isValid(k - half) || !trajectory.isValid(k + half)) continue;
    speed[k] = angularSpeed(trajectory.orientation[k - half], trajectory.orientation[k + half],
                            trajectory.time_s[k - half], trajectory.time_s[k + half]);
  }
  return speed;
}

}  // namespace puttkin::validation
