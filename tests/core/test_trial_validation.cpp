// End-to-end validation of simulated trials: the sync recovers the simulator's clock offset from
// 0.3 mm markers to a quarter IMU sample (the neighbouring-frame plate speed does not), the
// truth fed in as an estimate scores at the marker reference's own noise floor, a known drift
// scores as predicted, bad inputs throw, and a sync that fails is reported without throwing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "core/common/units.h"
#include "core/estimation/phase_segmentation.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"
#include "core/validation/trial_validation.h"
#include "tests/test_support.h"

namespace puttkin::validation {
namespace {

const model::PutterModel& nominalPutter() {
  static const model::PutterModel putter =
      model::loadPutterModel(test::bundledPutterModelFile()).model;
  return putter;
}

// A simulated trial of the nominal putter (so the model the reference uses is exact and only
// the marker noise remains: 0.3 mm, occlusions included) and its phases from the IMUs.
struct SimulatedCase {
  sim::SimulatedTrial trial;
  estimation::PhaseSegmentation phases;
};

SimulatedCase simulatedCase(std::uint64_t seed) {
  SimulatedCase simulated{sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, seed),
                          {}};
  simulated.phases = estimation::segmentPhases(simulated.trial.imus[0], simulated.trial.imus[1]);
  return simulated;
}

// The default trial of the tests below, computed once.
const SimulatedCase& defaultCase() {
  static const SimulatedCase simulated = simulatedCase(7);
  return simulated;
}

Eigen::Isometry3d yawAndShift(double yaw_rad, const Eigen::Vector3d& translation_m) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  transform.translation() = translation_m;
  return transform;
}

// A "navigation" frame as a pipeline has one: turned about the vertical from the lab, with the
// first sensor at the origin at the first sample (all sensors share it).
Eigen::Isometry3d navFromLab(const sim::SimulatedTrial& trial) {
  const Eigen::Isometry3d turn = yawAndShift(0.83, Eigen::Vector3d::Zero());
  const Eigen::Vector3d start_m = trial.truth.sensors[0].position_m.row(0).transpose();
  return yawAndShift(0.83, -(turn * start_m));
}

// The truth of every sensor in that frame: what a perfect pipeline would estimate. The truth is
// the pose at the IMU sample times (instants t_k = k / rate, on the IMU clock), the times at
// which the reference is resampled, so nothing needs shifting (the IMU's samples are interval
// means centred on the same t_k).
std::vector<Trajectory> truthInNavigation(const sim::SimulatedTrial& trial) {
  const Eigen::Isometry3d transform = navFromLab(trial);
  std::vector<Trajectory> estimates;
  for (const sim::SensorTruth& truth : trial.truth.sensors) {
    Trajectory lab;
    lab.time_s = trial.truth.time_s;
    lab.orientation = truth.orientation;
    lab.position_m = truth.position_m;
    lab.velocity_m_s = truth.velocity_m_s;
    estimates.push_back(toLabFrame(lab, transform));
  }
  return estimates;
}

