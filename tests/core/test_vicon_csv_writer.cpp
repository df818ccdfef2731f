#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/marker_readers.h"
#include "core/io/marker_writers.h"
#include "core/io/text.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MarkerRecording twoMarkersTwoFrames() {
  MarkerRecording markers;
  markers.names = {"s:a", "s:b"};
  markers.rate_hz = 100.0;
  markers.firstFrame = 10;
  markers.positions_m.resize(2, 6);
  markers.positions_m << 0.0441628, -0.276862, 0.675697, 0.001, -0.002, 0.5,  //
      kNaN, kNaN, kNaN, 1.25, 0.0, -0.0000015;
  return markers;
}

/// The two recordings are the same up to `tolerance_m` (gaps at the same places).
void expectSameRecording(const MarkerRecording& expected, const MarkerRecording& actual,
                         double tolerance_m) {
  EXPECT_EQ(actual.names, expected.names);
  EXPECT_EQ(actual.rate_hz, expected.rate_hz);
  EXPECT_EQ(actual.firstFrame, expected.firstFrame);
  ASSERT_EQ(actual.frameCount(), expected.frameCount());
  ASSERT_EQ(actual.positions_m.cols(), expected.positions_m.cols());
  for (Eigen::Index row = 0; row < expected.positions_m.rows(); ++row) {
    for (Eigen::Index column = 0; column < expected.positions_m.cols(); ++column) {
      const double want = expected.positions_m(row, column);
      const double got = actual.positions_m(row, column);
      ASSERT_EQ(std::isnan(got), std::isnan(want)) << "frame " << row << " column " << column;
      if (!std::isnan(want)) {
        ASSERT_NEAR(got, want, tolerance_m) << "frame " << row << " column " << column;
      }
    }
  }
}

TEST(ViconCsvWriter, WritesTheNexusLayout) {
  EXPECT_EQ(writeViconCsv(twoMarkersTwoFrames()),
            "Trajectories\n"
            "100\n"
            ",,s:a,,,s:b,,\n"
            "Frame,Sub Frame,X,Y,Z,X,Y,Z\n"
            ",,mm,mm,mm,mm,mm,mm\n"
            "10,0,44.1628,-276.862,675.697,1,-2,500\n"
            "11,0,,,,1250,0,-0.0015\n");
}

TEST(ViconCsvWriter, SampleWithAnyNaNIsWrittenAsAGap) {
  MarkerRecording markers = twoMarkersTwoFrames();
  markers.positions_m(0, 4) = kNaN;
  const std::string text = writeViconCsv(markers);
  EXPECT_NE(text.find("\n10,0,44.1628,-276.862,675.697,,,\n"), std::string::npos) << text;
}

TEST(ViconCsvWriter, RoundTripThroughTheReader) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::bernoulli_distribution occluded(0.1);
  MarkerRecording markers;
  markers.names = {"club:heel", "club:toe", "club:shaft_top", "Putter 2:grip end"};
  markers.rate_hz = 148.5;
  markers.firstFrame = -3;
  markers.positions_m.resize(200, 12);
  for (Eigen::Index frame = 0; frame < 200; ++frame) {
    for (Eigen::Index marker = 0; marker < 4; ++marker) {
      const bool gap = occluded(random);
      for (Eigen::Index axis = 0; axis < 3; ++axis) {
        markers.positions_m(frame, 3 * marker + axis) = gap ? kNaN : coordinate(random);
      }
    }
  }
  const MarkerRecording back = readViconCsv(writeViconCsv(markers), "round-trip");
  expectSameRecording(markers, back, 1e-9);
  EXPECT_EQ(back.gapCount(), markers.gapCount());
  EXPECT_GT(back.gapCount(), 0u);
  EXPECT_TRUE(back.provenance.warnings.empty());
}

TEST(ViconCsvWriter, RoundTripOfTheRealFile) {
  const auto path = test::externalData("pyomeca-vicon-nexus/markers.csv");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const MarkerRecording original = readViconCsv(readFileBytes(path.string()), path.string());
  const MarkerRecording back = readViconCsv(writeViconCsv(original), "round-trip");
  expectSameRecording(original, back, 1e-9);
  EXPECT_EQ(back.gapCount(), 305u);
}

TEST(ViconCsvWriter, RecordingsThatCannotBeWrittenAreWriteErrors) {
  auto expectRefused = [](MarkerRecording markers, const char* why) {
    EXPECT_THROW(writeViconCsv(markers), WriteError) << why;
  };
  MarkerRecording markers = twoMarkersTwoFrames();
  markers.rate_hz = 0.0;
  expectRefused(markers, "zero rate");
  markers.rate_hz = kNaN;
  expectRefused(markers, "NaN rate");

  markers = twoMarkersTwoFrames();
  markers.names.push_back("s:c");
  expectRefused(markers, "3 names for 6 columns");

  for (const char* name : {"", "a,b", "two\nlines", " padded", "\"quoted\""}) {
    markers = twoMarkersTwoFrames();
    markers.names[1] = name;
    expectRefused(markers, name);
  }

  markers = twoMarkersTwoFrames();
  markers.positions_m(1, 3) = std::numeric_limits<double>::infinity();
  expectRefused(markers, "infinite coordinate");
}

}  // namespace
}  // namespace puttkin::io
