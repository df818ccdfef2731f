// Resampling the SP reference onto the IMU clock: accurate on a smooth known trajectory with a
// fractional offset, invalid outside the SP span and across long gaps, and, chained with the
// marker reference, on the simulator's truth.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include "core/common/units.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"
#include "core/validation/marker_reference.h"
#include "core/validation/metrics.h"
#include "core/validation/resample.h"
#include "tests/test_support.h"

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 2.0 * kPi;

// A smooth motion of swing-like size and speed (0.3 m, 1.5 m/s, 3.5 rad/s peak).
Eigen::Vector3d position_m(double t) {
  return {0.3 * std::sin(kTwoPi * 0.8 * t), 0.1 * std::cos(kTwoPi * 0.5 * t), 0.05 * t * t};
}
Eigen::Vector3d velocity_m_s(double t) {
  return {0.3 * kTwoPi * 0.8 * std::cos(kTwoPi * 0.8 * t),
          -0.1 * kTwoPi * 0.5 * std::sin(kTwoPi * 0.5 * t), 0.1 * t};
}
Eigen::Quaterniond orientation(double t) {
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(0.8 * std::sin(kTwoPi * 0.7 * t), Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d(1, 1, 0).normalized()));
}

// The known motion sampled on the SP clock, t = j / rate_hz.
Trajectory sampled(double rate_hz, std::size_t samples) {
  Trajectory trajectory;
  trajectory.position_m.resize(static_cast<Eigen::Index>(samples), 3);
  trajectory.velocity_m_s.resize(static_cast<Eigen::Index>(samples), 3);
  for (std::size_t j = 0; j < samples; ++j) {
    const double t = static_cast<double>(j) / rate_hz;
    trajectory.time_s.push_back(t);
    trajectory.orientation.push_back(orientation(t));
    trajectory.position_m.row(static_cast<Eigen::Index>(j)) = position_m(t).transpose();
    trajectory.velocity_m_s.row(static_cast<Eigen::Index>(j)) = velocity_m_s(t).transpose();
  }
  trajectory.valid.assign(samples, true);
  return trajectory;
}

std::vector<double> imuClock(double rate_hz, std::size_t samples) {
  std::vector<double> time_s;
  for (std::size_t k = 0; k < samples; ++k) time_s.push_back(static_cast<double>(k) / rate_hz);
  return time_s;
}

struct Worst {
  double position_m = 0.0, orientation_rad = 0.0, velocity_m_s = 0.0;
  std::size_t valid = 0;
};

// Worst error of the resampled samples against the known motion at t_sp = t_imu - offset_s.
Worst worstError(const Trajectory& resampled, double offset_s) {
  Worst worst;
  for (std::size_t k = 0; k < resampled.size(); ++k) {
    if (!resampled.isValid(k)) continue;
    const double t_sp = resampled.time_s[k] - offset_s;
    const auto row = static_cast<Eigen::Index>(k);
    worst.position_m = std::max(
        worst.position_m, (resampled.position_m.row(row).transpose() - position_m(t_sp)).norm());
    worst.velocity_m_s =
        std::max(worst.velocity_m_s,
                 (resampled.velocity_m_s.row(row).transpose() - velocity_m_s(t_sp)).norm());
    worst.orientation_rad = std::max(worst.orientation_rad,
                                     resampled.orientation[k].angularDistance(orientation(t_sp)));
    ++worst.valid;
  }
  return worst;
}

