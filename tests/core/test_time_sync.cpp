// Time sync of the IMU and SP clocks: it recovers the simulator's offset to a fraction of an
// IMU sample from a noisy marker-like angular speed, is sub-sample exact on an analytic signal
// (no snapping to whole samples), and says why when it cannot work.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/rotation.h"
#include "core/common/units.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"
#include "core/validation/marker_reference.h"
#include "core/validation/time_sync.h"
#include "tests/test_support.h"

namespace puttkin::validation {
namespace {

// Orientation noise of the marker reference, per axis and frame, white from frame to frame:
// 0.01 deg, a fit over markers spread along the whole shaft (0.3 mm noise over about 0.5 m).
// The reference differentiates it over neighbouring frames (marker_reference.h), which
// amplifies it: 0.02 deg already costs up to 3 ms, and a 4-marker plate fit (about 0.3 deg)
// buries a putt's 0.5-1.5 rad/s under about 0.4 rad/s of noise.
constexpr double kReferenceOrientationNoise_rad = 0.01 * kDegToRad;

model::PutterModel nominalPutter() {
  return model::loadPutterModel(test::bundledPutterModelFile()).model;
}

// The SP angular speed the marker reference gives for `sensor`: the truth orientation (IMU
// clock) slerped at each marker frame's IMU time, disturbed by fit noise, one occlusion of
// 0.1 s, then the reference's own differentiation (angularSpeed_rad_s).
std::vector<double> markerAngularSpeed(const sim::SimulatedTrial& trial, std::size_t sensor,
                                       std::uint64_t seed) {
  const std::vector<Eigen::Quaterniond>& truth = trial.truth.sensors[sensor].orientation;
  const double imuRate_hz = trial.imus[sensor].rate_hz;
  const double spRate_hz = trial.markers.rate_hz;
  const std::size_t frames = trial.markers.frameCount();
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, kReferenceOrientationNoise_rad);

  Trajectory reference;
  reference.position_m =
      Eigen::MatrixX3d::Constant(static_cast<Eigen::Index>(frames), 3, std::nan(""));
  reference.velocity_m_s = reference.position_m;
  for (std::size_t j = 0; j < frames; ++j) {
    reference.time_s.push_back(static_cast<double>(j) / spRate_hz);
    const double position = (trial.truth.markerOffset_s + reference.time_s[j]) * imuRate_hz;
    const auto k = std::min(static_cast<std::size_t>(position), truth.size() - 2);
    const Eigen::Quaterniond exact =
        truth[k].slerp(position - static_cast<double>(k), truth[k + 1]);
    reference.orientation.push_back(exact * quaternionFromRotationVectorViaAngleAxis(
                                                {noise(random), noise(random), noise(random)}));
  }
  reference.valid.assign(frames, true);
  const auto gapLength = static_cast<std::size_t>(0.1 * spRate_hz);
  const std::size_t gapStart =
      std::uniform_int_distribution<std::size_t>(0, frames - gapLength - 1)(random);
  std::fill_n(reference.valid.begin() + static_cast<std::ptrdiff_t>(gapStart), gapLength, false);
  return angularSpeed_rad_s(reference);
}

TEST(TimeSync, RecoversTheSimulatedOffsetWithinAQuarterImuSample) {
  const model::PutterModel putter = nominalPutter();
  for (const double spRate_hz : {100.0, 200.0}) {
    sim::TrialSimulationSettings settings;  // the default MTw error model, 100 Hz IMU
    settings.markers.rate_hz = spRate_hz;
    const double quarterSample_s = 0.25 / settings.imuRate_hz;
    for (std::size_t sensor = 0; sensor < 2; ++sensor) {
      double maxError_s = 0.0, sumSquares_s2 = 0.0, minCorrelation = 1.0, maxStandardError_s = 0.0;
      int trials = 0;
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const sim::SimulatedTrial trial = sim::simulateTrial(putter, settings, seed);
        SCOPED_TRACE(trial.truth.sensors[sensor].name + " seed " + std::to_string(seed) + " SP " +
                     std::to_string(spRate_hz) + " Hz");
        // The SP starts later and stops earlier: a real overlap, not a padded one.
        ASSERT_GT(trial.truth.markerOffset_s, 0.1);
        ASSERT_LT(trial.truth.markerOffset_s + trial.markers.duration_s(),
                  trial.truth.time_s.back() - 0.1);

        const TimeSyncResult sync =
            findTimeOffset(gyroSpeed_rad_s(trial.imus[sensor].gyro_rad_s), settings.imuRate_hz,
                           markerAngularSpeed(trial, sensor, 1000 + seed), spRate_hz);
        ASSERT_TRUE(sync.ok()) << sync.message;
        const double error_s = sync.offset_s - trial.truth.markerOffset_s;
        EXPECT_LT(std::abs(error_s), quarterSample_s);
        EXPECT_GT(sync.peakCorrelation, 0.9);
        EXPECT_LT(sync.secondPeakCorrelation, sync.peakCorrelation - 0.2);
        EXPECT_GT(sync.offsetStandardError_s, 0.0);
        EXPECT_LT(sync.offsetStandardError_s, quarterSample_s);
        maxError_s = std::max(maxError_s, std::abs(error_s));
        sumSquares_s2 += error_s * error_s;
        minCorrelation = std::min(minCorrelation, sync.peakCorrelation);
        maxStandardError_s = std::max(maxStandardError_s, sync.offsetStandardError_s);
        ++trials;
      }
      std::printf(
          "[ sync     ] %s IMU, SP %.0f Hz, %d trials: max |error| %.3f ms, RMS %.3f ms, "
          "min correlation %.4f, max standard error %.3f ms\n",
          sensor == 0 ? "shaft" : "head", spRate_hz, trials, 1e3 * maxError_s,
          1e3 * std::sqrt(sumSquares_s2 / trials), minCorrelation, 1e3 * maxStandardError_s);
    }
  }
}

