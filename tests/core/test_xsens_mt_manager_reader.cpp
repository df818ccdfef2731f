// readXsensMtManager: generated files for each feature and failure, then the real exports
// of opensim-core (skipped when the external data is absent).

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "core/io/imu_readers.h"
#include "core/io/imu_timebase.h"
#include "core/io/read_error.h"
#include "core/io/text.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

using test::hasWarningContaining;
using test::readErrorOf;

const char* const kOldHeader =
    "// Start Time: Unknown\n"
    "// Update Rate: 100.0Hz\n"
    "// Filter Profile: human (46.1)\n"
    "// Option Flags: AHS Disabled ICC Disabled \n"
    "// Firmware Version: 4.0.2\n";

const char* const kNewHeader =
    "// General information: \n"
    "//  MT Manager version: 2022.2.0 \n"
    "// Device information: \n"
    "//  DeviceId: 00B42D4B\n"
    "//  ProductCode: MTW2-3A7G6\n"
    "// Device settings: \n"
    "//  Filter Profile: human(46.1)\n"
    "// Coordinate system: ENU\n";

/// A file: `header` lines, then `columns` and `rows` joined by `delimiter`.
std::string mtFile(const std::string& header, const std::vector<std::string>& columns,
                   const std::vector<std::vector<std::string>>& rows, char delimiter = '\t') {
  std::string text = header;
  auto addRow = [&](const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i > 0) text += delimiter;
      text += fields[i];
    }
    text += '\n';
  };
  addRow(columns);
  for (const auto& row : rows) addRow(row);
  return text;
}

const std::vector<std::string> kImuColumns{"PacketCounter", "SampleTimeFine", "Acc_X", "Acc_Y",
                                           "Acc_Z",         "Gyr_X",          "Gyr_Y", "Gyr_Z"};

/// `count` rows at rest, 100 Hz, PacketCounter from `firstPacket`, ticks from `firstTick`.
std::vector<std::vector<std::string>> restRows(std::size_t count, std::uint32_t firstPacket = 0,
                                               std::uint32_t firstTick = 1000) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < count; ++i) {
    const auto packet = static_cast<std::uint32_t>((firstPacket + i) % 65536);
    const auto tick = static_cast<std::uint32_t>(firstTick + 100 * i);
    rows.push_back({std::to_string(packet), std::to_string(tick), "0.01", "-0.02", "9.81", "0.001",
                    "0.002", "-0.003"});
  }
  return rows;
}

ImuReadOptions withRate(double rate_hz) {
  ImuReadOptions options;
  options.rate_hz = rate_hz;
  return options;
}

// --- layouts ------------------------------------------------------------------------------

TEST(XsensMtManagerReader, OldHeaderGivesRateAndMetadata) {
  const ImuRecording r =
      readXsensMtManager(mtFile(kOldHeader, {"PacketCounter", "Acc_X", "Acc_Y", "Acc_Z"},
                                {{"03583", "1", "2", "3"}, {"03584", "4", "5", "6"}}),
                         "old.txt");
  EXPECT_EQ(r.provenance.format, "xsens-mt-manager");
  EXPECT_EQ(r.provenance.file, "old.txt");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.rate_hz, 100.0);
  EXPECT_EQ(r.rateSource, RateSource::FileHeader);
  EXPECT_DOUBLE_EQ(r.time_s[1], 0.01);
  EXPECT_EQ(r.metadata.at("Update Rate"), "100.0Hz");
  EXPECT_EQ(r.metadata.at("Firmware Version"), "4.0.2");
  EXPECT_EQ(r.acc_m_s2(1, 2), 6.0);
}

