// Speed and height above address on hand-made trajectories whose values are known by
// construction.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/analysis/trial_series.h"
#include "tests/test_support.h"

namespace puttkin::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

estimation::SampleRange samples(std::size_t begin, std::size_t end) {
  return {begin, end, 0.01 * static_cast<double>(begin), 0.01 * static_cast<double>(end)};
}

TEST(TrialSeries, SpeedIsTheNormOfTheVelocity) {
  Trajectory trajectory = test::restingTrajectory(3);
  trajectory.velocity_m_s.row(1) << 3.0, 0.0, 4.0;
  trajectory.velocity_m_s.row(2) << -1.0, 2.0, -2.0;
  const std::vector<double> speeds = speed_m_s(trajectory);
  ASSERT_EQ(speeds.size(), 3u);
  EXPECT_DOUBLE_EQ(speeds[0], 0.0);
  EXPECT_DOUBLE_EQ(speeds[1], 5.0);
  EXPECT_DOUBLE_EQ(speeds[2], 3.0);
}

TEST(TrialSeries, SpeedIsNaNWhereTheSampleIsInvalidOrNotFinite) {
  Trajectory trajectory = test::restingTrajectory(3);
  trajectory.velocity_m_s.row(0) << 1.0, 0.0, 0.0;
  trajectory.velocity_m_s.row(2) << 0.0, kNaN, 0.0;
  trajectory.valid = {false, true, true};
  const std::vector<double> speeds = speed_m_s(trajectory);
  EXPECT_TRUE(std::isnan(speeds[0]));
  EXPECT_DOUBLE_EQ(speeds[1], 0.0);
  EXPECT_TRUE(std::isnan(speeds[2]));
}

TEST(TrialSeries, AddressHeightIsTheMeanOfTheValidFiniteSamplesOfTheWindow) {
  Trajectory trajectory = test::restingTrajectory(6);
  trajectory.position_m.col(2) << 1.0, 2.0, 9.0, kNaN, 4.0, 100.0;
  trajectory.valid = {true, true, false, true, true, true};
  // Window [0, 5): samples 0, 1 and 4 count; 2 is invalid, 3 not finite, 5 outside.
  EXPECT_DOUBLE_EQ(addressHeight_m(trajectory, samples(0, 5)), 7.0 / 3.0);
}

TEST(TrialSeries, HeightAboveAddressSubtractsTheAddressHeight) {
  Trajectory trajectory = test::restingTrajectory(5);
  trajectory.position_m.col(0) << 5.0, 5.0, 5.0, 5.0, 5.0;  // only z matters
  trajectory.position_m.col(2) << 0.8, 1.2, 1.05, 1.0, kNaN;
  const std::vector<double> heights = heightAboveAddress_m(trajectory, samples(0, 2));
  ASSERT_EQ(heights.size(), 5u);
  EXPECT_NEAR(heights[0], -0.2, 1e-12);
  EXPECT_NEAR(heights[1], 0.2, 1e-12);
  EXPECT_NEAR(heights[2], 0.05, 1e-12);
  EXPECT_NEAR(heights[3], 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(heights[4]));
}

TEST(TrialSeries, HeightIsNaNEverywhereWhenTheAddressHasNoValidSample) {
  Trajectory trajectory = test::restingTrajectory(4);
  trajectory.valid = {false, false, true, true};
  EXPECT_TRUE(std::isnan(addressHeight_m(trajectory, samples(0, 2))));
  for (double height_m : heightAboveAddress_m(trajectory, samples(0, 2)))
    EXPECT_TRUE(std::isnan(height_m));
  EXPECT_TRUE(std::isnan(addressHeight_m(trajectory, samples(1, 1))));  // an empty window
}

TEST(TrialSeries, RejectsAnAddressOutsideTheTrajectory) {
  const Trajectory trajectory = test::restingTrajectory(4);
  EXPECT_THROW(addressHeight_m(trajectory, samples(2, 5)), std::invalid_argument);
  EXPECT_THROW(heightAboveAddress_m(trajectory, samples(3, 2)), std::invalid_argument);
}

TEST(TrialSeries, RejectsContainersThatDisagreeWithTheSamples) {
  Trajectory trajectory = test::restingTrajectory(4);
  trajectory.velocity_m_s.setZero(3, 3);
  EXPECT_THROW(speed_m_s(trajectory), std::invalid_argument);
  trajectory = test::restingTrajectory(4);
  trajectory.position_m.setZero(5, 3);
  EXPECT_THROW(addressHeight_m(trajectory, samples(0, 1)), std::invalid_argument);
  trajectory = test::restingTrajectory(4);
  trajectory.valid = {true, true};
  EXPECT_THROW(speed_m_s(trajectory), std::invalid_argument);
  EXPECT_THROW(heightAboveAddress_m(trajectory, samples(0, 1)), std::invalid_argument);
}

TEST(TrialSeries, AnEmptyTrajectoryGivesEmptySeries) {
  const Trajectory trajectory;
  EXPECT_TRUE(speed_m_s(trajectory).empty());
  EXPECT_TRUE(heightAboveAddress_m(trajectory, samples(0, 0)).empty());
}

}  // namespace
}  // namespace puttkin::analysis