ValidationSettings wholePutterSettings() {
  ValidationSettings settings;
  settings.reference.mode = ReferenceMode::WholePutterOnly;
  return settings;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

TEST(SyncSpeed, DifferencesTheSamplesHalfABaselineAway) {
  Trajectory trajectory;
  constexpr double kRate_rad_s = 2.0, kDt_s = 0.01;
  for (int k = 0; k < 12; ++k) {
    trajectory.time_s.push_back(k * kDt_s);
    trajectory.orientation.emplace_back(
        Eigen::AngleAxisd(kRate_rad_s * k * kDt_s, Eigen::Vector3d(1, -2, 3).normalized()));
  }
  trajectory.valid.assign(12, true);
  trajectory.valid[6] = false;
  const std::vector<double> speed = angularSpeed_rad_s(trajectory, 0.04);  // 2 samples each side
  ASSERT_EQ(speed.size(), 12u);
  for (std::size_t k : {0, 1, 4, 8, 10, 11}) EXPECT_TRUE(std::isnan(speed[k])) << k;
  for (std::size_t k : {2, 3, 5, 6, 7, 9}) EXPECT_NEAR(speed[k], kRate_rad_s, 1e-9) << k;
  // Below 3 periods: the neighbouring samples, as without a baseline.
  const std::vector<double> neighbours = angularSpeed_rad_s(trajectory);
  const std::vector<double> short_ = angularSpeed_rad_s(trajectory, 0.029);
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(std::isnan(neighbours[k]), k == 0 || k == 5 || k == 7 || k == 11) << k;
    EXPECT_EQ(std::isnan(short_[k]), std::isnan(neighbours[k])) << k;
  }
  // A baseline longer than the recording leaves nothing.
  for (double value : angularSpeed_rad_s(trajectory, 10.0)) EXPECT_TRUE(std::isnan(value));
  EXPECT_THROW(angularSpeed_rad_s(trajectory, -0.01), std::invalid_argument);
  EXPECT_THROW(angularSpeed_rad_s(trajectory, std::nan("")), std::invalid_argument);
}

TEST(SyncSpeed, ComesFromTheWholePutterWhereItFitsElseFromThePlate) {
  const sim::SimulatedTrial& trial = defaultCase().trial;
  constexpr double kBaseline_s = 0.1;
  // The speeds difference the frames' own fits, not the low-passed poses: compared with the
  // poses of references without the low-pass.
  MarkerReferenceOptions wholePutterOnly, plateOnly;
  wholePutterOnly.mode = ReferenceMode::WholePutterOnly;
  plateOnly.mode = ReferenceMode::PlateOnly;
  wholePutterOnly.lowPassCutoff_hz = plateOnly.lowPassCutoff_hz = 0.0;
  const MarkerReference best =
      computeMarkerReference(nominalPutter(), trial.markers, {}, kBaseline_s);
  const MarkerReference whole =
      computeMarkerReference(nominalPutter(), trial.markers, wholePutterOnly, kBaseline_s);
  const MarkerReference plate =
      computeMarkerReference(nominalPutter(), trial.markers, plateOnly, kBaseline_s);
  EXPECT_EQ(best.angularSpeedBaseline_s, kBaseline_s);
  for (std::size_t s = 0; s < 2; ++s) {
    SCOPED_TRACE(best.sensors[s].name);
    // The plates are the reference poses; the whole putter, fitted on every frame, the speed.
    EXPECT_EQ(best.sensors[s].framesByPlate, trial.markers.frameCount());
    const std::vector<double> fromWhole =
        angularSpeed_rad_s(whole.sensors[s].trajectory, kBaseline_s);
    const std::vector<double> fromPlate =
        angularSpeed_rad_s(plate.sensors[s].trajectory, kBaseline_s);
    std::size_t finite = 0;
    for (std::size_t j = 0; j < fromWhole.size(); ++j) {
      ASSERT_EQ(std::isnan(best.sensors[s].angularSpeed_rad_s[j]), std::isnan(fromWhole[j]));
      if (std::isnan(fromWhole[j])) continue;
      ++finite;
      EXPECT_NEAR(best.sensors[s].angularSpeed_rad_s[j], fromWhole[j], 1e-9);
      // Of a rigid body: the same for both sensors.
      EXPECT_EQ(best.sensors[s].angularSpeed_rad_s[j], best.sensors[0].angularSpeed_rad_s[j]);
      ASSERT_EQ(std::isnan(plate.sensors[s].angularSpeed_rad_s[j]), std::isnan(fromPlate[j]));
      if (!std::isnan(fromPlate[j])) {
        EXPECT_NEAR(plate.sensors[s].angularSpeed_rad_s[j], fromPlate[j], 1e-9);
      }
    }
    EXPECT_EQ(finite, trial.markers.frameCount() - 10);  // 5 frames at each end
  }

  // The grip-top marker (on neither plate) knocked 3 cm over frames [200, 220): no whole-putter
  // fit there, so the speeds reaching into those frames come from the plates.
  MarkerRecording knocked = trial.markers;
  const auto gripTop = static_cast<Eigen::Index>(*knocked.indexOf("Putter:grip_top"));
  knocked.positions_m.block(200, 3 * gripTop, 20, 1).array() += 0.03;
  const MarkerReference fallback =
      computeMarkerReference(nominalPutter(), knocked, {}, kBaseline_s);
  for (std::size_t s = 0; s < 2; ++s) {
    const std::vector<double> fromPlate =
        angularSpeed_rad_s(plate.sensors[s].trajectory, kBaseline_s);
    const std::vector<double>& speed = fallback.sensors[s].angularSpeed_rad_s;
    for (std::size_t j = 195; j < 225; ++j) {
      const bool reachesTheKnock = (j - 5 >= 200 && j - 5 < 220) || (j + 5 >= 200 && j + 5 < 220);
      EXPECT_NEAR(speed[j], reachesTheKnock ? fromPlate[j] : best.sensors[s].angularSpeed_rad_s[j],
                  1e-9)
          << j;
    }
  }
  EXPECT_THROW(computeMarkerReference(nominalPutter(), trial.markers, {}, -1.0),
               std::invalid_argument);
}