TEST(XsensMtManagerReader, NewHeaderRateFromSampleTimeFine) {
  const ImuRecording r = readXsensMtManager(mtFile(kNewHeader, kImuColumns, restRows(50)), "n");
  EXPECT_EQ(r.metadata.at("MT Manager version"), "2022.2.0");
  EXPECT_EQ(r.metadata.at("DeviceId"), "00B42D4B");
  EXPECT_EQ(r.metadata.at("Coordinate system"), "ENU");
  EXPECT_EQ(r.metadata.count("General information"), 0u);  // a section title, no value
  EXPECT_DOUBLE_EQ(r.rate_hz, 100.0);
  EXPECT_EQ(r.rateSource, RateSource::SampleTimeFine);
  EXPECT_EQ(r.sampleTimeTickRate_hz, 1e4);
  ASSERT_EQ(r.sampleTime_ticks.size(), 50u);
  EXPECT_EQ(r.sampleTime_ticks[0], 1000);
  EXPECT_NEAR(r.time_s[49], 0.49, 1e-12);
  EXPECT_TRUE(r.hasAcc && r.hasGyro && !r.hasOrientation);
  EXPECT_TRUE(r.provenance.warnings.empty());
  EXPECT_EQ(r.interpolated.size(), 50u);
}

TEST(XsensMtManagerReader, SampleTimeFineAndPacketCounterWrapAround) {
  const ImuRecording r = readXsensMtManager(
      mtFile(kNewHeader, kImuColumns, restRows(10, 65530, 4294967296u - 450u)), "wrap");
  ASSERT_EQ(r.size(), 10u);
  EXPECT_DOUBLE_EQ(r.rate_hz, 100.0);
  EXPECT_NEAR(r.time_s[9], 0.09, 1e-12);
  EXPECT_TRUE(r.gaps.empty());
}

TEST(XsensMtManagerReader, HeaderRateDisagreeingWithSampleTimeFineIsAWarning) {
  std::string header = kOldHeader;
  header.replace(header.find("100.0Hz"), 7, "60.0Hz");
  const ImuRecording r = readXsensMtManager(mtFile(header, kImuColumns, restRows(5)), "d");
  EXPECT_DOUBLE_EQ(r.rate_hz, 100.0);
  EXPECT_TRUE(hasWarningContaining(r, "disagrees with SampleTimeFine"));
}

class XsensMtManagerDelimiter : public ::testing::TestWithParam<char> {};

TEST_P(XsensMtManagerDelimiter, AnyDelimiterWithEmptyFieldsKept) {
  // SampleTimeFine and Year empty in every row, as real exports have them.
  const std::vector<std::string> columns{"PacketCounter", "SampleTimeFine", "Year",
                                         "Acc_X",         "Acc_Y",          "Acc_Z",
                                         "Gyr_X",         "Gyr_Y",          "Gyr_Z"};
  const ImuRecording r = readXsensMtManager(
      mtFile(kOldHeader, columns,
             {{"51400", "", "", "0.074225", "-0.040975", "9.922524", "0.1", "0.2", "0.3"},
              {"51401", "", "", "0.057993", "0.007234", "9.938693", "0.4", "0.5", "0.6"}},
             GetParam()),
      "delim.txt");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.acc_m_s2(0, 0), 0.074225);
  EXPECT_DOUBLE_EQ(r.gyro_rad_s(1, 2), 0.6);
  EXPECT_EQ(r.rateSource, RateSource::FileHeader);
  EXPECT_TRUE(r.sampleTime_ticks.empty());
}

INSTANTIATE_TEST_SUITE_P(TabCommaSemicolonSpace, XsensMtManagerDelimiter,
                         ::testing::Values('\t', ',', ';', ' '));

// --- orientation --------------------------------------------------------------------------

TEST(XsensMtManagerReader, QuaternionIsScalarFirst) {
  const ImuRecording r = readXsensMtManager(
      mtFile(kOldHeader, {"PacketCounter", "Quat_q0", "Quat_q1", "Quat_q2", "Quat_q3"},
             {{"1", "0.5", "0.5", "-0.5", "0.5"}}),
      "q");
  ASSERT_TRUE(r.hasOrientation);
  EXPECT_DOUBLE_EQ(r.orientation[0].w(), 0.5);
  EXPECT_DOUBLE_EQ(r.orientation[0].y(), -0.5);
}

