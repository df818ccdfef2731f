// Time base and column-table helpers shared by the IMU readers (core/io/imu_timebase.h).

#include "core/io/imu_timebase.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/io/read_error.h"
#include "core/io/text.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

using test::hasWarningContaining;
using test::readErrorOf;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::size_t> linesFrom(std::size_t first, std::size_t count) {
  std::vector<std::size_t> lines(count);
  for (std::size_t i = 0; i < count; ++i) lines[i] = first + i;
  return lines;
}

/// A recording of `count` rows read (acc = row index on x), ready for applySensorClock.
ImuRecording rowsRead(std::size_t count) {
  ImuRecording recording;
  recording.provenance.file = "test.txt";
  recording.acc_m_s2 = Eigen::MatrixX3d::Zero(static_cast<Eigen::Index>(count), 3);
  recording.gyro_rad_s = Eigen::MatrixX3d::Zero(static_cast<Eigen::Index>(count), 3);
  for (std::size_t i = 0; i < count; ++i) {
    recording.acc_m_s2(static_cast<Eigen::Index>(i), 0) = static_cast<double>(i);
  }
  recording.hasAcc = recording.hasGyro = true;
  return recording;
}

// --- unwrapCounter ------------------------------------------------------------------------

TEST(UnwrapCounter, PacketCounterWrapsAt16Bits) {
  const auto unwrapped = unwrapCounter({65534, 65535, 0, 1}, kPacketCounterBits, "PacketCounter",
                                       linesFrom(7, 4), "f");
  EXPECT_EQ(unwrapped, (std::vector<std::int64_t>{65534, 65535, 65536, 65537}));
}

TEST(UnwrapCounter, SampleTimeFineWrapsAt32Bits) {
  const auto unwrapped = unwrapCounter({4294967196u, 4294967296u - 4u, 96u}, kSampleTimeFineBits,
                                       "SampleTimeFine", linesFrom(1, 3), "f");
  EXPECT_EQ(unwrapped, (std::vector<std::int64_t>{4294967196LL, 4294967292LL, 4294967296LL + 96}));
}

TEST(UnwrapCounter, JumpAcrossTheWrapIsOneStepPlusTheGap) {
  const auto unwrapped =
      unwrapCounter({65530, 3}, kPacketCounterBits, "PacketCounter", linesFrom(1, 2), "f");
  EXPECT_EQ(unwrapped[1] - unwrapped[0], 9);
}

TEST(UnwrapCounter, RepeatedValueIsNonMonotonicTimeAtItsLine) {
  const ReadError error = readErrorOf([] {
    unwrapCounter({10, 11, 11}, kPacketCounterBits, "PacketCounter", linesFrom(20, 3), "f.txt");
  });
  EXPECT_EQ(error.line(), 22u);
  EXPECT_NE(error.reason().find("PacketCounter repeats"), std::string::npos);
}

TEST(UnwrapCounter, CounterGoingBackIsAnError) {
  const ReadError error = readErrorOf([] {
    unwrapCounter({10, 11, 5}, kPacketCounterBits, "PacketCounter", linesFrom(20, 3), "f.txt");
  });
  EXPECT_EQ(error.line(), 22u);
  EXPECT_NE(error.reason().find("goes back (from 11 to 5)"), std::string::npos);
}

// --- sampleTickStep -----------------------------------------------------------------------

TEST(SampleTickStep, MedianIgnoresDroppedPacketsWhenThePacketCounterIsKnown) {
  // Half the steps skip a packet: a plain median of tick steps would say 200.
  const std::vector<std::int64_t> ticks{0, 200, 400, 500, 700, 900};
  const std::vector<std::int64_t> packets{0, 2, 4, 5, 7, 9};
  EXPECT_DOUBLE_EQ(sampleTickStep(ticks, packets), 100.0);
}

TEST(SampleTickStep, DotMicrosecondStepsAlternateAndAreAveraged) {
  std::vector<std::int64_t> ticks{0};
  for (int i = 0; i < 30; ++i) ticks.push_back(ticks.back() + (i % 3 == 0 ? 16666 : 16667));
  EXPECT_NEAR(1e6 / sampleTickStep(ticks, {}), 60.0, 1e-3);
}

TEST(SampleTickStep, OneSampleGivesNoStep) {
  EXPECT_EQ(sampleTickStep({5}, {}), 0.0);
}

