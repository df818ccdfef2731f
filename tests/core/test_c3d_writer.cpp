// Tests of writeC3d: the bytes it lays down and the round trip through readC3d.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/io/c3d_format.h"
#include "core/io/c3d_writer.h"
#include "core/io/marker_readers.h"
#include "core/io/text.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

using c3d::Processor;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// 3 markers x 5 frames with two gaps, in metres.
MarkerRecording sampleMarkers() {
  MarkerRecording markers;
  markers.names = {"putter:toe", "putter:heel", "ball"};
  markers.rate_hz = 240.0;
  markers.firstFrame = 7;
  markers.positions_m.resize(5, 9);
  for (Eigen::Index frame = 0; frame < 5; ++frame) {
    for (Eigen::Index column = 0; column < 9; ++column) {
      markers.positions_m(frame, column) =
          0.001 * static_cast<double>(frame) - 0.37 * static_cast<double>(column) + 1.234567;
    }
  }
  markers.positions_m.block(1, 3, 1, 3).setConstant(kNaN);  // frame 1, heel
  markers.positions_m(3, 7) = kNaN;                         // one coordinate: a gap too
  return markers;
}

const unsigned char* bytesAt(const std::string& file, std::size_t offset) {
  return reinterpret_cast<const unsigned char*>(file.data()) + offset;
}

TEST(C3dWriter, RoundTripKeepsNamesRateFirstFrameGapsAndPositions) {
  const MarkerRecording written = sampleMarkers();
  const MarkerRecording read = readC3d(writeC3d(written), "round.c3d");
  EXPECT_EQ(read.names, written.names);
  EXPECT_DOUBLE_EQ(read.rate_hz, 240.0);
  EXPECT_EQ(read.firstFrame, 7);
  EXPECT_EQ(read.sourceUnits, "mm");
  ASSERT_EQ(read.frameCount(), 5u);
  EXPECT_EQ(read.gapCount(), 2u);
  EXPECT_TRUE(read.isGap(1, 1));
  EXPECT_TRUE(read.isGap(3, 2));
  for (std::size_t frame = 0; frame < 5; ++frame) {
    for (std::size_t marker = 0; marker < 3; ++marker) {
      if (read.isGap(frame, marker)) continue;
      // float mm: 24-bit significand, so a few 1e-7 m at metre-sized coordinates.
      EXPECT_LE(
          (read.position(frame, marker) - written.position(frame, marker)).cwiseAbs().maxCoeff(),
          1e-6);
    }
  }
  EXPECT_TRUE(read.provenance.warnings.empty());
}

TEST(C3dWriter, HeaderAndParameterSectionAreConsistent) {
  const MarkerRecording markers = sampleMarkers();
  const std::string file = writeC3d(markers);
  ASSERT_GE(file.size(), 3 * c3d::kBlockBytes);
  EXPECT_EQ(file.size() % c3d::kBlockBytes, 0u);
  EXPECT_EQ(static_cast<unsigned char>(file[0]), 2);                    // parameters in block 2
  EXPECT_EQ(static_cast<unsigned char>(file[1]), 0x50);                 // key
  EXPECT_EQ(static_cast<unsigned char>(file[512 + 3]), 84);             // Intel
  EXPECT_EQ(c3d::getUint16(bytesAt(file, 2), Processor::Intel), 3);     // points
  EXPECT_EQ(c3d::getUint16(bytesAt(file, 4), Processor::Intel), 0);     // analog words
  EXPECT_EQ(c3d::getUint16(bytesAt(file, 6), Processor::Intel), 7);     // first frame
  EXPECT_EQ(c3d::getUint16(bytesAt(file, 8), Processor::Intel), 11);    // last frame
  EXPECT_LT(c3d::getFloat(bytesAt(file, 12), Processor::Intel), 0.0f);  // float storage
  EXPECT_EQ(c3d::getFloat(bytesAt(file, 20), Processor::Intel), 240.0f);
  const std::size_t dataStart = c3d::getUint16(bytesAt(file, 16), Processor::Intel);
  const std::size_t parameterBlocks = static_cast<unsigned char>(file[512 + 2]);
  EXPECT_EQ(dataStart, 2 + parameterBlocks);
  const std::size_t dataBytes = 5 * 3 * 16;
  EXPECT_EQ(file.size(), (dataStart - 1) * 512 + (dataBytes + 511) / 512 * 512);
  for (const char* name :
       {"POINT", "USED", "SCALE", "RATE", "FRAMES", "DATA_START", "UNITS", "LABELS", "ANALOG"}) {
    EXPECT_NE(file.find(name, 512), std::string::npos) << name;
  }
}