TEST(XsensMtManagerReader, MatrixColumnsByNameGiveTheSensorToGlobalQuaternion) {
  // 90 deg about z: R = [0 -1 0; 1 0 0; 0 0 1], listed column-major as MT Manager does.
  const ImuRecording r = readXsensMtManager(
      mtFile(kOldHeader,
             {"PacketCounter", "Mat[1][1]", "Mat[2][1]", "Mat[3][1]", "Mat[1][2]", "Mat[2][2]",
              "Mat[3][2]", "Mat[1][3]", "Mat[2][3]", "Mat[3][3]"},
             {{"1", "0", "1", "0", "-1", "0", "0", "0", "0", "1"}}),
      "m");
  ASSERT_TRUE(r.hasOrientation);
  const Eigen::Vector3d x = r.orientation[0] * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(x.isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_FALSE(r.hasAcc);
  EXPECT_EQ(r.acc_m_s2.rows(), 1);
  EXPECT_TRUE(std::isnan(r.acc_m_s2(0, 1)));
}

TEST(XsensMtManagerReader, EulerAnglesInDegreesWhenNothingElse) {
  const ImuRecording r = readXsensMtManager(
      mtFile(kOldHeader, {"PacketCounter", "Roll", "Pitch", "Yaw"}, {{"1", "0", "0", "90"}}), "e");
  const Eigen::Vector3d x = r.orientation[0] * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(x.isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(XsensMtManagerReader, NotARotationIsAnError) {
  const ReadError error = readErrorOf([] {
    readXsensMtManager(
        mtFile(kOldHeader, {"PacketCounter", "Quat_q0", "Quat_q1", "Quat_q2", "Quat_q3"},
               {{"1", "0.5", "0", "0", "0"}}),
        "q");
  });
  EXPECT_EQ(error.line(), 7u);
}

// --- missing parts ------------------------------------------------------------------------

TEST(XsensMtManagerReader, NanAndEmptyCellsAreCountedInOneWarning) {
  const ImuRecording r = readXsensMtManager(
      mtFile(kOldHeader, {"PacketCounter", "Acc_X", "Acc_Y", "Acc_Z"},
             {{"1", "NaN", "2", "3"}, {"2", "1", "", "3"}, {"3", "1", "2", "3"}}),
      "nan");
  EXPECT_TRUE(std::isnan(r.acc_m_s2(0, 0)));
  EXPECT_TRUE(std::isnan(r.acc_m_s2(1, 1)));
  EXPECT_TRUE(hasWarningContaining(r, "2 empty or NaN cells (first at line 7, column Acc_X)"));
}

TEST(XsensMtManagerReader, FileWithoutGyroscopeLoadsWithAWarning) {
  const ImuRecording r = readXsensMtManager(
      mtFile(kOldHeader, {"PacketCounter", "Acc_X", "Acc_Y", "Acc_Z"}, {{"1", "1", "2", "3"}}),
      "acc");
  EXPECT_TRUE(r.hasAcc);
  EXPECT_FALSE(r.hasGyro);
  EXPECT_EQ(r.gyro_rad_s.rows(), 1);
  EXPECT_TRUE(r.gyro_rad_s.array().isNaN().all());
  EXPECT_TRUE(hasWarningContaining(r, "no gyroscope columns (Gyr_X, Gyr_Y, Gyr_Z)"));
}

TEST(XsensMtManagerReader, NoRateAnywhereNeedsTheUserRate) {
  const std::string file =
      mtFile(kNewHeader, {"PacketCounter", "Acc_X", "Acc_Y", "Acc_Z"}, {{"1", "1", "2", "3"}});
  const ReadError error = readErrorOf([&] { readXsensMtManager(file, "norate.txt"); });
  EXPECT_EQ(error.reason(),
            "no sample rate in the file (no SampleTimeFine, no Update Rate line): give the "
            "rate (--rate)");
  const ImuRecording r = readXsensMtManager(file, "norate.txt", withRate(50.0));
  EXPECT_EQ(r.rateSource, RateSource::User);
  EXPECT_DOUBLE_EQ(r.rate_hz, 50.0);
}

TEST(XsensMtManagerReader, SampleTimeFineEmptyOnEveryRowFallsBackToTheHeaderRate) {
  auto rows = restRows(3);
  for (auto& row : rows) row[1] = "";
  const ImuRecording r = readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "e");
  EXPECT_EQ(r.rateSource, RateSource::FileHeader);
  const ImuRecording u =
      readXsensMtManager(mtFile(kNewHeader, kImuColumns, rows), "e", withRate(25.0));
  EXPECT_EQ(u.rateSource, RateSource::User);
}

TEST(XsensMtManagerReader, SampleTimeFineEmptyOnSomeRowsIsNotUsedAsClock) {
  auto rows = restRows(3);
  rows[1][1] = "";
  const ImuRecording r = readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "e");
  EXPECT_EQ(r.rateSource, RateSource::FileHeader);
  EXPECT_TRUE(hasWarningContaining(r, "SampleTimeFine is empty on 1 of 3 rows"));
}

// --- dropped packets ----------------------------------------------------------------------

TEST(XsensMtManagerReader, DroppedPacketsAreFilledAndReported) {
  auto rows = restRows(6);
  rows.erase(rows.begin() + 2, rows.begin() + 4);  // packets 2 and 3 lost
  rows[2][2] = "2.0";                              // Acc_X of packet 4
  const ImuRecording r = readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "gap");
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(r.interpolated, (std::vector<bool>{false, false, true, true, false, false}));
  ASSERT_EQ(r.gaps.size(), 1u);
  EXPECT_EQ(r.gaps[0].beforeSample, 2u);
  EXPECT_EQ(r.gaps[0].missingCount, 2u);
  EXPECT_EQ(r.gaps[0].line, 9u);
  EXPECT_NEAR(r.time_s[4], 0.04, 1e-12);  // the row after the gap keeps its own time
  EXPECT_NEAR(r.acc_m_s2(3, 0), 0.01 + (2.0 - 0.01) * 2.0 / 3.0, 1e-12);
  EXPECT_TRUE(hasWarningContaining(r, "2 dropped packets in 1 gaps"));
  ImuReadOptions strict;
  strict.fillDroppedPackets = false;
  EXPECT_EQ(readErrorOf([&] {
              readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "gap", strict);
            }).line(),
            9u);
}