TEST(TrialValidation, SyncRecoversTheSimulatedOffsetWithinAQuarterImuSample) {
  // Default trials: 0.3 mm marker noise, occlusions, the default reference (plates, the whole
  // putter for the sync speed), the MTw error model at 100 Hz, the SP at 100 Hz.
  const double quarterSample_s = 0.25 / sim::TrialSimulationSettings{}.imuRate_hz;
  std::vector<double> errors_s;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const sim::SimulatedTrial trial =
        sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, seed);
    const TrialReference reference = prepareReference(nominalPutter(), trial.markers, trial.imus);
    ASSERT_TRUE(reference.sync.ok()) << reference.sync.message;
    const double error_s = reference.sync.offset_s - trial.truth.markerOffset_s;
    EXPECT_LT(std::abs(error_s), quarterSample_s) << reference.sync.message;
    errors_s.push_back(std::abs(error_s));

    // The reference on the IMU clock: one per sensor, at the IMU times, valid only where the SP
    // recorded.
    ASSERT_EQ(reference.onImuClock.size(), trial.imus.size());
    for (const Trajectory& onImuClock : reference.onImuClock) {
      ASSERT_EQ(onImuClock.time_s, trial.imus[0].time_s);
      std::size_t valid = 0;
      for (std::size_t k = 0; k < onImuClock.size(); ++k) {
        const double t_sp = onImuClock.time_s[k] - reference.sync.offset_s;
        if (t_sp < 0.0 || t_sp > trial.markers.duration_s()) {
          EXPECT_FALSE(onImuClock.isValid(k));
        }
        if (onImuClock.isValid(k)) ++valid;
      }
      EXPECT_GT(valid, trial.markers.frameCount() * 9 / 10);
    }
  }
  std::printf("[ sync     ] %zu trials: max |error| %.3f ms, median %.3f ms\n", errors_s.size(),
              1e3 * *std::max_element(errors_s.begin(), errors_s.end()), 1e3 * median(errors_s));
}

TEST(TrialValidation, TheNeighbouringFramePlateSpeedIsNotEnoughToSync) {
  // Why the baseline and the whole-putter speed: a plate's 0.3-0.4 deg orientation noise,
  // differenced over neighbouring frames (a baseline below 3 frames), buries the stroke.
  ValidationSettings settings;
  settings.reference.mode = ReferenceMode::PlateOnly;
  settings.syncSpeedBaseline_s = 0.01;
  const double quarterSample_s = 0.25 / sim::TrialSimulationSettings{}.imuRate_hz;
  int withinAQuarterSample = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const sim::SimulatedTrial trial =
        sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, seed);
    const TrialReference reference =
        prepareReference(nominalPutter(), trial.markers, trial.imus, settings);
    if (reference.sync.ok() &&
        std::abs(reference.sync.offset_s - trial.truth.markerOffset_s) < quarterSample_s)
      ++withinAQuarterSample;
  }
  EXPECT_LE(withinAQuarterSample, 1);
}

