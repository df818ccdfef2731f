#include "core/sim/stroke_simulator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/common/rotation.h"
#include "core/common/units.h"
#include "core/sim/simulator_degrees.h"

namespace puttkin::sim {
namespace {

constexpr double kGravity_m_s2 = 9.81;      // g = (0, 0, -9.81) in the world (docs/SIMULATOR.md)
constexpr double kDerivativeStep_s = 2e-5;  // central differences of the analytic motion
constexpr double kTickRate_hz = 1e4;        // MT Manager SampleTimeFine

double uniform(std::mt19937_64& random, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(random);
}

Eigen::Vector3d gaussian(std::mt19937_64& random, double sigma) {
  std::normal_distribution<double> normal(0.0, sigma);
  return {normal(random), normal(random), normal(random)};
}

// Rotation `rotation` about the point `point`.
Eigen::Isometry3d rotateAbout(const Eigen::Vector3d& point, const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = rotation;
  transform.translation() = point - rotation * point;
  return transform;
}

// The putter at address on the mat, and the geometry of its pendulum.
struct Placement {
  Eigen::Isometry3d matFromBase = Eigen::Isometry3d::Identity();
  Eigen::Vector3d gripTop_m, shaftAxis, pivot_m, swingAxis, target;
};

Placement placeAtAddress(const model::PutterModel& putter, const StrokeProfile& profile,
                         double shaftLean_rad) {
  const model::PutterFrames frames = model::forwardKinematics(putter, model::zeroPose(putter));
  // The last link is the head frame: x out of the face, z up from the sole (the model's
  // convention). At address it sits square to the target (x), leaned forward about the
  // heel-toe axis by the shaft lean.
  const Eigen::Isometry3d& head = frames.links.back();
  const Eigen::Matrix3d matFromHead =
      Eigen::AngleAxisd(shaftLean_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Placement placement;
  placement.matFromBase.linear() = matFromHead * head.linear().transpose();
  const Eigen::Matrix3d& rotation = placement.matFromBase.linear();
  // The lowest point of the rigid putter's frames rests on the mat; the head centre is
  // above the mat origin.
  double lowest_m = 0.0;
  for (std::size_t link = putter.revoluteCount(); link < frames.links.size(); ++link) {
    lowest_m = std::min(lowest_m, (rotation * frames.links[link].translation()).z());
  }
  const Eigen::Vector3d headCentre = rotation * head.translation();
  placement.matFromBase.translation() =
      Eigen::Vector3d(-headCentre.x(), -headCentre.y(), -lowest_m);

  placement.gripTop_m = placement.matFromBase.translation();
  const Eigen::Vector3d headCentre_m = placement.matFromBase * head.translation();
  placement.shaftAxis = (placement.gripTop_m - headCentre_m).normalized();
  placement.pivot_m = headCentre_m + profile.pivotToHead_m * placement.shaftAxis;
  placement.target = Eigen::Vector3d::UnitX();
  // Positive swing moves the head towards the target: the axis is target x up.
  placement.swingAxis = Eigen::AngleAxisd(profile.pathAngle_rad, Eigen::Vector3d::UnitZ()) *
                        placement.target.cross(Eigen::Vector3d::UnitZ()).normalized();
  return placement;
}

// Frame 0 of the putter in the mat frame at one instant of the stroke.
Eigen::Isometry3d bodyPose(const Placement& placement, const StrokeSample& sample) {
  const Eigen::Isometry3d face =
      rotateAbout(placement.gripTop_m,
                  Eigen::AngleAxisd(sample.face_rad, placement.shaftAxis).toRotationMatrix());
  Eigen::Isometry3d swing =
      rotateAbout(placement.pivot_m,
                  Eigen::AngleAxisd(sample.swing_rad, placement.swingAxis).toRotationMatrix() *
                      rotationMatrixFromVector(sample.tremorRotation_rad));
  swing.pretranslate(sample.sway_m * placement.target + sample.tremorShift_m);
  return swing * face * placement.matFromBase;
}

struct SensorKinematics {
  Eigen::Vector3d specificForce_m_s2;  // sensor frame
  Eigen::Vector3d rate_rad_s;          // sensor frame
};

// Specific force and angular rate of a sensor at t, by central differences of the motion.
SensorKinematics sensorKinematics(const StrokeMotion& motion, const Placement& placement,
                                  const Eigen::Isometry3d& baseFromSensor, double t_s) {
  const double h = kDerivativeStep_s;
  const Eigen::Isometry3d before = bodyPose(placement, motion.at(t_s - h)) * baseFromSensor;
  const Eigen::Isometry3d now = bodyPose(placement, motion.at(t_s)) * baseFromSensor;
  const Eigen::Isometry3d after = bodyPose(placement, motion.at(t_s + h)) * baseFromSensor;
  const Eigen::Vector3d acceleration =
      (after.translation() - 2.0 * now.translation() + before.translation()) / (h * h);
  SensorKinematics kinematics;
  kinematics.rate_rad_s =
      rotationVector(Eigen::Matrix3d(before.linear().transpose() * after.linear())) / (2.0 * h);
  kinematics.specificForce_m_s2 =
      now.linear().transpose() * (acceleration + Eigen::Vector3d(0.0, 0.0, kGravity_m_s2));
  return kinematics;
}

void validate(const TrialSimulationSettings& settings) {
  if (!(settings.imuRate_hz > 0.0) || !(settings.truthRate_hz >= 1000.0) ||
      settings.truthRate_hz < settings.imuRate_hz) {
    throw std::invalid_argument("simulation needs truthRate_hz >= 1000 and >= imuRate_hz > 0");
  }
  if (!(settings.markers.rate_hz > 0.0)) {
    throw std::invalid_argument("marker rate must be positive");
  }
}

Eigen::Isometry3d randomLabFromMat(std::mt19937_64& random) {
  Eigen::Isometry3d labFromMat = Eigen::Isometry3d::Identity();
  labFromMat.linear() =
      Eigen::AngleAxisd(uniform(random, -kPi, kPi), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  labFromMat.translation() =
      Eigen::Vector3d(uniform(random, -1.5, 1.5), uniform(random, -1.5, 1.5), 0.0);
  return labFromMat;
}

// Markers of `putter` at the given IMU-clock instants, in the lab frame, with noise and
// occlusions.
MarkerRecording captureMarkers(const model::PutterModel& putter, const StrokeMotion& motion,
                               const Placement& placement, const Eigen::Isometry3d& labFromMat,
                               const MarkerCaptureSettings& settings, double first_s, double last_s,
                               std::mt19937_64& random) {
  const model::PutterFrames frames = model::forwardKinematics(putter, model::zeroPose(putter));
  MarkerRecording markers;
  markers.rate_hz = settings.rate_hz;
  markers.sourceUnits = "mm";
  markers.provenance.format = "simulated";
  for (const model::Marker& marker : putter.markers)
    markers.names.push_back("Putter:" + marker.name);
  const auto frameCount =
      static_cast<Eigen::Index>(std::floor((last_s - first_s) * settings.rate_hz)) + 1;
  const auto markerCount = static_cast<Eigen::Index>(putter.markers.size());
  markers.positions_m.resize(frameCount, 3 * markerCount);
  std::normal_distribution<double> noise(0.0, settings.noise_m);
  for (Eigen::Index frame = 0; frame < frameCount; ++frame) {
    const double t_s = first_s + static_cast<double>(frame) / settings.rate_hz;
    const Eigen::Isometry3d labFromBase = labFromMat * bodyPose(placement, motion.at(t_s));
    for (Eigen::Index m = 0; m < markerCount; ++m) {
      const Eigen::Vector3d position = labFromBase * frames.markers_m[static_cast<std::size_t>(m)] +
                                       Eigen::Vector3d(noise(random), noise(random), noise(random));
      markers.positions_m.block<1, 3>(frame, 3 * m) = position.transpose();
    }
  }
  std::poisson_distribution<int> gapCount(settings.meanGapsPerTrial);
  const int gaps = gapCount(random);
  for (int gap = 0; gap < gaps && markerCount > 0; ++gap) {
    const auto marker = std::uniform_int_distribution<Eigen::Index>(0, markerCount - 1)(random);
    const auto length = static_cast<Eigen::Index>(
        std::ceil(uniform(random, settings.gapMin_s, settings.gapMax_s) * settings.rate_hz));
    const auto start = std::uniform_int_distribution<Eigen::Index>(0, frameCount - 1)(random);
    const Eigen::Index rows = std::min(length, frameCount - start);
    markers.positions_m.block(start, 3 * marker, rows, 3)
        .setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return markers;
}

}  // namespace

SimulatedTrial simulateTrial(const model::PutterModel& putter,
                             const TrialSimulationSettings& settings, std::uint64_t seed) {
  validate(settings);
  model::requireValid(putter);
  std::mt19937_64 random(seed);
  SimulatedTrial trial;
  TrialTruth& truth = trial.truth;
  const StrokeProfile drawn = randomStrokeProfile(random());  // drawn always: same stream
  truth.profile = settings.profile.value_or(drawn);
  const StrokeMotion motion(truth.profile, random());
  truth.phases = motion.phases();
  truth.truthRate_hz = settings.truthRate_hz;
  const Placement placement =
      placeAtAddress(putter, truth.profile, simulatorRadians(uniform(random, 0.0, 4.0)));
  if (settings.randomMatPlacement) truth.labFromMat = randomLabFromMat(random);

  const double dt = 1.0 / settings.imuRate_hz;
  const auto samples = static_cast<Eigen::Index>(std::floor(truth.phases.end_s / dt)) + 1;
  for (Eigen::Index k = 0; k < samples; ++k) truth.time_s.push_back(static_cast<double>(k) * dt);
  const int subSamples = static_cast<int>(std::lround(settings.truthRate_hz / settings.imuRate_hz));

  const model::PutterFrames frames = model::forwardKinematics(putter, model::zeroPose(putter));
  const std::int64_t firstTick = std::uniform_int_distribution<std::int64_t>(0, 4000000000)(random);
  const double impactEnd_s = truth.phases.impact_s + truth.profile.impactDuration_s;
  // The head IMU (on the last link that carries one) rings after impact.
  std::size_t headSensor = 0;
  for (std::size_t s = 0; s < putter.sensors.size(); ++s) {
    if (putter.sensors[s].link >= putter.sensors[headSensor].link) headSensor = s;
  }

  for (std::size_t s = 0; s < putter.sensors.size(); ++s) {
    const Eigen::Isometry3d& baseFromSensor = frames.sensors[s];
    ImuRecording imu;
    imu.time_s = truth.time_s;
    imu.acc_m_s2.resize(samples, 3);
    imu.gyro_rad_s.resize(samples, 3);
    SensorTruth sensorTruth;
    sensorTruth.name = putter.sensors[s].name;
    sensorTruth.position_m.resize(samples, 3);
    sensorTruth.velocity_m_s.resize(samples, 3);
    const Eigen::Matrix3d sensorFromBase = baseFromSensor.linear().transpose();
    const Eigen::Matrix3d& headFrame = frames.links.back().linear();
    const Eigen::Vector3d ringAccAxis = sensorFromBase * headFrame.col(0);   // face normal
    const Eigen::Vector3d ringGyroAxis = sensorFromBase * headFrame.col(1);  // heel-toe
    for (Eigen::Index k = 0; k < samples; ++k) {
      const double t_s = truth.time_s[static_cast<std::size_t>(k)];
      // An MTw sample is the mean over its interval: average the truth within it. The ball
      // contact lasts a few ms, so the intervals around it get a finer average.
      const bool aroundContact = t_s + dt > truth.phases.impact_s && t_s - dt < impactEnd_s;
      const int averaged = aroundContact ? 16 * subSamples : subSamples;
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), rate = Eigen::Vector3d::Zero();
      for (int j = 0; j < averaged; ++j) {
        const double tj = t_s - 0.5 * dt + (j + 0.5) * dt / averaged;
        SensorKinematics kinematics = sensorKinematics(motion, placement, baseFromSensor, tj);
        if (s == headSensor && tj > impactEnd_s) {
          // A vibration of the mount: its velocity (and its rotation angle) relative to the
          // head is a damped sine that starts and ends at 0, so the ring adds no lasting
          // velocity or heading. The accelerometer sees that velocity's derivative, the gyro
          // the angle's; both are scaled to the amplitude settings at the first instant.
          const double since = tj - impactEnd_s, speed = truth.profile.impactHeadSpeed_m_s;
          const double omega = 2.0 * kPi * settings.ring.frequency_hz;
          const double decay = std::exp(-since / settings.ring.decay_s);
          const double wave = decay * (std::cos(omega * since) -
                                       std::sin(omega * since) / (omega * settings.ring.decay_s));
          kinematics.specificForce_m_s2 +=
              settings.ring.accPerHeadSpeed_m_s2_per_m_s * speed * wave * ringAccAxis;
          kinematics.rate_rad_s +=
              settings.ring.gyroPerHeadSpeed_rad_s_per_m_s * speed * wave * ringGyroAxis;
        }
        force += kinematics.specificForce_m_s2;
        rate += kinematics.rate_rad_s;
      }
      imu.acc_m_s2.row(k) = (force / averaged).transpose();
      imu.gyro_rad_s.row(k) = (rate / averaged).transpose();

      const double h = kDerivativeStep_s;
      const Eigen::Isometry3d labFromSensor =
          truth.labFromMat * bodyPose(placement, motion.at(t_s)) * baseFromSensor;
      const Eigen::Vector3d ahead =
          (truth.labFromMat * bodyPose(placement, motion.at(t_s + h)) * baseFromSensor)
              .translation();
      const Eigen::Vector3d behind =
          (truth.labFromMat * bodyPose(placement, motion.at(t_s - h)) * baseFromSensor)
              .translation();
      sensorTruth.orientation.emplace_back(labFromSensor.linear());
      sensorTruth.position_m.row(k) = labFromSensor.translation().transpose();
      sensorTruth.velocity_m_s.row(k) = ((ahead - behind) / (2.0 * h)).transpose();
    }
    sensorTruth.errors = drawImuErrors(settings.imuErrors, random);
    applyImuErrors(settings.imuErrors, sensorTruth.errors, settings.imuRate_hz, random,
                   imu.gyro_rad_s, imu.acc_m_s2, sensorTruth.gyroBias_rad_s,
                   sensorTruth.accBias_m_s2);
    imu.hasAcc = imu.hasGyro = true;
    imu.rate_hz = settings.imuRate_hz;
    imu.rateSource = RateSource::SampleTimeFine;
    imu.sampleTimeTickRate_hz = kTickRate_hz;
    for (double t_s : imu.time_s)
      imu.sampleTime_ticks.push_back(firstTick + std::llround(t_s * kTickRate_hz));
    imu.provenance.format = "simulated";
    imu.metadata["DeviceId"] = "00B4" + std::to_string(1000 + s);
    trial.imus.push_back(std::move(imu));
    truth.sensors.push_back(std::move(sensorTruth));
  }

  // The marker system starts later and stops earlier, on its own clock.
  const MarkerCaptureSettings& capture = settings.markers;
  truth.markerOffset_s = uniform(random, capture.startDelayMin_s, capture.startDelayMax_s);
  const double last_s =
      truth.phases.end_s - uniform(random, capture.stopEarlyMin_s, capture.stopEarlyMax_s);
  trial.markers = captureMarkers(putter, motion, placement, truth.labFromMat, capture,
                                 truth.markerOffset_s, last_s, random);
  return trial;
}

MarkerRecording simulateStaticCapture(const model::PutterModel& putter,
                                      const TrialSimulationSettings& settings, double duration_s,
                                      std::uint64_t seed) {
  validate(settings);
  model::requireValid(putter);
  std::mt19937_64 random(seed);
  StrokeProfile still = randomStrokeProfile(random());
  still.address_s = duration_s + 1.0;  // only the address (tremor) part is captured
  const StrokeMotion motion(still, random());
  const Placement placement =
      placeAtAddress(putter, still, simulatorRadians(uniform(random, 0.0, 4.0)));
  const Eigen::Isometry3d labFromMat =
      settings.randomMatPlacement ? randomLabFromMat(random) : Eigen::Isometry3d::Identity();
  return captureMarkers(putter, motion, placement, labFromMat, settings.markers, 0.0, duration_s,
                        random);
}

model::PutterModel perturbPutter(const model::PutterModel& nominal,
                                 const ModelPerturbation& perturbation, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  model::PutterModel putter = nominal;
  for (const model::DhParameterRef& parameter : nominal.freeParameters()) {
    const double range =
        model::isAngle(parameter.parameter) ? perturbation.angle_rad : perturbation.length_m;
    putter.rows[parameter.row].values[parameter.parameter] += uniform(random, -range, range);
  }
  for (model::Sensor& sensor : putter.sensors) {
    const Eigen::Vector3d axis = gaussian(random, 1.0).normalized();
    const double angle = uniform(random, 0.5, 1.0) * perturbation.sensorMount_rad;
    sensor.rotationSensorToLink =
        sensor.rotationSensorToLink * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  }
  return putter;
}

}  // namespace puttkin::sim