TEST(XsensMtManagerReader, HugeGapIsAnErrorNotGigabytes) {
  auto rows = restRows(2);
  rows[1][0] = "30000";  // 29999 packets = 300 s at 100 Hz
  rows[1][1] = "";
  rows[0][1] = "";
  const ReadError error =
      readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "g"); });
  EXPECT_EQ(error.line(), 8u);
  EXPECT_NE(error.reason().find("too many to fill"), std::string::npos);
}

TEST(XsensMtManagerReader, PacketCounterGoingBackIsNonMonotonicTime) {
  auto rows = restRows(3);
  rows[2][0] = "0";
  const ReadError error =
      readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "b"); });
  EXPECT_EQ(error.line(), 9u);
}

// --- bad input ----------------------------------------------------------------------------

TEST(XsensMtManagerReader, PartialTripletIsAnError) {
  const ReadError error = readErrorOf([] {
    readXsensMtManager(mtFile(kOldHeader, {"PacketCounter", "Gyr_X", "Gyr_Z"}, {{"1", "0", "0"}}),
                       "p");
  });
  EXPECT_EQ(error.line(), 6u);
  EXPECT_EQ(error.reason(), "column Gyr_Y missing");
}

TEST(XsensMtManagerReader, NotANumberNamesLineAndCell) {
  auto rows = restRows(3);
  rows[1][4] = "abc";
  const ReadError error =
      readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "x.txt"); });
  EXPECT_EQ(error.line(), 8u);
  EXPECT_EQ(error.reason(), "'abc' is not a number (column Acc_Z)");
  EXPECT_EQ(std::string(error.what()), "x.txt:8: 'abc' is not a number (column Acc_Z)");
}

TEST(XsensMtManagerReader, DuplicateColumnIsAnError) {
  std::vector<std::string> columns = kImuColumns;
  columns.push_back("Acc_X");
  auto rows = restRows(1);
  rows[0].push_back("1");
  const ReadError error =
      readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, columns, rows), "dup"); });
  EXPECT_EQ(error.reason(), "column Acc_X appears twice (columns 3 and 9)");
}