// --- gap detection and limits -------------------------------------------------------------

TEST(FindCounterGaps, IndicesCountTheRowsFilledBefore) {
  const auto gaps = findCounterGaps({0, 1, 3, 4, 7}, linesFrom(10, 5));
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_EQ(gaps[0].beforeSample, 2u);
  EXPECT_EQ(gaps[0].missingCount, 1u);
  EXPECT_EQ(gaps[0].line, 12u);
  EXPECT_EQ(gaps[1].beforeSample, 5u);  // row 4 of the file, after one filled row
  EXPECT_EQ(gaps[1].missingCount, 2u);
  EXPECT_EQ(gaps[1].line, 14u);
}

TEST(FindTickGaps, JumpsOfSeveralStepsAreMissingSamples) {
  const auto gaps = findTickGaps({0, 100, 300, 400, 401 + 399}, 100.0, linesFrom(1, 5), "f");
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_EQ(gaps[0].beforeSample, 2u);
  EXPECT_EQ(gaps[0].missingCount, 1u);
  EXPECT_EQ(gaps[1].missingCount, 3u);
}

TEST(FindTickGaps, AHugeJumpIsAnErrorNotAnAllocation) {
  const ReadError error = readErrorOf([] {
    findTickGaps({0, 100, 4000000000LL}, 100.0, linesFrom(5, 3), "f");
  });
  EXPECT_EQ(error.line(), 7u);
}

TEST(CheckGapLimits, LongGapsAndTooManyPacketsAreErrors) {
  EXPECT_NO_THROW(checkGapLimits({{5, 999, 12}}, 100.0, 10, "f"));
  EXPECT_EQ(readErrorOf([] { checkGapLimits({{5, 1001, 12}}, 100.0, 10, "f"); }).line(), 12u);
  EXPECT_EQ(readErrorOf([] { checkGapLimits({{5, 100001, 3}}, 1e5, 10, "f"); }).line(), 3u);
  // Each gap small, the total too large for the rows read.
  std::vector<PacketGap> gaps;
  for (std::size_t i = 0; i < 200; ++i) gaps.push_back({i * 900, 899, i + 1});
  const ReadError total = readErrorOf([&] { checkGapLimits(gaps, 1000.0, 200, "f"); });
  EXPECT_NE(total.reason().find("more than can be filled"), std::string::npos);
}

// --- fillGaps -----------------------------------------------------------------------------

TEST(FillGaps, InsertsInterpolatedRowsMarkedAndAtTheGapLine) {
  ImuRecording recording = rowsRead(3);
  recording.time_s = {0.0, 0.01, 0.04};
  recording.sampleTime_ticks = {0, 100, 400};
  recording.acc_m_s2(2, 0) = 5.0;
  recording.gyro_rad_s(1, 2) = kNaN;  // NaN next to a gap stays NaN
  recording.orientation = {Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity(),
                           Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))};
  recording.interpolated.assign(3, false);
  std::vector<std::size_t> lines{7, 8, 9};
  fillGaps(recording, lines, {{2, 2, 9}});

  ASSERT_EQ(recording.size(), 5u);
  EXPECT_EQ(recording.interpolated, (std::vector<bool>{false, false, true, true, false}));
  EXPECT_EQ(lines, (std::vector<std::size_t>{7, 8, 9, 9, 9}));
  EXPECT_NEAR(recording.time_s[2], 0.02, 1e-12);
  EXPECT_NEAR(recording.time_s[3], 0.03, 1e-12);
  EXPECT_EQ(recording.sampleTime_ticks, (std::vector<std::int64_t>{0, 100, 200, 300, 400}));
  EXPECT_NEAR(recording.acc_m_s2(2, 0), 1.0 + (5.0 - 1.0) / 3.0, 1e-12);
  EXPECT_TRUE(std::isnan(recording.gyro_rad_s(2, 2)));
  const double angle = Eigen::AngleAxisd(recording.orientation[3]).angle();
  EXPECT_NEAR(angle, 0.2, 1e-9);  // slerp two thirds of the way
  ASSERT_EQ(recording.gaps.size(), 1u);
  EXPECT_EQ(recording.interpolatedCount(), 2u);
}

