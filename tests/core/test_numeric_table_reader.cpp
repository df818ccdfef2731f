// readNumericImuTable: the headerless N x 7 layout, headed CSVs with units, bad input, and
// the real x-io Fusion recording (skipped when the external data is absent).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/io/imu_readers.h"
#include "core/io/imu_timebase.h"
#include "core/io/read_error.h"
#include "core/io/text.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

using test::readErrorOf;

constexpr double kG = 9.80665;

TEST(NumericTableReader, HeaderlessSevenColumnsWhitespaceSeparated) {
  const ImuRecording r = readNumericImuTable(
      "10.00  0.1 0.2 9.8   0.01 0.02 0.03\n"
      "10.01\t0.1 0.2 9.8\t0.01 0.02 0.03\n"
      "10.02  0.1 0.2 9.8   0.01 0.02 0.04\n",
      "thesis.txt");
  EXPECT_EQ(r.provenance.format, "numeric-table");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r.time_s[0], 0.0);
  EXPECT_NEAR(r.time_s[2], 0.02, 1e-12);
  EXPECT_NEAR(r.rate_hz, 100.0, 1e-6);
  EXPECT_EQ(r.rateSource, RateSource::TimeColumn);
  EXPECT_DOUBLE_EQ(r.acc_m_s2(1, 2), 9.8);
  EXPECT_DOUBLE_EQ(r.gyro_rad_s(2, 2), 0.04);
  EXPECT_TRUE(r.hasAcc && r.hasGyro && !r.hasOrientation);
  EXPECT_TRUE(r.orientation.empty());
  EXPECT_TRUE(r.provenance.warnings.empty());
}

class NumericTableSeparator : public ::testing::TestWithParam<const char*> {};

TEST_P(NumericTableSeparator, HeaderlessCommaAndSemicolon) {
  std::string text = "0,1,2,3,4,5,6\n0.5,1,2,3,4,5,6\n";
  for (char& c : text) c = c == ',' ? GetParam()[0] : c;
  const ImuRecording r = readNumericImuTable(text, "sep.csv");
  EXPECT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.rate_hz, 2.0);
  EXPECT_DOUBLE_EQ(r.gyro_rad_s(1, 2), 6.0);
}

INSTANTIATE_TEST_SUITE_P(Separators, NumericTableSeparator, ::testing::Values(",", ";"));

TEST(NumericTableReader, HeaderNamesAreCaseInsensitiveAndAliased) {
  const ImuRecording r = readNumericImuTable(
      "Time_s,ACC_X,acc_y,Acc_Z,Gyro_X,gyro_y,GYR_Z,mag_x\n"
      "1.0,0,0,9.8,0.1,0.2,0.3,40\n"
      "1.1,0,0,9.8,0.1,0.2,0.3,40\n",
      "named.csv");
  EXPECT_NEAR(r.rate_hz, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.gyro_rad_s(0, 1), 0.2);
}

TEST(NumericTableReader, UnitsInTheHeaderAreConvertedToSi) {
  const ImuRecording r = readNumericImuTable(
      "time[ms];acc_x[g];acc_y (g);acc_z[m/s^2];gyr_x[deg/s];gyr_y (deg/s);gyr_z[rad/s]\n"
      "0;1;0.5;9.8;180;90;1\n"
      "5;1;0.5;9.8;180;90;1\n",
      "units.csv");
  EXPECT_NEAR(r.rate_hz, 200.0, 1e-9);
  EXPECT_NEAR(r.time_s[1], 0.005, 1e-15);
  EXPECT_NEAR(r.acc_m_s2(0, 0), kG, 1e-12);
  EXPECT_NEAR(r.acc_m_s2(0, 1), 0.5 * kG, 1e-12);
  EXPECT_DOUBLE_EQ(r.acc_m_s2(0, 2), 9.8);
  EXPECT_NEAR(r.gyro_rad_s(0, 0), 180.0 * kDegToRad, 1e-12);
  EXPECT_NEAR(r.gyro_rad_s(0, 1), 90.0 * kDegToRad, 1e-12);
  EXPECT_DOUBLE_EQ(r.gyro_rad_s(0, 2), 1.0);
}