TEST(XsensMtManagerReader, EmptyFileHeaderOnlyAndCommentsOnlyAreErrors) {
  EXPECT_EQ(readErrorOf([] { readXsensMtManager("", "e"); }).reason(), "empty file");
  EXPECT_EQ(readErrorOf([] { readXsensMtManager("\n \n", "e"); }).reason(), "empty file");
  EXPECT_EQ(readErrorOf([] { readXsensMtManager(kOldHeader, "e"); }).reason(),
            "no header row of column names after the // lines");
  const ReadError headerOnly =
      readErrorOf([] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, {}), "e"); });
  EXPECT_EQ(headerOnly.reason(), "no data rows");
  EXPECT_EQ(headerOnly.line(), 6u);
}

TEST(XsensMtManagerReader, TruncatedLastLineIsDroppedOnlyWhenTheFileIsCutOff) {
  std::string file = mtFile(kOldHeader, kImuColumns, restRows(3));
  file.resize(file.size() - 12);  // the last row loses its last fields and its newline
  const ImuRecording r = readXsensMtManager(file, "cut");
  EXPECT_EQ(r.size(), 2u);
  EXPECT_TRUE(hasWarningContaining(r, "the last line is cut off"));
  const ReadError error = readErrorOf([&] { readXsensMtManager(file + "\n", "cut"); });
  EXPECT_EQ(error.line(), 9u);
}

TEST(XsensMtManagerReader, RowsWithTooManyOrTooFewFieldsAreErrors) {
  auto rows = restRows(3);
  rows[0].push_back("7");
  EXPECT_EQ(
      readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "f"); }).reason(),
      "9 fields where the table has 8");
  rows = restRows(3);
  rows[1].pop_back();
  EXPECT_EQ(
      readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "f"); }).line(),
      8u);
}

TEST(XsensMtManagerReader, InfiniteAndImplausibleValuesAreErrors) {
  auto rows = restRows(3);
  rows[2][3] = "inf";
  EXPECT_EQ(
      readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "f"); }).line(),
      9u);
  rows = restRows(3);
  rows[1][2] = "1e308";
  const ReadError acc =
      readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "f"); });
  EXPECT_EQ(acc.line(), 8u);
  EXPECT_NE(acc.reason().find("Acc_X value '1e308' is implausible"), std::string::npos);
  rows = restRows(3);
  rows[1][6] = "2000";
  const ReadError gyro =
      readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "f"); });
  EXPECT_NE(gyro.reason().find("Gyr_Y value '2000' is implausible"), std::string::npos);
  rows = restRows(3);
  rows[1][0] = "12.5";
  EXPECT_NE(readErrorOf([&] { readXsensMtManager(mtFile(kOldHeader, kImuColumns, rows), "f"); })
                .reason()
                .find("is not a valid PacketCounter"),
            std::string::npos);
}

TEST(XsensMtManagerReader, Utf8BomAndCrlfAreAccepted) {
  std::string file = "\xEF\xBB\xBF" + mtFile(kOldHeader, kImuColumns, restRows(3));
  std::string crlf;
  for (char c : file) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const ImuRecording r = readXsensMtManager(crlf, "bom");
  EXPECT_EQ(r.size(), 3u);
  EXPECT_EQ(r.metadata.at("Start Time"), "Unknown");
}

TEST(XsensMtManagerReader, NoDataColumnsIsAnError) {
  EXPECT_THROW(
      readXsensMtManager(mtFile(kOldHeader, {"PacketCounter", "Mag_X"}, {{"1", "2"}}), "m"),
      ReadError);
}

// --- real exports (opensim-core) ----------------------------------------------------------

ImuRecording readExternal(const std::string& name, const ImuReadOptions& options = {}) {
  const auto path = test::externalData("opensim-core/xsens/" + name);
  return readXsensMtManager(readFileBytes(path.string()), name, options);
}