TEST(RequireIncreasingTime, EqualTimesAreAnErrorAtTheLine) {
  const ReadError error = readErrorOf([] {
    requireIncreasingTime({0.0, 0.1, 0.1}, {3, 4, 5}, "f.csv");
  });
  EXPECT_EQ(error.line(), 5u);
  EXPECT_NE(error.reason().find("time does not increase"), std::string::npos);
}

TEST(ParseRateText, AcceptsTheHeaderSpellings) {
  EXPECT_EQ(parseRateText("100.0Hz"), 100.0);
  EXPECT_EQ(parseRateText(" 60 Hz "), 60.0);
  EXPECT_EQ(parseRateText("40"), 40.0);
  EXPECT_FALSE(parseRateText("fast"));
  EXPECT_FALSE(parseRateText("-5Hz"));
  EXPECT_FALSE(parseRateText("1kHz"));
  EXPECT_FALSE(parseRateText(""));
}

// --- applySensorClock ---------------------------------------------------------------------

TEST(ApplySensorClock, RateFromSampleTimeFineAndTimeFromTicks) {
  ImuRecording recording = rowsRead(4);
  SensorClock clock;
  clock.packetCounter = {65534, 65535, 0, 1};
  clock.sampleTimeFine = {4294967296u - 50u, 50, 150, 250};
  applySensorClock(recording, linesFrom(6, 4), clock, {});
  EXPECT_DOUBLE_EQ(recording.rate_hz, 100.0);
  EXPECT_EQ(recording.rateSource, RateSource::SampleTimeFine);
  EXPECT_EQ(recording.sampleTimeTickRate_hz, kMtManagerTickRate_hz);
  EXPECT_NEAR(recording.time_s[3], 0.03, 1e-12);
  EXPECT_TRUE(recording.gaps.empty());
}

TEST(ApplySensorClock, HeaderRateThatDisagreesWithSampleTimeFineIsAWarning) {
  ImuRecording recording = rowsRead(3);
  SensorClock clock;
  clock.sampleTimeFine = {0, 100, 200};
  clock.headerRate_hz = 120.0;
  applySensorClock(recording, linesFrom(1, 3), clock, {});
  EXPECT_DOUBLE_EQ(recording.rate_hz, 100.0);
  EXPECT_TRUE(hasWarningContaining(recording.provenance, "disagrees with SampleTimeFine"));
}

TEST(ApplySensorClock, WithoutAnyClockTheGivenRateIsUsed) {
  ImuRecording recording = rowsRead(3);
  ImuReadOptions options;
  options.rate_hz = 50.0;
  applySensorClock(recording, linesFrom(1, 3), SensorClock{}, options);
  EXPECT_EQ(recording.rateSource, RateSource::User);
  EXPECT_DOUBLE_EQ(recording.time_s[2], 0.04);
  EXPECT_TRUE(hasWarningContaining(recording.provenance, "cannot be detected"));
}

TEST(ApplySensorClock, WithoutAnyRateItIsAnErrorSayingWhatToDo) {
  ImuRecording recording = rowsRead(3);
  const ReadError error =
      readErrorOf([&] { applySensorClock(recording, linesFrom(1, 3), SensorClock{}, {}); });
  EXPECT_EQ(error.reason(),
            "no sample rate in the file (no SampleTimeFine, no Update Rate line): give the "
            "rate (--rate)");
}

TEST(ApplySensorClock, ImplausibleGivenRateIsAnError) {
  ImuRecording recording = rowsRead(3);
  ImuReadOptions options;
  options.rate_hz = 0.0;
  EXPECT_THROW(applySensorClock(recording, linesFrom(1, 3), SensorClock{}, options), ReadError);
}

TEST(ApplySensorClock, DroppedPacketsAreFilledWithoutShiftingTheRowsRead) {
  ImuRecording recording = rowsRead(4);
  SensorClock clock;
  clock.packetCounter = {65533, 65534, 1, 2};  // 65535 and 0 missing across the wrap
  clock.headerRate_hz = 100.0;
  applySensorClock(recording, linesFrom(6, 4), clock, {});
  ASSERT_EQ(recording.size(), 6u);
  EXPECT_EQ(recording.interpolatedCount(), 2u);
  EXPECT_NEAR(recording.time_s[4], 0.04, 1e-12);  // the row read after the gap
  EXPECT_NEAR(recording.acc_m_s2(2, 0), 1.0 + 1.0 / 3.0, 1e-12);
  ASSERT_EQ(recording.gaps.size(), 1u);
  EXPECT_EQ(recording.gaps[0].line, 8u);
  EXPECT_TRUE(hasWarningContaining(recording.provenance, "2 dropped packets in 1 gaps"));
}