TEST(Resample, IsAccurateOnASmoothTrajectoryWithAFractionalOffset) {
  constexpr double kOffset_s = 0.3137;               // 31.37 IMU samples
  const Trajectory reference = sampled(100.0, 300);  // SP: 0 .. 2.99 s
  const Trajectory resampled = resampleOntoImuClock(reference, imuClock(100.0, 400), kOffset_s);
  ASSERT_EQ(resampled.size(), 400u);
  EXPECT_EQ(resampled.time_s, imuClock(100.0, 400));
  const Worst worst = worstError(resampled, kOffset_s);
  std::cout << "100 -> 100 Hz, offset " << kOffset_s << " s: worst position error "
            << worst.position_m * 1e3 << " mm, orientation " << worst.orientation_rad * kRadToDeg
            << " deg, velocity " << worst.velocity_m_s * 1e3 << " mm/s over " << worst.valid
            << " samples\n";
  EXPECT_LT(worst.position_m, 0.0001);
  EXPECT_LT(worst.orientation_rad * kRadToDeg, 0.01);
  EXPECT_LT(worst.velocity_m_s, 0.001);
  // Valid exactly where t_sp = t_imu - offset lies in [0, 2.99] s: IMU samples 32 .. 330.
  EXPECT_EQ(worst.valid, 299u);
  for (std::size_t k = 0; k < resampled.size(); ++k) {
    EXPECT_EQ(resampled.isValid(k), k >= 32 && k <= 330) << k;
  }
  EXPECT_TRUE(std::isnan(resampled.position_m(31, 0)));
  EXPECT_TRUE(std::isnan(resampled.orientation[331].w()));
  EXPECT_TRUE(std::isnan(resampled.velocity_m_s(0, 2)));
}

TEST(Resample, ReproducesTheSamplesWhenTheClocksAgree) {
  const Trajectory reference = sampled(100.0, 50);
  const Trajectory resampled = resampleOntoImuClock(reference, imuClock(100.0, 60), 0.1);
  for (std::size_t k = 0; k < 60; ++k) {
    EXPECT_EQ(resampled.isValid(k), k >= 10) << k;  // SP sample j is IMU sample j + 10
    if (!resampled.isValid(k)) continue;
    const auto j = static_cast<Eigen::Index>(k - 10);
    EXPECT_LT((resampled.position_m.row(static_cast<Eigen::Index>(k)) - reference.position_m.row(j))
                  .norm(),
              1e-12);
    EXPECT_LT(resampled.orientation[k].angularDistance(
                  reference.orientation[static_cast<std::size_t>(j)]),
              1e-9);
  }
}

TEST(Resample, IsAccurateBetweenRates) {
  constexpr double kOffset_s = 0.2113;
  const Trajectory reference = sampled(200.0, 600);  // a 200 Hz SP onto a 100 Hz IMU
  const Worst worst =
      worstError(resampleOntoImuClock(reference, imuClock(100.0, 400), kOffset_s), kOffset_s);
  EXPECT_LT(worst.position_m, 0.00002);
  EXPECT_LT(worst.orientation_rad * kRadToDeg, 0.002);
}

TEST(Resample, IgnoresTheQuaternionSign) {
  Trajectory reference = sampled(100.0, 100);
  for (std::size_t j = 1; j < reference.size(); j += 2) {
    reference.orientation[j].coeffs() = -reference.orientation[j].coeffs();
  }
  const Worst worst =
      worstError(resampleOntoImuClock(reference, imuClock(100.0, 100), 0.0437), 0.0437);
  EXPECT_LT(worst.orientation_rad * kRadToDeg, 0.01);
}

TEST(Resample, BridgesShortGapsAndNotLongOnes) {
  Trajectory reference = sampled(100.0, 300);
  // Short: frames 100, 101 missing (valid neighbours 30 ms apart). Long: 200 .. 204 missing
  // (60 ms, above the default 50 ms).
  for (std::size_t j : {100, 101, 200, 201, 202, 203, 204}) {
    reference.valid[j] = false;
    reference.position_m.row(static_cast<Eigen::Index>(j)).setConstant(kNaN);
    reference.orientation[j] = Eigen::Quaterniond(kNaN, kNaN, kNaN, kNaN);
  }
  constexpr double kOffset_s = 0.005;
  const Trajectory resampled = resampleOntoImuClock(reference, imuClock(100.0, 300), kOffset_s);
  // t_sp = k / 100 - 0.005: IMU samples 100 .. 102 fall in the short gap, 200 .. 205 in the long.
  for (std::size_t k = 100; k <= 102; ++k) EXPECT_TRUE(resampled.isValid(k)) << k;
  for (std::size_t k = 200; k <= 205; ++k) EXPECT_FALSE(resampled.isValid(k)) << k;
  EXPECT_TRUE(resampled.isValid(199));
  EXPECT_TRUE(resampled.isValid(206));
  const Worst worst = worstError(resampled, kOffset_s);
  std::cout << "across a 30 ms gap: worst position error " << worst.position_m * 1e3
            << " mm, orientation " << worst.orientation_rad * kRadToDeg << " deg\n";
  EXPECT_LT(worst.position_m, 0.0001);
  EXPECT_LT(worst.orientation_rad * kRadToDeg, 0.01);

  ResampleOptions strict;
  strict.maxGap_s = 0.015;  // not even one missing frame
  const Trajectory strictResampled =
      resampleOntoImuClock(reference, imuClock(100.0, 300), kOffset_s, strict);
  EXPECT_FALSE(strictResampled.isValid(101));
  EXPECT_TRUE(strictResampled.isValid(50));
}