TEST(XsensMtManagerRealFiles, OldStyle100HzRecording) {
  const auto path = test::externalData("opensim-core/xsens/MT_012005D6_031-000_00B421AF.txt");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const ImuRecording r = readExternal("MT_012005D6_031-000_00B421AF.txt");
  EXPECT_EQ(r.size(), 3369u);
  EXPECT_DOUBLE_EQ(r.rate_hz, 100.0);
  EXPECT_EQ(r.rateSource, RateSource::FileHeader);
  EXPECT_NEAR(r.duration_s(), 33.68, 1e-9);
  EXPECT_TRUE(r.hasAcc && r.hasGyro && r.hasOrientation);
  EXPECT_EQ(r.interpolatedCount(), 0u);
  // At rest in the first seconds: |acc| is g, and the matrix maps acc to +z of ENU.
  for (Eigen::Index i = 0; i < 100; ++i) {
    EXPECT_NEAR(r.acc_m_s2.row(i).norm(), 9.81, 0.15);
    const Eigen::Vector3d up =
        r.orientation[static_cast<std::size_t>(i)] * Eigen::Vector3d(r.acc_m_s2.row(i).transpose());
    EXPECT_NEAR(up.normalized().z(), 1.0, 0.01);
  }
  EXPECT_GT(r.gyro_rad_s.rowwise().norm().maxCoeff(), 1.0);  // the leg swings
  EXPECT_EQ(r.metadata.at("Filter Profile"), "human (46.1)");
}

TEST(XsensMtManagerRealFiles, Orientation40HzWithDroppedPackets) {
  const std::string name = "MT_012005D6-000_sit_to_stand-000_00B421ED.txt";
  PUTTKIN_REQUIRE_EXTERNAL(test::externalData("opensim-core/xsens/" + name));
  const ImuRecording r = readExternal(name);
  EXPECT_EQ(r.size() - r.interpolatedCount(), 1459u);  // the rows of the file
  EXPECT_EQ(r.interpolatedCount(), 68u);               // PacketCounter 35166..36692
  EXPECT_EQ(r.gaps.size(), 64u);
  EXPECT_DOUBLE_EQ(r.rate_hz, 40.0);
  EXPECT_FALSE(r.hasAcc);
  EXPECT_FALSE(r.hasGyro);
  EXPECT_TRUE(r.hasOrientation);
  EXPECT_TRUE(r.acc_m_s2.array().isNaN().all());
  EXPECT_NEAR(r.duration_s(), (36692 - 35166) / 40.0, 1e-9);
  for (const Eigen::Quaterniond& q : r.orientation) EXPECT_NEAR(q.norm(), 1.0, 1e-9);
}

struct RealFile {
  const char* name;
  std::size_t rows;
  double rate_hz;  ///< 0: the file states none
};

class XsensMtManagerAllRealFiles : public ::testing::TestWithParam<RealFile> {};

TEST_P(XsensMtManagerAllRealFiles, LoadWithTheReadmeRowCountAndRate) {
  const RealFile& file = GetParam();
  PUTTKIN_REQUIRE_EXTERNAL(test::externalData(std::string("opensim-core/xsens/") + file.name));
  if (file.rate_hz == 0.0) {
    const ReadError error = readErrorOf([&] { readExternal(file.name); });
    EXPECT_EQ(error.reason(),
              "no sample rate in the file (no SampleTimeFine, no Update Rate line): give the "
              "rate (--rate)");
  }
  const ImuRecording r = readExternal(file.name, withRate(100.0));
  EXPECT_EQ(r.size() - r.interpolatedCount(), file.rows);
  EXPECT_DOUBLE_EQ(r.rate_hz, file.rate_hz == 0.0 ? 100.0 : file.rate_hz);
  EXPECT_EQ(r.rateSource, file.rate_hz == 0.0 ? RateSource::User : RateSource::FileHeader);
  EXPECT_EQ(r.provenance.format, "xsens-mt-manager");
  if (r.hasAcc) {
    EXPECT_NEAR(r.acc_m_s2.row(1).norm(), 9.81, 0.3);
  }
}