TEST(TrialValidation, TheTruthAsTheEstimateScoresAtTheReferenceNoiseFloor) {
  const SimulatedCase& simulated = defaultCase();
  const sim::SimulatedTrial& trial = simulated.trial;
  const std::vector<Trajectory> estimates = truthInNavigation(trial);
  const estimation::PhaseSegmentation& phases = simulated.phases;
  // The same stroke with a third of the marker noise (the seed draws the same motion).
  sim::TrialSimulationSettings quieter;
  quieter.markers.noise_m = 0.0001;
  const sim::SimulatedTrial quietTrial = sim::simulateTrial(nominalPutter(), quieter, 7);

  // What is left is the reference's own noise: the errors scale with the marker noise. At
  // 0.3 mm a fit of the whole putter's 16 markers turns by 0.12 deg RMS per frame (0.015 deg
  // across the shaft, 0.116 deg about it, where only the head's markers see the rotation:
  // the first-order bound of test_marker_reference.cpp); resampling between frames averages
  // some of it (0.09-0.12 deg over 30 seeds). A plate fit's 0.3-0.45 deg gets its own bound.
  struct Bounds {
    const char* name;
    const sim::SimulatedTrial& trial;
    ValidationSettings settings;
    double orientation_deg, position_m;
  };
  for (const Bounds& bounds :
       {Bounds{"whole putter, 0.1 mm", quietTrial, wholePutterSettings(), 0.05, 0.0005},
        Bounds{"whole putter, 0.3 mm", trial, wholePutterSettings(), 0.15, 0.001},
        Bounds{"plate, 0.3 mm", trial, ValidationSettings{}, 0.5, 0.001}}) {
    SCOPED_TRACE(bounds.name);
    ASSERT_EQ(bounds.trial.truth.time_s, trial.truth.time_s);
    ASSERT_EQ(bounds.trial.truth.markerOffset_s, trial.truth.markerOffset_s);
    const TrialReference reference =
        prepareReference(nominalPutter(), bounds.trial.markers, bounds.trial.imus, bounds.settings);
    ASSERT_TRUE(reference.sync.ok()) << reference.sync.message;
    const PipelineValidation validation = validateEstimates(reference, estimates, phases);
    ASSERT_TRUE(validation.alignment.ok()) << toString(validation.alignment.status);
    // The alignment undoes the navigation frame.
    const Eigen::Isometry3d labFromNav = navFromLab(trial).inverse();
    EXPECT_NEAR(validation.alignment.yaw_rad, -0.83, 1e-3);
    EXPECT_LT((validation.alignment.labFromNav.translation() - labFromNav.translation()).norm(),
              0.5e-3);
    // Every sample of the window that the SP saw (it starts after the IMUs), of both sensors.
    std::size_t seen = 0;
    for (const Trajectory& onImuClock : reference.onImuClock)
      for (std::size_t k = phases.staticBefore.begin; k < phases.staticBefore.end; ++k)
        if (onImuClock.isValid(k)) ++seen;
    EXPECT_EQ(validation.alignment.samplesUsed, seen);
    EXPECT_GT(seen, phases.staticBefore.size());

    ASSERT_EQ(validation.sensors.size(), 2u);
    for (std::size_t s = 0; s < validation.sensors.size(); ++s) {
      const SensorValidation& sensor = validation.sensors[s];
      EXPECT_EQ(sensor.sensor, nominalPutter().sensors[s].name);
      const ValidationMetrics& metrics = sensor.metrics;
      std::printf(
          "[ truth    ] %s reference, %s: swing %.4f deg, %.3f mm, %.1f mm/s; trial %.4f deg, "
          "%.3f mm, %.1f mm/s (sync error %.3f ms)\n",
          bounds.name, sensor.sensor.c_str(), metrics.window.orientation_deg(),
          1e3 * metrics.window.position_m, 1e3 * metrics.window.velocity_m_s,
          metrics.wholeTrial.orientation_deg(), 1e3 * metrics.wholeTrial.position_m,
          1e3 * metrics.wholeTrial.velocity_m_s,
          1e3 * (reference.sync.offset_s - bounds.trial.truth.markerOffset_s));
      EXPECT_GE(metrics.window.orientationSamples, phases.swing.size() * 9 / 10);
      EXPECT_LE(metrics.window.orientationSamples, phases.swing.size());
      EXPECT_GT(metrics.wholeTrial.positionSamples, metrics.window.positionSamples);
      for (const RmsErrors& errors : {metrics.window, metrics.wholeTrial}) {
        EXPECT_LT(errors.orientation_deg(), bounds.orientation_deg);
        EXPECT_LT(errors.position_m, bounds.position_m);
        // The reference's velocity is a central difference of 0.3 mm positions.
        EXPECT_LT(errors.velocity_m_s, 0.05);
      }
    }
  }
}