TEST(ApplySensorClock, DroppedPacketsAreAnErrorWhenFillingIsOff) {
  ImuRecording recording = rowsRead(3);
  SensorClock clock;
  clock.packetCounter = {1, 2, 5};
  clock.headerRate_hz = 100.0;
  ImuReadOptions options;
  options.fillDroppedPackets = false;
  const ReadError error =
      readErrorOf([&] { applySensorClock(recording, linesFrom(6, 3), clock, options); });
  EXPECT_EQ(error.line(), 8u);
}

TEST(ApplySensorClock, SampleTimeFineJumpsFindGapsWithoutPacketCounter) {
  ImuRecording recording = rowsRead(4);
  SensorClock clock;
  clock.sampleTimeFine = {1000, 1100, 1200, 1500};
  applySensorClock(recording, linesFrom(1, 4), clock, {});
  EXPECT_EQ(recording.size(), 6u);
  EXPECT_NEAR(recording.time_s.back(), 0.05, 1e-12);
}

TEST(ApplySensorClock, ClocksThatDisagreeAreAWarning) {
  ImuRecording recording = rowsRead(5);
  SensorClock clock;
  clock.packetCounter = {1, 2, 3, 4, 5};
  clock.sampleTimeFine = {0, 100, 200, 300, 900};
  applySensorClock(recording, linesFrom(1, 5), clock, {});
  EXPECT_TRUE(hasWarningContaining(recording.provenance, "disagree on 1 of 4 steps"));
}

// --- applyTimeColumn ----------------------------------------------------------------------

TEST(ApplyTimeColumn, ZeroBasedTimeAndMedianRate) {
  ImuRecording recording = rowsRead(4);
  applyTimeColumn(recording, {12.0, 12.01, 12.02, 12.05}, linesFrom(2, 4), {});
  EXPECT_DOUBLE_EQ(recording.time_s[0], 0.0);
  EXPECT_NEAR(recording.time_s[3], 0.05, 1e-12);
  EXPECT_NEAR(recording.rate_hz, 100.0, 1e-9);
  EXPECT_EQ(recording.rateSource, RateSource::TimeColumn);
  EXPECT_TRUE(hasWarningContaining(recording.provenance, "kept as in the file"));
}

TEST(ApplyTimeColumn, NonMonotonicTimeIsAnErrorAtItsLine) {
  ImuRecording recording = rowsRead(3);
  const ReadError error = readErrorOf([&] {
    applyTimeColumn(recording, {0.0, 0.02, 0.01}, linesFrom(2, 3), {});
  });
  EXPECT_EQ(error.line(), 4u);
}

TEST(ApplyTimeColumn, NoTimeColumnNeedsTheRate) {
  ImuRecording recording = rowsRead(3);
  EXPECT_THROW(applyTimeColumn(recording, {}, linesFrom(2, 3), {}), ReadError);
  ImuReadOptions options;
  options.rate_hz = 200.0;
  applyTimeColumn(recording, {}, linesFrom(2, 3), options);
  EXPECT_EQ(recording.rateSource, RateSource::User);
  EXPECT_DOUBLE_EQ(recording.time_s[2], 0.01);
}

// --- column table -------------------------------------------------------------------------

TEST(AssignColumn, DuplicateColumnNamesBothPositions) {
  ImuTableHeader header;
  header.line = 6;
  assignColumn(header, ImuColumn::AccX, 4, "Acc_X", "f");
  const ReadError error =
      readErrorOf([&] { assignColumn(header, ImuColumn::AccX, 8, "Acc_X", "f"); });
  EXPECT_EQ(error.line(), 6u);
  EXPECT_EQ(error.reason(), "column Acc_X appears twice (columns 5 and 9)");
}

TEST(RequireCompleteGroups, PartialTripletNamesTheMissingColumn) {
  ImuTableHeader header;
  header.names[columnIndex(ImuColumn::GyrY)] = "Gyr_Y";
  assignColumn(header, ImuColumn::GyrX, 1, "Gyr_X", "f");
  assignColumn(header, ImuColumn::GyrZ, 2, "Gyr_Z", "f");
  const ReadError error = readErrorOf([&] { requireCompleteGroups(header, "f"); });
  EXPECT_EQ(error.reason(), "column Gyr_Y missing");
}

