#include <gtest/gtest.h>

#include <cmath>

#include "core/io/imu_readers.h"
#include "core/io/imu_writers.h"

namespace puttkin::io {
namespace {

ImuRecording makeRecording(std::size_t samples, double rate_hz) {
  ImuRecording imu;
  imu.rate_hz = rate_hz;
  imu.acc_m_s2.resize(static_cast<Eigen::Index>(samples), 3);
  imu.gyro_rad_s.resize(static_cast<Eigen::Index>(samples), 3);
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    const auto row = static_cast<Eigen::Index>(k);
    imu.time_s.push_back(t);
    imu.acc_m_s2.row(row) << 0.3 * std::sin(t), -0.2 * std::cos(3 * t), 9.81 + 0.01 * t;
    imu.gyro_rad_s.row(row) << 1.5 * std::sin(2 * t), 0.01, -0.7 * std::cos(t);
    imu.orientation.push_back(
        Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * t, Eigen::Vector3d::UnitZ())));
  }
  imu.hasAcc = imu.hasGyro = imu.hasOrientation = true;
  return imu;
}

TEST(XsensMtManagerWriter, RoundTripsThroughTheReader) {
  const ImuRecording written = makeRecording(700, 100.0);  // 7 s: the packet counter stays < 2^16
  const std::string text = writeXsensMtManager(written, {"00B4AAAA", "MTW2-3A7G6", 65000});
  const ImuRecording read = readXsensMtManager(text, "roundtrip.txt");
  ASSERT_EQ(read.size(), written.size());
  EXPECT_EQ(read.rateSource, RateSource::SampleTimeFine);
  EXPECT_NEAR(read.rate_hz, 100.0, 1e-9);
  EXPECT_TRUE(read.gaps.empty());  // the packet counter wrapped at 65536 without a gap
  EXPECT_LT((read.acc_m_s2 - written.acc_m_s2).cwiseAbs().maxCoeff(), 0.5e-6 + 1e-12);
  EXPECT_LT((read.gyro_rad_s - written.gyro_rad_s).cwiseAbs().maxCoeff(), 0.5e-6 + 1e-12);
  for (std::size_t k = 0; k < read.size(); ++k) {
    EXPECT_NEAR(read.time_s[k], written.time_s[k], 1e-9);
    EXPECT_LT(read.orientation[k].angularDistance(written.orientation[k]), 1e-5);
  }
  EXPECT_EQ(read.metadata.at("DeviceId"), "00B4AAAA");
}

TEST(XsensMtManagerWriter, InterpolatedRowsBecomeDroppedPackets) {
  ImuRecording written = makeRecording(50, 100.0);
  written.interpolated.assign(50, false);
  written.interpolated[20] = written.interpolated[21] = true;
  const ImuRecording read = readXsensMtManager(writeXsensMtManager(written), "gap.txt");
  ASSERT_EQ(read.gaps.size(), 1u);
  EXPECT_EQ(read.gaps.front().beforeSample, 20u);
  EXPECT_EQ(read.gaps.front().missingCount, 2u);
  EXPECT_EQ(read.size(), 50u);  // filled again by interpolation, on the same time base
  EXPECT_NEAR(read.time_s[21], 0.21, 1e-9);
}

TEST(XsensMtManagerWriter, RefusesARecordingWithoutInertialData) {
  ImuRecording empty;
  EXPECT_THROW(writeXsensMtManager(empty), std::invalid_argument);
}

}  // namespace
}  // namespace puttkin::io