TEST(C3dWriter, DataIsMillimetreFloatsAndGapsAreResidualMinusOneAtZero) {
  MarkerRecording markers;
  markers.names = {"a"};
  markers.rate_hz = 100.0;
  markers.positions_m.resize(2, 3);
  markers.positions_m.row(0) << 1.0, -0.5, 0.25;
  markers.positions_m.row(1) << kNaN, kNaN, kNaN;
  const std::string file = writeC3d(markers);
  const std::size_t data = (c3d::getUint16(bytesAt(file, 16), Processor::Intel) - 1) * 512;
  const auto value = [&](std::size_t word) {
    return c3d::getFloat(bytesAt(file, data + 4 * word), Processor::Intel);
  };
  EXPECT_EQ(value(0), 1000.0f);
  EXPECT_EQ(value(1), -500.0f);
  EXPECT_EQ(value(2), 250.0f);
  EXPECT_GE(value(3), 0.0f);
  EXPECT_EQ(value(4), 0.0f);
  EXPECT_EQ(value(5), 0.0f);
  EXPECT_EQ(value(6), 0.0f);
  EXPECT_EQ(value(7), -1.0f);
}

TEST(C3dWriter, ManyMarkersContinueLabelsInLabels2) {
  MarkerRecording markers;
  markers.rate_hz = 50.0;
  for (int i = 0; i < 300; ++i) markers.names.push_back("m" + std::to_string(i));
  markers.positions_m.setConstant(2, 900, 0.5);
  const std::string file = writeC3d(markers);
  EXPECT_NE(file.find("LABELS2"), std::string::npos);
  const MarkerRecording read = readC3d(file, "many.c3d");
  EXPECT_EQ(read.names, markers.names);
  EXPECT_TRUE(read.provenance.warnings.empty());
}

TEST(C3dWriter, EmptyRecordingRoundTripsAsZeroFrames) {
  MarkerRecording markers;
  markers.names = {"a", "b"};
  markers.rate_hz = 100.0;
  markers.positions_m.resize(0, 6);
  const MarkerRecording read = readC3d(writeC3d(markers), "empty.c3d");
  EXPECT_EQ(read.frameCount(), 0u);
  EXPECT_EQ(read.names, markers.names);
}

TEST(C3dWriter, RefusesWhatC3dCannotHold) {
  MarkerRecording markers = sampleMarkers();
  markers.rate_hz = 0.0;
  EXPECT_THROW(writeC3d(markers), std::runtime_error);
  markers = sampleMarkers();
  markers.names[0] = std::string(256, 'x');
  EXPECT_THROW(writeC3d(markers), std::runtime_error);
  markers = sampleMarkers();
  markers.names.pop_back();  // 2 names for 9 columns
  EXPECT_THROW(writeC3d(markers), std::runtime_error);
  markers = sampleMarkers();
  markers.firstFrame = 65534;  // 5 frames would end at 65538
  EXPECT_THROW(writeC3d(markers), std::runtime_error);
}

TEST(C3dWriter, RoundTripOfARealFile) {
  const auto path = test::externalData("btkdata-c3d-org/sample01/Eb015pi.c3d");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const MarkerRecording original = readC3d(readFileBytes(path.string()), path.string());
  const MarkerRecording copy = readC3d(writeC3d(original), "copy.c3d");
  ASSERT_EQ(copy.names, original.names);
  ASSERT_EQ(copy.frameCount(), original.frameCount());
  EXPECT_DOUBLE_EQ(copy.rate_hz, original.rate_hz);
  EXPECT_EQ(copy.gapCount(), original.gapCount());
  for (std::size_t frame = 0; frame < original.frameCount(); ++frame) {
    for (std::size_t marker = 0; marker < original.markerCount(); ++marker) {
      ASSERT_EQ(copy.isGap(frame, marker), original.isGap(frame, marker));
      if (original.isGap(frame, marker)) continue;
      EXPECT_LE(
          (copy.position(frame, marker) - original.position(frame, marker)).cwiseAbs().maxCoeff(),
          2e-7);  // half a float ulp of mm at 2.7 m (int16 range x scale) is 1.2e-7 m
    }
  }
}

}  // namespace
}  // namespace puttkin::io