TEST(TrialValidation, AKnownDriftScoresAsPredicted) {
  // After the first static window (so the alignment is untouched) the estimate drifts at a
  // constant velocity and turns at a constant rate about the vertical. Against a reference
  // equal to the truth the errors would be exactly |v| tau and w tau, tau the time since the
  // window's last sample; the reference's noise (below 1 mm and 0.1 deg, above) adds in
  // quadrature to errors of several cm and degrees.
  const SimulatedCase& simulated = defaultCase();
  const sim::SimulatedTrial& trial = simulated.trial;
  const estimation::PhaseSegmentation& phases = simulated.phases;
  const Eigen::Vector3d velocityError_m_s(0.03, -0.04, 0.01);
  const double headingRateError_rad_s = 1.5 / kRadToDeg;
  const double windowEnd_s = trial.truth.time_s[phases.staticBefore.end - 1];

  std::vector<Trajectory> estimates = truthInNavigation(trial);
  for (Trajectory& estimate : estimates) {
    for (std::size_t k = 0; k < estimate.size(); ++k) {
      const double tau_s = std::max(0.0, estimate.time_s[k] - windowEnd_s);
      const auto row = static_cast<Eigen::Index>(k);
      estimate.position_m.row(row) += tau_s * velocityError_m_s.transpose();
      if (tau_s > 0.0) estimate.velocity_m_s.row(row) += velocityError_m_s.transpose();
      estimate.orientation[k] = Eigen::Quaterniond(Eigen::AngleAxisd(headingRateError_rad_s * tau_s,
                                                                     Eigen::Vector3d::UnitZ())) *
                                estimate.orientation[k];
    }
  }
  const TrialReference reference =
      prepareReference(nominalPutter(), trial.markers, trial.imus, wholePutterSettings());
  ASSERT_TRUE(reference.sync.ok()) << reference.sync.message;
  const PipelineValidation validation = validateEstimates(reference, estimates, phases);
  ASSERT_TRUE(validation.alignment.ok());
  EXPECT_LT(validation.alignment.positionResidualRms_m, 1e-3);  // the window saw no drift

  for (std::size_t s = 0; s < validation.sensors.size(); ++s) {
    const Trajectory& onImuClock = reference.onImuClock[s];
    // RMS of tau over the samples the reference covers, in [begin, end).
    const auto rmsTau_s = [&onImuClock, windowEnd_s](std::size_t begin, std::size_t end) {
      double squares = 0.0;
      std::size_t count = 0;
      for (std::size_t k = begin; k < end; ++k) {
        if (!onImuClock.isValid(k)) continue;
        const double tau_s = std::max(0.0, onImuClock.time_s[k] - windowEnd_s);
        squares += tau_s * tau_s;
        ++count;
      }
      return std::sqrt(squares / static_cast<double>(count));
    };
    const double swingTau_s = rmsTau_s(phases.swing.begin, phases.swing.end);
    const double trialTau_s = rmsTau_s(0, onImuClock.size());
    const ValidationMetrics& metrics = validation.sensors[s].metrics;
    const double swingPosition_m = velocityError_m_s.norm() * swingTau_s;
    const double trialPosition_m = velocityError_m_s.norm() * trialTau_s;
    std::printf(
        "[ drift    ] %s: swing %.2f mm (predicted %.2f), %.3f deg (%.3f); trial %.2f mm "
        "(%.2f), %.3f deg (%.3f)\n",
        validation.sensors[s].sensor.c_str(), 1e3 * metrics.window.position_m,
        1e3 * swingPosition_m, metrics.window.orientation_deg(),
        headingRateError_rad_s * swingTau_s * kRadToDeg, 1e3 * metrics.wholeTrial.position_m,
        1e3 * trialPosition_m, metrics.wholeTrial.orientation_deg(),
        headingRateError_rad_s * trialTau_s * kRadToDeg);
    EXPECT_GT(swingPosition_m, 0.02);  // the drift dominates the noise floor
    EXPECT_NEAR(metrics.window.position_m, swingPosition_m, 0.05 * swingPosition_m);
    EXPECT_NEAR(metrics.wholeTrial.position_m, trialPosition_m, 0.05 * trialPosition_m);
    EXPECT_NEAR(metrics.window.orientation_rad, headingRateError_rad_s * swingTau_s,
                0.05 * headingRateError_rad_s * swingTau_s);
    EXPECT_NEAR(metrics.wholeTrial.orientation_rad, headingRateError_rad_s * trialTau_s,
                0.05 * headingRateError_rad_s * trialTau_s);
    EXPECT_NEAR(metrics.window.velocity_m_s, velocityError_m_s.norm(),
                0.05 * velocityError_m_s.norm());
  }
}