INSTANTIATE_TEST_SUITE_P(
    OpensimCore, XsensMtManagerAllRealFiles,
    ::testing::Values(RealFile{"MT_012005D6_031-000_00B421AF.txt", 3369, 100.0},
                      RealFile{"MT_012005D6-000_sit_to_stand-000_00B421ED.txt", 1459, 40.0},
                      RealFile{"test1_00B421E6.txt", 3, 100.0},
                      RealFile{"MT46_01-000_00B42D4D.txt", 5, 100.0},
                      RealFile{"MT46_01-000_00B42D4E.txt", 5, 100.0},
                      RealFile{"MT_01200454_000-000_00B40DE4.txt", 4, 0.0},
                      RealFile{"MT_01200312-002-000_00B474BA.txt", 5, 0.0},
                      RealFile{"MT2022_ACC_00B42D4B.txt", 5, 0.0},
                      RealFile{"MT2022_ACC_GYRO_ROT_EULER_TAB_00B42D4F.txt", 5, 0.0},
                      RealFile{"MT2022_ACC_GYRO_ROT_ALL_TAB_NAN_00B42D4B.txt", 5, 0.0},
                      RealFile{"MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt", 5, 0.0},
                      RealFile{"MT2022_ACC_GYRO_ROT_MAT_SEMICOLON_00B42D4B.txt", 5, 0.0},
                      RealFile{"MT2022_ACC_GYRO_ROT_MAT_SPACE_00B42D4B.txt", 5, 0.0}),
    // Test names from the file names, so a failure says which export broke.
    [](const ::testing::TestParamInfo<RealFile>& info) {
      std::string name = info.param.name;
      name = name.substr(0, name.rfind('.'));
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(XsensMtManagerRealFiles, DelimitersGiveTheSameDataAndMatrixMatchesQuaternion) {
  PUTTKIN_REQUIRE_EXTERNAL(
      test::externalData("opensim-core/xsens/MT2022_ACC_GYRO_ROT_ALL_TAB_NAN_00B42D4B.txt"));
  const ImuReadOptions options = withRate(100.0);
  const ImuRecording all = readExternal("MT2022_ACC_GYRO_ROT_ALL_TAB_NAN_00B42D4B.txt", options);
  EXPECT_TRUE(std::isnan(all.acc_m_s2(0, 0)));  // hand-edited NaN in row 1
  EXPECT_TRUE(hasWarningContaining(all, "1 empty or NaN cells"));
  for (const char* name : {"MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt",
                           "MT2022_ACC_GYRO_ROT_MAT_SEMICOLON_00B42D4B.txt",
                           "MT2022_ACC_GYRO_ROT_MAT_SPACE_00B42D4B.txt"}) {
    SCOPED_TRACE(name);
    const ImuRecording r = readExternal(name, options);
    EXPECT_TRUE(r.gyro_rad_s.isApprox(all.gyro_rad_s));
    EXPECT_DOUBLE_EQ(r.acc_m_s2(4, 2), all.acc_m_s2(4, 2));
    for (std::size_t i = 0; i < r.size(); ++i) {
      // Mat (this file) and Quat (the other) are the same orientation.
      EXPECT_NEAR(std::abs(r.orientation[i].dot(all.orientation[i])), 1.0, 1e-5);
    }
  }
}

TEST(XsensMtManagerRealFiles, EulerConventionMatchesTheQuaternion) {
  const auto path =
      test::externalData("opensim-core/xsens/MT2022_ACC_GYRO_ROT_ALL_TAB_NAN_00B42D4B.txt");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  // Row 1 of the file: Roll, Pitch, Yaw and Quat_q0..q3.
  const Eigen::Quaterniond fromEuler = quaternionFromXsensEuler(-0.036609, -0.590193, -116.105418);
  const Eigen::Quaterniond quat(-0.529130, 0.004539, 0.002454, 0.848525);
  EXPECT_NEAR(std::abs(fromEuler.dot(quat.normalized())), 1.0, 1e-6);
  const ImuRecording r =
      readExternal("MT2022_ACC_GYRO_ROT_ALL_TAB_NAN_00B42D4B.txt", withRate(100.0));
  EXPECT_NEAR(std::abs(r.orientation[0].dot(quat.normalized())), 1.0, 1e-12);
}

}  // namespace
}  // namespace puttkin::io