TEST(NumericTableReader, MicrosecondTime) {
  const ImuRecording r = readNumericImuTable(
      "time[us] acc_x acc_y acc_z gyr_x gyr_y gyr_z\n"
      "1000000 0 0 9.8 0 0 0\n"
      "1002000 0 0 9.8 0 0 0\n",
      "us.txt");
  EXPECT_NEAR(r.rate_hz, 500.0, 1e-9);
}

TEST(NumericTableReader, UnknownUnitIsAnError) {
  const ReadError error =
      readErrorOf([] { readNumericImuTable("time,gyr_x[rpm],gyr_y,gyr_z\n0,1,2,3\n", "rpm.csv"); });
  EXPECT_EQ(error.line(), 1u);
  EXPECT_EQ(error.reason(),
            "unit 'rpm' of column gyr_x[rpm] is not known (expected rad/s or deg/s)");
}

TEST(NumericTableReader, NonMonotonicTimeIsAnErrorAtItsLine) {
  const ReadError error = readErrorOf([] {
    readNumericImuTable("0 0 0 9.8 0 0 0\n0.01 0 0 9.8 0 0 0\n0.005 0 0 9.8 0 0 0\n", "t");
  });
  EXPECT_EQ(error.line(), 3u);
  EXPECT_NE(error.reason().find("time does not increase"), std::string::npos);
}

TEST(NumericTableReader, HeaderlessWithWrongColumnCountIsAnError) {
  const ReadError error = readErrorOf([] { readNumericImuTable("0 1 2 3 4 5\n", "six"); });
  EXPECT_NE(error.reason().find("needs 7 columns"), std::string::npos);
}

TEST(NumericTableReader, NotANumberNamesTheLine) {
  std::string text = "# recorded on the green\n";
  for (int i = 0; i < 5; ++i) text += std::to_string(i) + " 0 0 9.8 0 0 0\n";
  text += "5 0 0 abc 0 0 0\n";
  const ReadError error = readErrorOf([&] { readNumericImuTable(text, "abc.txt"); });
  EXPECT_EQ(error.line(), 7u);
  EXPECT_EQ(error.reason(), "'abc' is not a number (column acc_z)");
}

TEST(NumericTableReader, MissingTimeColumnNeedsTheRate) {
  const std::string text = "acc_x,acc_y,acc_z\n0,0,9.8\n0,0,9.8\n";
  const ReadError error = readErrorOf([&] { readNumericImuTable(text, "notime.csv"); });
  EXPECT_NE(error.reason().find("no time column"), std::string::npos);
  ImuReadOptions options;
  options.rate_hz = 50.0;
  const ImuRecording r = readNumericImuTable(text, "notime.csv", options);
  EXPECT_EQ(r.rateSource, RateSource::User);
  EXPECT_DOUBLE_EQ(r.time_s[1], 0.02);
  EXPECT_FALSE(r.hasGyro);
}

TEST(NumericTableReader, DuplicateAndPartialColumnsAreErrors) {
  EXPECT_EQ(readErrorOf([] {
              readNumericImuTable("time,acc_x,acc_y,acc_z,acc_x\n0,1,2,3,4\n", "dup.csv");
            }).reason(),
            "column acc_x appears twice (columns 2 and 5)");
  EXPECT_EQ(
      readErrorOf([] { readNumericImuTable("time,gyr_x,gyr_z\n0,1,2\n", "partial.csv"); }).reason(),
      "column gyr_y missing");
}