TEST(TrialValidation, MismatchedCountsAndTimeBasesThrow) {
  const SimulatedCase& simulated = defaultCase();
  const sim::SimulatedTrial& trial = simulated.trial;
  const estimation::PhaseSegmentation& phases = simulated.phases;
  const TrialReference reference = prepareReference(nominalPutter(), trial.markers, trial.imus);
  const std::vector<Trajectory> estimates = truthInNavigation(trial);
  ASSERT_NO_THROW(validateEstimates(reference, estimates, phases));

  // validateEstimates: a sensor missing, a sample missing, a shifted clock, phases beyond the
  // samples or off their times, an empty static window.
  EXPECT_THROW(validateEstimates(reference, {estimates[0]}, phases), std::invalid_argument);
  std::vector<Trajectory> shorter = estimates;
  shorter[1].time_s.pop_back();
  shorter[1].orientation.pop_back();
  shorter[1].position_m.conservativeResize(shorter[1].position_m.rows() - 1, 3);
  shorter[1].velocity_m_s.conservativeResize(shorter[1].velocity_m_s.rows() - 1, 3);
  EXPECT_THROW(validateEstimates(reference, shorter, phases), std::invalid_argument);
  std::vector<Trajectory> shifted = estimates;
  for (double& t_s : shifted[0].time_s) t_s += 0.001;
  EXPECT_THROW(validateEstimates(reference, shifted, phases), std::invalid_argument);
  std::vector<Trajectory> ragged = estimates;
  ragged[0].orientation.pop_back();
  EXPECT_THROW(validateEstimates(reference, ragged, phases), std::invalid_argument);
  estimation::PhaseSegmentation beyond = phases;
  beyond.swing.end = trial.imus[0].size() + 1;
  EXPECT_THROW(validateEstimates(reference, estimates, beyond), std::invalid_argument);
  estimation::PhaseSegmentation offTime = phases;
  offTime.staticBefore.begin_s += 0.005;
  EXPECT_THROW(validateEstimates(reference, estimates, offTime), std::invalid_argument);
  estimation::PhaseSegmentation empty = phases;
  empty.staticBefore.end = empty.staticBefore.begin;
  empty.staticBefore.end_s = empty.staticBefore.begin_s;
  EXPECT_THROW(validateEstimates(reference, estimates, empty), std::invalid_argument);

  // prepareReference: one IMU for two sensors, IMUs of different lengths or clocks.
  EXPECT_THROW(prepareReference(nominalPutter(), trial.markers, {trial.imus[0]}),
               std::invalid_argument);
  std::vector<ImuRecording> unequal = trial.imus;
  unequal[1].time_s.pop_back();
  unequal[1].gyro_rad_s.conservativeResize(unequal[1].gyro_rad_s.rows() - 1, 3);
  unequal[1].acc_m_s2.conservativeResize(unequal[1].acc_m_s2.rows() - 1, 3);
  EXPECT_THROW(prepareReference(nominalPutter(), trial.markers, unequal), std::invalid_argument);
  std::vector<ImuRecording> noGyro = trial.imus;
  noGyro[0].hasGyro = false;
  noGyro[0].gyro_rad_s.resize(0, 3);
  EXPECT_THROW(prepareReference(nominalPutter(), trial.markers, noGyro), std::invalid_argument);
  ValidationSettings noBaseline;
  noBaseline.syncSpeedBaseline_s = 0.0;
  EXPECT_THROW(prepareReference(nominalPutter(), trial.markers, trial.imus, noBaseline),
               std::invalid_argument);
}