// Three bumps like a stroke's backswing, downswing and follow-through (rad/s).
double strokeLikeSpeed(double t_s) {
  const auto bump = [t_s](double centre_s, double width_s, double height) {
    return height * std::exp(-0.5 * std::pow((t_s - centre_s) / width_s, 2));
  };
  return bump(2.3, 0.15, 0.8) + bump(3.0, 0.08, 1.6) + bump(3.4, 0.12, 1.1);
}

std::vector<double> sampled(double rate_hz, double duration_s, double shift_s) {
  std::vector<double> values(static_cast<std::size_t>(duration_s * rate_hz) + 1);
  for (std::size_t k = 0; k < values.size(); ++k)
    values[k] = strokeLikeSpeed(static_cast<double>(k) / rate_hz + shift_s);
  return values;
}

TEST(TimeSync, IsSubSampleExactOnAnAnalyticSignal) {
  // Offsets on, between and a quarter off the IMU samples: a peak snapped to whole samples
  // would be 2.5-5 ms off.
  const std::vector<double> imu = sampled(100.0, 6.0, 0.0);
  for (const double spRate_hz : {100.0, 120.0, 200.0}) {
    for (const double offset_s : {0.41, 0.415, 0.4175, 0.4321, -0.3333}) {
      SCOPED_TRACE("SP " + std::to_string(spRate_hz) + " Hz, offset " + std::to_string(offset_s));
      const TimeSyncResult sync =
          findTimeOffset(imu, 100.0, sampled(spRate_hz, 4.0, offset_s), spRate_hz);
      ASSERT_TRUE(sync.ok()) << sync.message;
      EXPECT_NEAR(sync.offset_s, offset_s, 2e-5);  // 0.2 % of a sample
      EXPECT_GT(sync.peakCorrelation, 0.9999);
    }
  }
}

TEST(TimeSync, TheSignConventionIsTspEqualsTimuMinusOffset) {
  // The SP's frame 0 is the IMU's time 0.7 s: t_sp = t_imu - 0.7.
  const std::vector<double> imu = sampled(100.0, 6.0, 0.0);
  const std::vector<double> sp = sampled(100.0, 4.0, 0.7);
  EXPECT_NEAR(findTimeOffset(imu, 100.0, sp, 100.0).offset_s, 0.7, 1e-6);
  // The SP started first (its frame 0.5 s is the IMU's time 0): a negative offset.
  std::vector<double> spFirst(50, 0.0);
  const std::vector<double> rest = sampled(100.0, 4.0, 0.0);
  spFirst.insert(spFirst.end(), rest.begin(), rest.end());
  EXPECT_NEAR(findTimeOffset(imu, 100.0, spFirst, 100.0).offset_s, -0.5, 1e-6);
}

TEST(TimeSync, FlatInputFails) {
  const std::vector<double> moving = sampled(100.0, 6.0, 0.0);
  const std::vector<double> still(400, 0.02);
  for (const TimeSyncResult& sync :
       {findTimeOffset(still, 100.0, still, 100.0), findTimeOffset(moving, 100.0, still, 100.0),
        findTimeOffset(std::vector<double>(600, 0.0), 100.0, sampled(100.0, 4.0, 0.5), 100.0)}) {
    EXPECT_EQ(sync.status, TimeSyncStatus::FlatSignal) << sync.message;
    EXPECT_FALSE(sync.ok());
    EXPECT_TRUE(std::isnan(sync.offset_s));
    EXPECT_FALSE(sync.message.empty());
  }
}