TEST(Resample, LeavesVelocityNaNWhereTheReferenceHasNone) {
  Trajectory reference = sampled(100.0, 100);
  reference.velocity_m_s.row(0).setConstant(kNaN);  // as the marker reference's first frame
  const Trajectory resampled = resampleOntoImuClock(reference, imuClock(100.0, 100), 0.0);
  EXPECT_TRUE(resampled.isValid(0));
  EXPECT_TRUE(std::isnan(resampled.velocity_m_s(0, 0)));
  EXPECT_TRUE(resampled.velocity_m_s.row(1).allFinite());
}

TEST(Resample, RefusesUnorderedTimesAndABadGapSetting) {
  Trajectory reference = sampled(100.0, 10);
  ResampleOptions noGap;
  noGap.maxGap_s = 0.0;
  EXPECT_THROW(resampleOntoImuClock(reference, imuClock(100.0, 10), 0.0, noGap),
               std::invalid_argument);
  reference.time_s[5] = reference.time_s[4];
  EXPECT_THROW(resampleOntoImuClock(reference, imuClock(100.0, 10), 0.0), std::invalid_argument);
}

TEST(Resample, AnEmptyReferenceGivesNoValidSample) {
  const Trajectory resampled = resampleOntoImuClock(Trajectory{}, imuClock(100.0, 5), 0.0);
  ASSERT_EQ(resampled.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_FALSE(resampled.isValid(k));
}

// The chain on a simulated trial with its random fractional offset and occlusions: the marker
// reference, resampled with the truth's offset, lies on the IMU truth to the marker noise.
TEST(Resample, SimulatedReferenceOnTheImuClockMatchesTheTruth) {
  const model::PutterModel putter = model::loadPutterModel(test::bundledPutterModelFile()).model;
  const sim::SimulatedTrial trial = sim::simulateTrial(putter, {}, 7);
  const MarkerReference reference = computeMarkerReference(putter, trial.markers);
  for (std::size_t s = 0; s < putter.sensors.size(); ++s) {
    const sim::SensorTruth& truth = trial.truth.sensors[s];
    Trajectory truthTrajectory;
    truthTrajectory.time_s = trial.truth.time_s;
    truthTrajectory.orientation = truth.orientation;
    truthTrajectory.position_m = truth.position_m;
    truthTrajectory.velocity_m_s = truth.velocity_m_s;
    const Trajectory resampled = resampleOntoImuClock(
        reference.sensors[s].trajectory, trial.truth.time_s, trial.truth.markerOffset_s);
    const ValidationMetrics metrics = validationMetrics(resampled, truthTrajectory, 0, 0);
    std::cout << truth.name << " (offset " << trial.truth.markerOffset_s
              << " s): " << metrics.wholeTrial.positionSamples << " of " << resampled.size()
              << " IMU samples, position RMS " << metrics.wholeTrial.position_m * 1e3
              << " mm, orientation RMS " << metrics.wholeTrial.orientation_deg()
              << " deg, velocity RMS " << metrics.wholeTrial.velocity_m_s * 1e3 << " mm/s\n";
    const double spSpan_s = reference.sensors[s].trajectory.time_s.back();
    EXPECT_NEAR(static_cast<double>(metrics.wholeTrial.positionSamples), spSpan_s * 100.0, 3.0);
    EXPECT_LT(metrics.wholeTrial.position_m, 0.001);
    EXPECT_LT(metrics.wholeTrial.orientation_deg(), 0.5);
    EXPECT_LT(metrics.wholeTrial.velocity_m_s, 0.03);
  }
}

}  // namespace
}  // namespace puttkin::validation
