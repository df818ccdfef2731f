#include "core/validation/trial_validation.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/estimation/pipeline.h"

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Two samples are on one time base when their times differ by at most this (as metrics.h).
constexpr double kTimeTolerance_s = 1e-6;

void validateImus(const model::PutterModel& model, const std::vector<ImuRecording>& imus,
                  const ValidationSettings& settings) {
  estimation::checkSensorCount(model, imus.size());
  const ImuRecording& first = imus.front();
  for (std::size_t s = 0; s < imus.size(); ++s) {
    const ImuRecording& imu = imus[s];
    const std::string name = "trial validation: the IMU of sensor '" + model.sensors[s].name + "'";
    if (!imu.hasGyro || imu.gyro_rad_s.rows() != static_cast<Eigen::Index>(imu.size())) {
      throw std::invalid_argument(name + " has no gyroscope row per sample");
    }
    if (imu.size() != first.size() || imu.rate_hz != first.rate_hz) {
      throw std::invalid_argument(
          name + " is not sample-aligned with the first (" + std::to_string(imu.size()) +
          " samples at " + std::to_string(imu.rate_hz) + " Hz against " +
          std::to_string(first.size()) + " at " + std::to_string(first.rate_hz) + " Hz)");
    }
    for (std::size_t k = 0; k < imu.size(); ++k) {
      if (!(std::abs(imu.time_s[k] - first.time_s[k]) <= kTimeTolerance_s)) {
        throw std::invalid_argument(name + " is not sample-aligned with the first (sample " +
                                    std::to_string(k) + ")");
      }
    }
  }
  settings::requireValid(validationSettingsSchema(), settings, "trial validation");
}

std::string describe(const std::string& sensor, const TimeSyncResult& sync) {
  char numbers[120];
  std::snprintf(numbers, sizeof numbers, "offset %.5f s, correlation %.4f", sync.offset_s,
                sync.peakCorrelation);
  return sensor + ": " + (sync.ok() ? std::string(numbers) : std::string(toString(sync.status)));
}

/// Whether `candidate` is a better sync than `best`: an ok one beats any other, then the
/// higher peak correlation (a NaN correlation is the worst).
bool better(const TimeSyncResult& candidate, const TimeSyncResult& best) {
  if (candidate.ok() != best.ok()) return candidate.ok();
  if (std::isnan(candidate.peakCorrelation)) return false;
  return std::isnan(best.peakCorrelation) || candidate.peakCorrelation > best.peakCorrelation;
}

/// Every sample at `time_s` invalid, NaN.
Trajectory invalidTrajectory(const std::vector<double>& time_s) {
  Trajectory trajectory;
  trajectory.time_s = time_s;
  trajectory.orientation.assign(time_s.size(), Eigen::Quaterniond(kNaN, kNaN, kNaN, kNaN));
  trajectory.position_m.setConstant(static_cast<Eigen::Index>(time_s.size()), 3, kNaN);
  trajectory.velocity_m_s = trajectory.position_m;
  trajectory.valid.assign(time_s.size(), false);
  return trajectory;
}

void requireRange(const estimation::SampleRange& range, const std::vector<double>& time_s,
                  const char* what) {
  const std::size_t samples = time_s.size();
  if (range.begin > range.end || range.end > samples) {
    throw std::invalid_argument(std::string("trial validation: the ") + what + " [" +
                                std::to_string(range.begin) + ", " + std::to_string(range.end) +
                                ") does not lie within the " + std::to_string(samples) +
                                " samples");
  }
  const bool beginMatches =
      range.begin == samples || std::abs(time_s[range.begin] - range.begin_s) <= kTimeTolerance_s;
  const bool endMatches =
      range.end == samples || std::abs(time_s[range.end] - range.end_s) <= kTimeTolerance_s;
  if (!beginMatches || !endMatches) {
    throw std::invalid_argument(std::string("trial validation: the ") + what +
                                " is not on the estimates' time base");
  }
}

}  // namespace