ImuTableHeader twoColumnHeader() {
  ImuTableHeader header;
  header.line = 1;
  header.delimiter = ',';
  header.fieldCount = 3;
  assignColumn(header, ImuColumn::Time, 0, "time", "f");
  assignColumn(header, ImuColumn::AccX, 2, "acc_x", "f");
  return header;
}

TEST(ParseTableRows, TrailingDelimiterIsAcceptedAndIgnoredColumnsNotParsed) {
  const std::string content = "time,junk,acc_x\n0,abc,1.5,\n0.01,,2.5\n";
  const auto lines = splitLines(content);
  Provenance provenance;
  const ImuTableRows rows = parseTableRows(lines, 1, twoColumnHeader(), true, provenance);
  EXPECT_EQ(rows.lines, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(rows.values[columnIndex(ImuColumn::AccX)], (std::vector<double>{1.5, 2.5}));
}

TEST(ParseTableRows, CutOffLastLineWithoutNewlineIsDroppedWithAWarning) {
  const std::string content = "time,junk,acc_x\n0,x,1\n0.01,x";
  const auto lines = splitLines(content);
  Provenance provenance;
  const ImuTableRows rows =
      parseTableRows(lines, 1, twoColumnHeader(), endsWithLineTerminator(content), provenance);
  EXPECT_EQ(rows.lines.size(), 1u);
  ASSERT_EQ(provenance.warnings.size(), 1u);
  EXPECT_EQ(provenance.warnings[0].line, 3u);
}

TEST(ParseTableRows, ShortLineThatEndsWithNewlineIsAnError) {
  const std::string content = "time,junk,acc_x\n0,x,1\n0.01,x\n";
  const auto lines = splitLines(content);
  Provenance provenance;
  const ReadError error = readErrorOf([&] {
    parseTableRows(lines, 1, twoColumnHeader(), endsWithLineTerminator(content), provenance);
  });
  EXPECT_EQ(error.line(), 3u);
  EXPECT_EQ(error.reason(), "2 fields where the table has 3");
}

TEST(ParseTableRows, ImplausibleAndInvalidValuesAreErrorsNamingLineAndColumn) {
  Provenance provenance;
  const std::string huge = "t,j,a\n0,x,1e308\n";
  const ReadError hugeError = readErrorOf(
      [&] { parseTableRows(splitLines(huge), 1, twoColumnHeader(), true, provenance); });
  EXPECT_EQ(hugeError.line(), 2u);
  EXPECT_NE(hugeError.reason().find("acc_x value '1e308' is implausible"), std::string::npos);
  const std::string infinite = "t,j,a\n0,x,1\n0.1,x,inf\n";
  const ReadError infError = readErrorOf(
      [&] { parseTableRows(splitLines(infinite), 1, twoColumnHeader(), true, provenance); });
  EXPECT_EQ(infError.line(), 3u);
  EXPECT_EQ(infError.reason(), "'inf' is not a number (column acc_x)");
}

TEST(ParseTableRows, HeaderOnlyIsAnError) {
  Provenance provenance;
  const std::string content = "time,junk,acc_x\n\n";
  const ReadError error = readErrorOf(
      [&] { parseTableRows(splitLines(content), 1, twoColumnHeader(), true, provenance); });
  EXPECT_EQ(error.reason(), "no data rows");
}

// --- orientation conversions --------------------------------------------------------------

TEST(Orientation, XsensEulerIsYawPitchRollAboutZYX) {
  const Eigen::Quaterniond q = quaternionFromXsensEuler(10.0, 20.0, 30.0);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(30.0 * kDegToRad, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(20.0 * kDegToRad, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(10.0 * kDegToRad, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(q.toRotationMatrix().isApprox(expected, 1e-12));
  // Yaw alone turns x towards y (counter-clockwise seen from above).
  const Eigen::Vector3d x = quaternionFromXsensEuler(0, 0, 90) * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(x.isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(Orientation, RotationMatrixToQuaternion) {
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Quaterniond q = quaternionFromRotationMatrix(expected.toRotationMatrix());
  EXPECT_NEAR(std::abs(q.dot(expected)), 1.0, 1e-12);
}

}  // namespace
}  // namespace puttkin::io
