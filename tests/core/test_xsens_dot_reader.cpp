// readXsensDot on generated DOT CSV exports (the layout of the Movella DOT app's exports).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/io/imu_readers.h"
#include "core/io/imu_timebase.h"
#include "core/io/read_error.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

using test::hasWarningContaining;
using test::readErrorOf;

const char* const kPreamble =
    "sep=,\n"
    "DeviceTag:,bei\n"
    "FirmwareVersion:,1.6.0\n"
    "AppVersion:,2021.0\n"
    "StartTime: ,2021-08-30_17:05:05_000 GMT+8\n"
    "\xC2\xA9 Xsens Technologies B. V. 2005-2021\n"
    "\n";  // the header row is line 8

/// Rows of a 120 Hz DOT recording (steps of 8333/8334 us) from `firstTick`.
std::string inertialRows(std::size_t count, std::uint32_t firstTick = 2974023062u,
                         std::size_t skipPacket = static_cast<std::size_t>(-1)) {
  std::string rows;
  std::uint64_t tick = firstTick;
  for (std::size_t i = 0; i < count; ++i, tick += (i % 3 == 0 ? 8334 : 8333)) {
    if (i == skipPacket) continue;
    rows += std::to_string(i) + "," + std::to_string(tick % 4294967296u) +
            ",-179.98,-0.25,-136.18,0.06,0.016,-9.65,57.29577951308232,0.0,-28.64788975654116\n";
  }
  return rows;
}

const char* const kInertialHeader =
    "PacketCounter,SampleTimeFine,Euler_X,Euler_Y,Euler_Z,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z\n";

TEST(XsensDotReader, InertialExportInSiUnitsWithRateFromMicroseconds) {
  const ImuRecording r =
      readXsensDot(std::string(kPreamble) + kInertialHeader + inertialRows(121), "dot.csv");
  EXPECT_EQ(r.provenance.format, "xsens-dot-csv");
  ASSERT_EQ(r.size(), 121u);
  EXPECT_NEAR(r.rate_hz, 120.0, 0.01);
  EXPECT_EQ(r.rateSource, RateSource::SampleTimeFine);
  EXPECT_EQ(r.sampleTimeTickRate_hz, 1e6);
  EXPECT_NEAR(r.time_s.back(), 1.0, 1e-5);
  EXPECT_DOUBLE_EQ(r.acc_m_s2(0, 2), -9.65);
  EXPECT_NEAR(r.gyro_rad_s(0, 0), 1.0, 1e-12);  // 57.3 deg/s
  EXPECT_NEAR(r.gyro_rad_s(0, 2), -0.5, 1e-12);
  EXPECT_TRUE(r.hasAcc && r.hasGyro && r.hasOrientation);  // Euler_X..Z
  EXPECT_EQ(r.metadata.at("DeviceTag"), "bei");
  EXPECT_EQ(r.metadata.at("StartTime"), "2021-08-30_17:05:05_000 GMT+8");
  EXPECT_TRUE(r.provenance.warnings.empty());
}

TEST(XsensDotReader, EulerAnglesAreRollPitchYawInDegrees) {
  const ImuRecording r =
      readXsensDot(std::string(kPreamble) + kInertialHeader + inertialRows(2), "dot.csv");
  const Eigen::Quaterniond expected = quaternionFromXsensEuler(-179.98, -0.25, -136.18);
  EXPECT_NEAR(std::abs(r.orientation[0].dot(expected)), 1.0, 1e-12);
}

TEST(XsensDotReader, QuaternionModeWithFreeAccelerationHasNoAccelerometer) {
  const std::string file =
      "sep=,\nDeviceTag:,zdt\nOutputRate:,60Hz\n"
      "Measurement Mode:,Sensor fusion Mode - Extended(Quaternion)\n\n"
      "PacketCounter,SampleTimeFine,Quat_W,Quat_X,Quat_Y,Quat_Z,FreeAcc_X,FreeAcc_Y,FreeAcc_Z,"
      "Status\n"
      "1,3343444552,0.411830,-0.431467,-0.561427,-0.573619,0.016456,0.019243,-0.046306,0\n"
      "2,3343461219,0.411772,-0.431521,-0.561456,-0.573592,0.061540,0.031383,-0.051996,0\n"
      "3,3343477886,0.411681,-0.431604,-0.561482,-0.573569,0.033102,0.039299,-0.068391,0\n";
  const ImuRecording r = readXsensDot(file, "quat.csv");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r.rate_hz, 60.0, 0.01);
  EXPECT_EQ(r.metadata.at("OutputRate"), "60Hz");
  EXPECT_EQ(r.metadata.at("Measurement Mode"), "Sensor fusion Mode - Extended(Quaternion)");
  EXPECT_TRUE(r.hasOrientation);
  EXPECT_NEAR(r.orientation[0].w(), 0.411830, 1e-5);
  EXPECT_NEAR(r.orientation[0].z(), -0.573619, 1e-5);
  EXPECT_FALSE(r.hasAcc);
  EXPECT_FALSE(r.hasGyro);
  EXPECT_TRUE(hasWarningContaining(r, "FreeAcc_* has gravity removed"));
}