TrialReference prepareReference(const model::PutterModel& model, const MarkerRecording& markers,
                                const std::vector<ImuRecording>& imus,
                                const ValidationSettings& settings) {
  validateImus(model, imus, settings);
  TrialReference reference;
  reference.markers =
      computeMarkerReference(model, markers, settings.reference, settings.syncSpeedBaseline_s);

  // One sync per sensor, each IMU against its own reference; the one with the highest
  // correlation is the trial's (the header says why).
  std::string others;
  std::size_t chosen = 0;
  std::vector<TimeSyncResult> syncs;
  for (std::size_t s = 0; s < imus.size(); ++s) {
    syncs.push_back(findTimeOffset(gyroSpeed_rad_s(imus[s].gyro_rad_s), imus[s].rate_hz,
                                   reference.markers.sensors[s].angularSpeed_rad_s,
                                   reference.markers.rate_hz, settings.sync));
    if (s > 0 && better(syncs[s], syncs[chosen])) chosen = s;
  }
  for (std::size_t s = 0; s < syncs.size(); ++s) {
    if (s == chosen) continue;
    others += (others.empty() ? "" : "; ") + describe(model.sensors[s].name, syncs[s]);
  }
  reference.sync = syncs[chosen];
  reference.sync.message = "sensor '" + model.sensors[chosen].name +
                           "': " + reference.sync.message +
                           (others.empty() ? "" : " [" + others + "]");

  const std::vector<double>& imuTime_s = imus.front().time_s;
  for (const SensorReference& sensor : reference.markers.sensors) {
    reference.onImuClock.push_back(
        reference.sync.ok() ? resampleOntoImuClock(sensor.trajectory, imuTime_s,
                                                   reference.sync.offset_s, settings.resample)
                            : invalidTrajectory(imuTime_s));
  }
  return reference;
}

PipelineValidation validateEstimates(const TrialReference& reference,
                                     const std::vector<Trajectory>& estimates,
                                     const estimation::PhaseSegmentation& phases) {
  const std::size_t sensors = reference.onImuClock.size();
  if (sensors == 0 || reference.markers.sensors.size() != sensors) {
    throw std::invalid_argument("trial validation: the reference holds " +
                                std::to_string(reference.markers.sensors.size()) + " sensors and " +
                                std::to_string(sensors) + " trajectories on the IMU clock");
  }
  if (estimates.size() != sensors) {
    throw std::invalid_argument("trial validation: " + std::to_string(estimates.size()) +
                                " estimated trajectories for " + std::to_string(sensors) +
                                " reference sensors");
  }
  const std::vector<double>& time_s = reference.onImuClock.front().time_s;
  for (std::size_t s = 0; s < sensors; ++s) {
    const Trajectory& estimate = estimates[s];
    const Trajectory& onImuClock = reference.onImuClock[s];
    const std::string name = reference.markers.sensors[s].name;
    if (estimate.size() != time_s.size() || onImuClock.size() != time_s.size()) {
      throw std::invalid_argument("trial validation: the estimate of sensor '" + name + "' has " +
                                  std::to_string(estimate.size()) + " samples, the reference " +
                                  std::to_string(onImuClock.size()) + " (" +
                                  std::to_string(time_s.size()) + " IMU samples)");
    }
    for (std::size_t k = 0; k < time_s.size(); ++k) {
      if (!(std::abs(estimate.time_s[k] - time_s[k]) <= kTimeTolerance_s) ||
          !(std::abs(onImuClock.time_s[k] - time_s[k]) <= kTimeTolerance_s)) {
        throw std::invalid_argument("trial validation: the estimate of sensor '" + name +
                                    "' is not on the reference's time base (sample " +
                                    std::to_string(k) + ")");
      }
    }
  }
  requireRange(phases.staticBefore, time_s, "first static window");
  requireRange(phases.swing, time_s, "swing");
  if (phases.staticBefore.size() == 0) {
    throw std::invalid_argument("trial validation: the first static window is empty");
  }

  // The window's samples [begin, end): StaticWindow includes both its ends.
  const StaticWindow window{time_s[phases.staticBefore.begin], time_s[phases.staticBefore.end - 1]};
  std::vector<SensorTrajectories> pairs;
  for (std::size_t s = 0; s < sensors; ++s)
    pairs.push_back({estimates[s], reference.onImuClock[s]});

  PipelineValidation validation;
  validation.alignment = alignFrames(pairs, window);
  for (std::size_t s = 0; s < sensors; ++s) {
    SensorValidation sensor;
    sensor.sensor = reference.markers.sensors[s].name;
    sensor.estimateInLab = validation.alignment.ok()
                               ? toLabFrame(estimates[s], validation.alignment.labFromNav)
                               : invalidTrajectory(time_s);
    sensor.metrics = validationMetrics(reference.onImuClock[s], sensor.estimateInLab,
                                       phases.swing.begin, phases.swing.end);
    validation.sensors.push_back(std::move(sensor));
  }
  return validation;
}

}  // namespace puttkin::validation