TEST(TrialValidation, AFailedSyncIsReportedNotThrown) {
  // The markers of a putter held still at address, without marker noise: the SP speed is the
  // hand's tremor, flat, nothing to correlate the stroke with.
  const SimulatedCase& simulated = defaultCase();
  const sim::SimulatedTrial& trial = simulated.trial;
  sim::TrialSimulationSettings noiseless;
  noiseless.markers.noise_m = 0.0;
  const MarkerRecording still = sim::simulateStaticCapture(nominalPutter(), noiseless, 5.0, 11);
  TrialReference reference;
  ASSERT_NO_THROW(reference = prepareReference(nominalPutter(), still, trial.imus));
  EXPECT_FALSE(reference.sync.ok());
  EXPECT_EQ(reference.sync.status, TimeSyncStatus::FlatSignal) << reference.sync.message;
  EXPECT_FALSE(reference.sync.message.empty());
  EXPECT_EQ(reference.markers.sensors.size(), 2u);
  ASSERT_EQ(reference.onImuClock.size(), 2u);
  for (const Trajectory& onImuClock : reference.onImuClock) {
    ASSERT_EQ(onImuClock.time_s, trial.imus[0].time_s);
    ASSERT_EQ(onImuClock.orientation.size(), onImuClock.size());
    ASSERT_EQ(onImuClock.position_m.rows(), static_cast<Eigen::Index>(onImuClock.size()));
    ASSERT_EQ(onImuClock.velocity_m_s.rows(), static_cast<Eigen::Index>(onImuClock.size()));
    for (std::size_t k = 0; k < onImuClock.size(); ++k) {
      EXPECT_FALSE(onImuClock.isValid(k));
      EXPECT_TRUE(std::isnan(onImuClock.position_m(static_cast<Eigen::Index>(k), 0)));
      EXPECT_TRUE(std::isnan(onImuClock.orientation[k].w()));
    }
  }

  // Scoring against it does not throw either: no alignment, nothing scored.
  PipelineValidation validation;
  ASSERT_NO_THROW(validation =
                      validateEstimates(reference, truthInNavigation(trial), simulated.phases));
  EXPECT_EQ(validation.alignment.status, FrameAlignmentStatus::NoSamples);
  for (const SensorValidation& sensor : validation.sensors) {
    EXPECT_EQ(sensor.estimateInLab.size(), trial.imus[0].size());
    EXPECT_FALSE(sensor.estimateInLab.isValid(0));
    EXPECT_TRUE(std::isnan(sensor.metrics.window.position_m));
    EXPECT_TRUE(std::isnan(sensor.metrics.wholeTrial.orientation_rad));
    EXPECT_EQ(sensor.metrics.wholeTrial.positionSamples, 0u);
    EXPECT_EQ(sensor.metrics.series.size(), trial.imus[0].size());
  }
}

}  // namespace
}  // namespace puttkin::validation