TEST(XsensDotReader, DroppedPacketsAreFilledAndTimeFollowsSampleTimeFine) {
  const ImuRecording r =
      readXsensDot(std::string(kPreamble) + kInertialHeader + inertialRows(10, 1000, 4), "gap.csv");
  ASSERT_EQ(r.size(), 10u);
  EXPECT_EQ(r.interpolatedCount(), 1u);
  EXPECT_TRUE(r.interpolated[4]);
  EXPECT_NEAR(r.rate_hz, 120.0, 0.01);
  EXPECT_EQ(r.gaps.at(0).line, 13u);  // header at 8, packets 0..3 at 9..12, packet 5 at 13
  EXPECT_TRUE(hasWarningContaining(r, "1 dropped packets in 1 gaps"));
}

TEST(XsensDotReader, MicrosecondClockWrapsAt32Bits) {
  const ImuRecording r = readXsensDot(
      std::string(kPreamble) + kInertialHeader + inertialRows(20, 4294967296u - 50000u), "w");
  EXPECT_EQ(r.size(), 20u);
  EXPECT_NEAR(r.time_s.back(), 19.0 / 120.0, 1e-5);
  EXPECT_TRUE(r.gaps.empty());
}

TEST(XsensDotReader, WithoutSepLineOrPreamble) {
  const ImuRecording r = readXsensDot(std::string(kInertialHeader) + inertialRows(3), "bare");
  EXPECT_EQ(r.size(), 3u);
}

TEST(XsensDotReader, SemicolonSeparator) {
  std::string rows = inertialRows(3);
  for (char& c : rows) c = c == ',' ? ';' : c;
  std::string header = kInertialHeader;
  for (char& c : header) c = c == ',' ? ';' : c;
  const ImuRecording r = readXsensDot("sep=;\nDeviceTag:;x\n" + header + rows, "semi");
  EXPECT_EQ(r.size(), 3u);
  EXPECT_EQ(r.metadata.at("DeviceTag"), "x");
}

TEST(XsensDotReader, OutputRateIsUsedWithoutSampleTimeFine) {
  const ImuRecording r = readXsensDot(
      "sep=,\nOutputRate:,30Hz\nPacketCounter,Acc_X,Acc_Y,Acc_Z\n1,0,0,9.8\n2,0,0,9.8\n", "r");
  EXPECT_EQ(r.rateSource, RateSource::FileHeader);
  EXPECT_DOUBLE_EQ(r.rate_hz, 30.0);
}

TEST(XsensDotReader, NoRateIsAnErrorNamingTheDotHeaderLine) {
  const ReadError error =
      readErrorOf([] { readXsensDot("sep=,\nPacketCounter,Acc_X,Acc_Y,Acc_Z\n1,0,0,9.8\n", "r"); });
  EXPECT_EQ(error.reason(),
            "no sample rate in the file (no SampleTimeFine, no OutputRate line): give the rate "
            "(--rate)");
}

TEST(XsensDotReader, BadInputIsAReadError) {
  EXPECT_EQ(readErrorOf([] { readXsensDot("", "e"); }).reason(), "empty file");
  EXPECT_EQ(readErrorOf([] { readXsensDot("sep=,\nDeviceTag:,x\n", "e"); }).reason(),
            "no header row naming PacketCounter or SampleTimeFine");
  const ReadError partial = readErrorOf([] {
    readXsensDot("PacketCounter,SampleTimeFine,Quat_W,Quat_X,Quat_Y\n1,100,1,0,0\n", "p");
  });
  EXPECT_EQ(partial.reason(), "column Quat_Z missing");
  const ReadError notNumber = readErrorOf([] {
    readXsensDot(
        std::string(kInertialHeader) + "0,100,0,0,0,0,0,9.8,0,0,0\n1,x,0,0,0,0,0,9.8,0,0,0\n", "n");
  });
  EXPECT_EQ(notNumber.line(), 3u);
  EXPECT_EQ(notNumber.reason(), "'x' is not a number (column SampleTimeFine)");
  // 2000 deg/s is fine, 1e5 deg/s (1745 rad/s) is not.
  const ReadError gyro = readErrorOf(
      [] { readXsensDot(std::string(kInertialHeader) + "0,100,0,0,0,0,0,9.8,2000,0,1e5\n", "g"); });
  EXPECT_NE(gyro.reason().find("Gyr_Z value '1e5' is implausible"), std::string::npos);
}

}  // namespace
}  // namespace puttkin::io
