// Validation metrics on hand-made series whose errors are known by construction.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/units.h"
#include "core/validation/metrics.h"
#include "tests/test_support.h"

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Four samples with errors chosen by hand:
//   k  orientation          position (m)   velocity (m/s)   valid
//   0  0.1 rad about x      (0.3, 0, 0)    (0, 0.1, 0)      both
//   1  0.2 rad about z      (0, 0.4, 0)    NaN in the est.  both
//   2  0.5 rad about y      (1, 1, 1)      (1, 0, 0)        not in the reference
//   3  0.3 rad about (1,1,1) (0, 0, 0.2)   (0, 0, 0.3)      both
struct HandMade {
  Trajectory reference = test::restingTrajectory(4), estimate = test::restingTrajectory(4);
  HandMade() {
    const Eigen::Quaterniond base(
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -1, 0.4).normalized()));
    reference.orientation.assign(4, base);
    estimate.orientation = {base * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()),
                            base * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()),
                            base * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()),
                            base * Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 1).normalized())};
    // The sign of a quaternion is no error.
    estimate.orientation[3].coeffs() = -estimate.orientation[3].coeffs();
    reference.position_m.row(0) << 1.0, 2.0, 3.0;
    estimate.position_m.row(0) << 1.3, 2.0, 3.0;
    estimate.position_m.row(1) << 0.0, 0.4, 0.0;
    estimate.position_m.row(2) << 1.0, 1.0, 1.0;
    estimate.position_m.row(3) << 0.0, 0.0, -0.2;
    estimate.velocity_m_s.row(0) << 0.0, 0.1, 0.0;
    estimate.velocity_m_s.row(1) << kNaN, kNaN, kNaN;
    estimate.velocity_m_s.row(2) << 1.0, 0.0, 0.0;
    reference.velocity_m_s.row(3) << 0.0, 0.0, 0.3;
    reference.valid = {true, true, false, true};
  }
};

TEST(ValidationMetrics, PerSampleErrorsAreTheHandComputedOnes) {
  const HandMade data;
  const ErrorSeries series = errorSeries(data.reference, data.estimate);
  ASSERT_EQ(series.size(), 4u);
  EXPECT_NEAR(series.orientation_rad[0], 0.1, 1e-12);
  EXPECT_NEAR(series.orientation_rad[1], 0.2, 1e-12);
  EXPECT_TRUE(std::isnan(series.orientation_rad[2]));
  EXPECT_NEAR(series.orientation_rad[3], 0.3, 1e-12);
  EXPECT_NEAR(series.position_m[0], 0.3, 1e-12);
  EXPECT_NEAR(series.position_m[1], 0.4, 1e-12);
  EXPECT_TRUE(std::isnan(series.position_m[2]));
  EXPECT_NEAR(series.position_m[3], 0.2, 1e-12);
  EXPECT_NEAR(series.velocity_m_s[0], 0.1, 1e-12);
  EXPECT_TRUE(std::isnan(series.velocity_m_s[1]));
  EXPECT_TRUE(std::isnan(series.velocity_m_s[2]));
  EXPECT_NEAR(series.velocity_m_s[3], 0.3, 1e-12);
}

TEST(ValidationMetrics, RmsOverTheWindowAndTheWholeTrial) {
  const HandMade data;
  const ValidationMetrics metrics = validationMetrics(data.reference, data.estimate, 0, 2);
  // Window [0, 2): samples 0 and 1.
  EXPECT_NEAR(metrics.window.orientation_rad, std::sqrt((0.01 + 0.04) / 2), 1e-12);
  EXPECT_NEAR(metrics.window.orientation_deg(), std::sqrt((0.01 + 0.04) / 2) * kRadToDeg, 1e-10);
  EXPECT_NEAR(metrics.window.position_m, std::sqrt((0.09 + 0.16) / 2), 1e-12);
  EXPECT_NEAR(metrics.window.velocity_m_s, 0.1, 1e-12);
  EXPECT_EQ(metrics.window.orientationSamples, 2u);
  EXPECT_EQ(metrics.window.positionSamples, 2u);
  EXPECT_EQ(metrics.window.velocitySamples, 1u);
  // Whole trial: samples 0, 1, 3 (2 is not valid in the reference).
  EXPECT_NEAR(metrics.wholeTrial.orientation_rad, std::sqrt((0.01 + 0.04 + 0.09) / 3), 1e-12);
  EXPECT_NEAR(metrics.wholeTrial.position_m, std::sqrt((0.09 + 0.16 + 0.04) / 3), 1e-12);
  EXPECT_NEAR(metrics.wholeTrial.velocity_m_s, std::sqrt((0.01 + 0.09) / 2), 1e-12);
  EXPECT_EQ(metrics.wholeTrial.orientationSamples, 3u);
  EXPECT_EQ(metrics.wholeTrial.positionSamples, 3u);
  EXPECT_EQ(metrics.wholeTrial.velocitySamples, 2u);
  EXPECT_EQ(metrics.series.size(), 4u);
}

TEST(ValidationMetrics, AnEmptyOrUnusedWindowGivesNaNAndNoSamples) {
  const HandMade data;
  const ErrorSeries series = errorSeries(data.reference, data.estimate);
  for (const RmsErrors& errors : {rmsErrors(series, 1, 1), rmsErrors(series, 2, 3)}) {
    EXPECT_TRUE(std::isnan(errors.orientation_rad));
    EXPECT_TRUE(std::isnan(errors.position_m));
    EXPECT_TRUE(std::isnan(errors.velocity_m_s));
    EXPECT_EQ(errors.orientationSamples + errors.positionSamples + errors.velocitySamples, 0u);
  }
}

TEST(ValidationMetrics, InvalidEstimateSamplesAreNotCounted) {
  HandMade data;
  data.estimate.valid = {false, true, true, true};
  const RmsErrors errors = validationMetrics(data.reference, data.estimate, 0, 4).wholeTrial;
  EXPECT_EQ(errors.positionSamples, 2u);
  EXPECT_NEAR(errors.position_m, std::sqrt((0.16 + 0.04) / 2), 1e-12);
}

TEST(ValidationMetrics, RefusesMismatchedInputs) {
  const HandMade data;
  EXPECT_THROW(errorSeries(data.reference, test::restingTrajectory(3)), std::invalid_argument);
  Trajectory shifted = data.estimate;
  shifted.time_s[2] += 0.005;  // another time base
  EXPECT_THROW(errorSeries(data.reference, shifted), std::invalid_argument);
  Trajectory broken = data.estimate;
  broken.orientation.pop_back();
  EXPECT_THROW(errorSeries(data.reference, broken), std::invalid_argument);
  const ErrorSeries series = errorSeries(data.reference, data.estimate);
  EXPECT_THROW(rmsErrors(series, 3, 2), std::invalid_argument);
  EXPECT_THROW(rmsErrors(series, 0, 5), std::invalid_argument);
}

}  // namespace
}  // namespace puttkin::validation