TEST(TimeSync, TooLittleOverlapFails) {
  const std::vector<double> imu = sampled(100.0, 6.0, 0.0);
  const std::vector<double> sp = sampled(100.0, 4.0, 0.5);
  TimeSyncSettings farAway;
  farAway.minOffset_s = 20.0;
  farAway.maxOffset_s = 25.0;
  EXPECT_EQ(findTimeOffset(imu, 100.0, sp, 100.0, farAway).status,
            TimeSyncStatus::TooLittleOverlap);
  // An SP recording of only NaN, and one of three frames.
  EXPECT_EQ(findTimeOffset(imu, 100.0, std::vector<double>(400, std::nan("")), 100.0).status,
            TimeSyncStatus::TooLittleOverlap);
  EXPECT_EQ(findTimeOffset(imu, 100.0, {0.1, 1.0, 0.1}, 100.0).status,
            TimeSyncStatus::TooLittleOverlap);
}

TEST(TimeSync, APeakBeyondTheSearchRangeIsReportedNotTrusted) {
  const std::vector<double> imu = sampled(100.0, 6.0, 0.0);
  const std::vector<double> sp = sampled(100.0, 4.0, 0.5);
  TimeSyncSettings tooNarrow;
  tooNarrow.minOffset_s = 0.0;
  tooNarrow.maxOffset_s = 0.45;
  const TimeSyncResult sync = findTimeOffset(imu, 100.0, sp, 100.0, tooNarrow);
  EXPECT_EQ(sync.status, TimeSyncStatus::PeakAtSearchLimit) << sync.message;
  EXPECT_NEAR(sync.offset_s, 0.45, 1e-12);
}

TEST(TimeSync, APeriodicMotionIsAmbiguous) {
  const auto sine = [](double rate_hz, double duration_s) {
    std::vector<double> values(static_cast<std::size_t>(duration_s * rate_hz));
    for (std::size_t k = 0; k < values.size(); ++k)
      values[k] = 1.0 + std::sin(2.0 * kPi * 1.3 * static_cast<double>(k) / rate_hz);
    return values;
  };
  const TimeSyncResult sync = findTimeOffset(sine(100.0, 12.0), 100.0, sine(100.0, 6.0), 100.0);
  EXPECT_EQ(sync.status, TimeSyncStatus::Ambiguous) << sync.message;
  EXPECT_GT(sync.secondPeakCorrelation, 0.99);
}

TEST(TimeSync, InvalidRatesOrSettingsThrow) {
  const std::vector<double> imu = sampled(100.0, 6.0, 0.0);
  const std::vector<double> sp = sampled(100.0, 4.0, 0.5);
  EXPECT_THROW(findTimeOffset(imu, 0.0, sp, 100.0), std::invalid_argument);
  EXPECT_THROW(findTimeOffset(imu, 100.0, sp, -1.0), std::invalid_argument);
  TimeSyncSettings empty;
  empty.minOffset_s = empty.maxOffset_s;
  EXPECT_THROW(findTimeOffset(imu, 100.0, sp, 100.0, empty), std::invalid_argument);
  TimeSyncSettings badFraction;
  badFraction.minOverlapFraction = 1.5;
  EXPECT_THROW(findTimeOffset(imu, 100.0, sp, 100.0, badFraction), std::invalid_argument);
}

TEST(TimeSync, SettingsProblemsAreTheSchemasWithTheirKey) {
  const std::vector<double> imu = sampled(100.0, 6.0, 0.0);
  const std::vector<double> sp = sampled(100.0, 4.0, 0.5);
  const auto refusal = [&](const TimeSyncSettings& settings) -> std::string {
    try {
      findTimeOffset(imu, 100.0, sp, 100.0, settings);
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "accepted";
  };
  TimeSyncSettings empty;
  empty.minOffset_s = empty.maxOffset_s;
  EXPECT_EQ(refusal(empty), "time sync: minOffset_s: must be below maxOffset_s (5.0), found 5.0");
  TimeSyncSettings badFraction;
  badFraction.minOverlapFraction = 1.5;
  EXPECT_EQ(refusal(badFraction), "time sync: minOverlapFraction: must lie in [0, 1], found 1.5");
}

TEST(TimeSync, GyroSpeedIsTheNormOfEachRow) {
  Eigen::MatrixX3d gyro(3, 3);
  gyro << 3.0, 4.0, 0.0, 0.0, 0.0, 0.0, std::nan(""), 1.0, 1.0;
  const std::vector<double> speed = gyroSpeed_rad_s(gyro);
  ASSERT_EQ(speed.size(), 3u);
  EXPECT_DOUBLE_EQ(speed[0], 5.0);
  EXPECT_DOUBLE_EQ(speed[1], 0.0);
  EXPECT_TRUE(std::isnan(speed[2]));
}

}  // namespace
}  // namespace puttkin::validation