TEST(NumericTableReader, ImplausibleAndInfiniteValuesAreErrors) {
  const ReadError huge =
      readErrorOf([] { readNumericImuTable("0 0 0 9.8 0 0 0\n0.01 0 0 9.8 0 1e308 0\n", "h"); });
  EXPECT_EQ(huge.line(), 2u);
  EXPECT_NE(huge.reason().find("gyr_y value '1e308' is implausible"), std::string::npos);
  // 1e308 g overflows to inf on conversion: still an error, not a silent infinity.
  const ReadError overflow =
      readErrorOf([] { readNumericImuTable("time,acc_x[g],acc_y,acc_z\n0,1e308,0,0\n", "o"); });
  EXPECT_EQ(overflow.line(), 2u);
  EXPECT_EQ(readErrorOf([] { readNumericImuTable("0 0 0 9.8 0 0 inf\n", "i"); }).line(), 1u);
}

TEST(NumericTableReader, EmptyHeaderOnlyAndTruncatedLastLine) {
  EXPECT_EQ(readErrorOf([] { readNumericImuTable("", "e"); }).reason(), "empty file");
  EXPECT_EQ(readErrorOf([] { readNumericImuTable("# only a comment\n\n", "e"); }).reason(),
            "empty file");
  EXPECT_EQ(readErrorOf([] { readNumericImuTable("time,acc_x,acc_y,acc_z\n", "e"); }).reason(),
            "no data rows");
  const ImuRecording cut =
      readNumericImuTable("0 0 0 9.8 0 0 0\n0.01 0 0 9.8 0 0 0\n0.02 0 0 9.", "cut");
  EXPECT_EQ(cut.size(), 2u);
  EXPECT_EQ(cut.provenance.warnings.size(), 1u);
  EXPECT_EQ(cut.provenance.warnings[0].line, 3u);
}

TEST(NumericTableReader, SingleRowNeedsTheRate) {
  EXPECT_THROW(readNumericImuTable("0 0 0 9.8 0 0 0\n", "one"), ReadError);
  ImuReadOptions options;
  options.rate_hz = 100.0;
  EXPECT_EQ(readNumericImuTable("0 0 0 9.8 0 0 0\n", "one", options).size(), 1u);
}

TEST(NumericTableReader, Utf8BomAndCrlf) {
  const ImuRecording r = readNumericImuTable(
      "\xEF\xBB\xBFtime,acc_x,acc_y,acc_z\r\n0,0,0,9.8\r\n0.01,0,0,9.8\r\n", "bom.csv");
  EXPECT_EQ(r.size(), 2u);
  EXPECT_NEAR(r.rate_hz, 100.0, 1e-9);
}

TEST(NumericTableRealFiles, XioFusionSensorDataInDegreesPerSecondAndG) {
  const auto path = test::externalData("xio-fusion/sensor_data.csv");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const std::string bytes = readFileBytes(path.string());
  const ImuRecording r = readNumericImuTable(bytes, "sensor_data.csv");
  EXPECT_EQ(r.size(), 13514u);
  EXPECT_NEAR(r.duration_s(), 135.3, 0.05);
  EXPECT_NEAR(r.rate_hz, 100.0, 1.0);  // intervals vary around 10 ms
  EXPECT_EQ(r.rateSource, RateSource::TimeColumn);
  // First row: gyro 0.01644619 deg/s, acc 0.9970807 g on z.
  EXPECT_NEAR(r.gyro_rad_s(0, 0), 0.01644619 * kDegToRad, 1e-12);
  EXPECT_NEAR(r.acc_m_s2(0, 2), 0.9970807 * kG, 1e-12);
  // The first seconds are at rest: |acc| is g and |gyro| below 1 deg/s.
  for (Eigen::Index i = 0; i < 500; ++i) {
    EXPECT_NEAR(r.acc_m_s2.row(i).norm(), kG, 0.2);  // uncalibrated: about 0.99 g
    EXPECT_LT(r.gyro_rad_s.row(i).norm(), 1.0 * kDegToRad);
  }
  // The motion reaches about 370 deg/s.
  EXPECT_NEAR(r.gyro_rad_s.rowwise().norm().maxCoeff(), 370.0 * kDegToRad, 40.0 * kDegToRad);
}

}  // namespace
}  // namespace puttkin::io
