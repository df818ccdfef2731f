// Tests of readC3d: real C3D.ORG / Vicon files when present, hand-built files for every
// processor type and storage, metadata fallbacks, and a table of malformed inputs.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/io/c3d_format.h"
#include "core/io/c3d_writer.h"
#include "core/io/marker_readers.h"
#include "core/io/read_error.h"
#include "core/io/text.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

using test::hasWarningContaining;

using c3d::Processor;

// ---------------------------------------------------------------------------------------
// A C3D file built byte by byte, independent of writeC3d, for any processor and storage.

/// Sample values exact in int16 with scale 0.5 and in every float format.
double sampleValue_mm(std::size_t frame, std::size_t point, std::size_t axis) {
  return 100.0 * static_cast<double>(point) + 10.0 * static_cast<double>(frame) +
         static_cast<double>(axis) + 0.5;
}

struct HandBuiltC3d {
  Processor processor = Processor::Intel;
  bool floatData = false;
  std::size_t points = 2;
  std::size_t frames = 3;  ///< frames written to the data section
  std::size_t analogWordsPerFrame = 0;
  int firstFrame = 1;
  std::optional<int> headerLastFrame;  ///< default firstFrame + frames - 1
  std::optional<int> pointFrames;      ///< POINT:FRAMES; default frames
  std::optional<int> headerDataStart;  ///< default: first block after the parameters
  std::optional<int> pointDataStart;   ///< POINT:DATA_START; default = header's
  float headerRate_hz = 100.0f;
  float pointRate_hz = 100.0f;
  std::string units = "mm";
  std::vector<std::string> labels = {"LEFT", "RIGHT"};
  std::size_t gapFrame = 1, gapPoint = 0;  ///< one occluded sample

  float scale() const { return floatData ? -0.5f : 0.5f; }

  std::string int16(int value) const {
    unsigned char bytes[2];
    c3d::putInt16(bytes, static_cast<std::int16_t>(value), processor);
    return std::string(reinterpret_cast<const char*>(bytes), 2);
  }
  std::string float32(float value) const {
    unsigned char bytes[4];
    c3d::putFloat(bytes, value, processor);
    return std::string(reinterpret_cast<const char*>(bytes), 4);
  }
  /// One record; `body` is everything after the next-offset word.
  std::string record(int group, const std::string& name, const std::string& body) const {
    return std::string{static_cast<char>(name.size()), static_cast<char>(group)} + name +
           int16(static_cast<int>(body.size() + 2)) + body;
  }
  std::string parameter(const std::string& name, int type, const std::string& dims,
                        const std::string& data) const {
    return record(1, name,
                  std::string{static_cast<char>(type), static_cast<char>(dims.size())} + dims +
                      data + std::string(1, '\0'));
  }

  std::string parameters(int dataStartBlock) const {
    std::size_t labelLength = 1;
    for (const std::string& label : labels) labelLength = std::max(labelLength, label.size());
    std::string labelText;
    for (const std::string& label : labels) {
      labelText += label + std::string(labelLength - label.size(), ' ');
    }
    std::string section = record(-1, "POINT", std::string(1, '\0'));
    section += parameter("USED", 2, "", int16(static_cast<int>(points)));
    section += parameter("SCALE", 4, "", float32(scale()));
    section += parameter("RATE", 4, "", float32(pointRate_hz));
    section += parameter("FRAMES", 2, "", int16(pointFrames.value_or(static_cast<int>(frames))));
    section += parameter("DATA_START", 2, "", int16(pointDataStart.value_or(dataStartBlock)));
    section += parameter("UNITS", -1, std::string(1, static_cast<char>(units.size())), units);
    if (!labels.empty()) {
      section += parameter(
          "LABELS", -1,
          std::string{static_cast<char>(labelLength), static_cast<char>(labels.size())}, labelText);
    }
    return section + std::string(2, '\0');  // empty name: end of section
  }

  /// Data always right after the parameters; the header word may say otherwise.
  std::string build() const {
    const std::string records = parameters(0);
    const std::size_t parameterBlocks = (4 + records.size() + 511) / 512;
    const int dataBlock = 2 + static_cast<int>(parameterBlocks);
    const int dataStart = headerDataStart.value_or(dataBlock);
    std::string file(512, '\0');
    file[0] = 2;
    file[1] = 0x50;
    const auto putWord = [&](std::size_t offset, int value) {
      file.replace(offset, 2, int16(value));
    };
    putWord(2, static_cast<int>(points));
    putWord(4, static_cast<int>(analogWordsPerFrame));
    putWord(6, firstFrame);
    putWord(8, headerLastFrame.value_or(firstFrame + static_cast<int>(frames) - 1));
    file.replace(12, 4, float32(scale()));
    putWord(16, dataStart);
    file.replace(20, 4, float32(headerRate_hz));

    std::string section =
        std::string{1, 0x50, static_cast<char>(parameterBlocks), static_cast<char>(processor)} +
        parameters(dataStart);
    section.resize(parameterBlocks * 512, '\0');
    file += section;
    for (std::size_t frame = 0; frame < frames; ++frame) {
      for (std::size_t point = 0; point < points; ++point) {
        const bool gap = frame == gapFrame && point == gapPoint;
        for (std::size_t axis = 0; axis < 4; ++axis) {
          const double value = axis == 3 ? (gap ? -1.0 : 1.0) : sampleValue_mm(frame, point, axis);
          file += floatData ? float32(static_cast<float>(value))
                            : int16(axis == 3 ? static_cast<int>(value)
                                              : static_cast<int>(std::lround(value / scale())));
        }
      }
      // Analog words, filled with something that would look like a point if misread.
      for (std::size_t word = 0; word < analogWordsPerFrame; ++word) {
        file += floatData ? float32(-7777.0f) : int16(-7777);
      }
    }
    return file;
  }
};

void expectHandBuiltContent(const MarkerRecording& recording, const HandBuiltC3d& built,
                            double metresPerUnit = 1e-3) {
  ASSERT_EQ(recording.frameCount(), built.frames);
  ASSERT_EQ(recording.markerCount(), built.points);
  for (std::size_t frame = 0; frame < built.frames; ++frame) {
    for (std::size_t point = 0; point < built.points; ++point) {
      if (frame == built.gapFrame && point == built.gapPoint) {
        EXPECT_TRUE(recording.isGap(frame, point));
        EXPECT_TRUE(recording.position(frame, point).array().isNaN().all());
        continue;
      }
      for (std::size_t axis = 0; axis < 3; ++axis) {
        EXPECT_DOUBLE_EQ(recording.position(frame, point)[static_cast<Eigen::Index>(axis)],
                         sampleValue_mm(frame, point, axis) * metresPerUnit)
            << "frame " << frame << " point " << point << " axis " << axis;
      }
    }
  }
}

TEST(C3dReader, EveryProcessorAndStorageDecodesTheSameHandBuiltData) {
  for (Processor processor : {Processor::Intel, Processor::Dec, Processor::Mips}) {
    for (bool floatData : {false, true}) {
      SCOPED_TRACE(testing::Message() << "processor " << static_cast<int>(processor)
                                      << (floatData ? " float" : " int16"));
      HandBuiltC3d built;
      built.processor = processor;
      built.floatData = floatData;
      built.analogWordsPerFrame = 6;  // skipped, but part of the frame stride
      const MarkerRecording recording = readC3d(built.build(), "hand.c3d");
      expectHandBuiltContent(recording, built);
      EXPECT_EQ(recording.names, (std::vector<std::string>{"LEFT", "RIGHT"}));
      EXPECT_DOUBLE_EQ(recording.rate_hz, 100.0);
      EXPECT_EQ(recording.firstFrame, 1);
      EXPECT_EQ(recording.sourceUnits, "mm");
      EXPECT_EQ(recording.provenance.format, "c3d");
      EXPECT_EQ(recording.provenance.file, "hand.c3d");
      EXPECT_TRUE(recording.provenance.warnings.empty());
    }
  }
}

TEST(C3dFormat, DecFloatIsSwappedIeeeDividedByFour) {
  // Header scale of the C3D.ORG DEC sample: 0.0833333.
  const unsigned char scale[] = {170, 62, 171, 170};
  EXPECT_NEAR(c3d::getFloat(scale, Processor::Dec), 1.0 / 12.0, 1e-7);
  const unsigned char zero[] = {0, 0, 0x12, 0x34};  // exponent 0, sign clear: zero
  EXPECT_EQ(c3d::getFloat(zero, Processor::Dec), 0.0f);
  const unsigned char reserved[] = {0, 0x80, 0, 0};  // exponent 0, sign set: reserved operand
  EXPECT_TRUE(std::isnan(c3d::getFloat(reserved, Processor::Dec)));
  const unsigned char largest[] = {0xFF, 0x7F, 0xFF, 0xFF};  // exponent 255 is a number in VAX
  EXPECT_NEAR(c3d::getFloat(largest, Processor::Dec), 1.7014118e38f, 1e32f);
  for (float value : {1.0f, -2.5f, 1234.5678f, 1e-30f}) {
    unsigned char bytes[4];
    c3d::putFloat(bytes, value, Processor::Dec);
    EXPECT_EQ(c3d::getFloat(bytes, Processor::Dec), value);
  }
  const unsigned char big[] = {0x3F, 0x80, 0, 0};
  EXPECT_EQ(c3d::getFloat(big, Processor::Mips), 1.0f);
  EXPECT_EQ(c3d::getInt16(big, Processor::Mips), 0x3F80);
  EXPECT_EQ(c3d::getInt16(big + 1, Processor::Intel), 0x80);
  const unsigned char minusTwo[] = {0xFE, 0xFF};
  EXPECT_EQ(c3d::getInt16(minusTwo, Processor::Intel), -2);
}

TEST(C3dReader, FirstFrameComesFromTheHeader) {
  HandBuiltC3d built;
  built.firstFrame = 250;
  EXPECT_EQ(readC3d(built.build(), "x.c3d").firstFrame, 250);
}

TEST(C3dReader, UnitsAreConvertedToMetres) {
  for (const auto& [units, metresPerUnit] :
       std::vector<std::pair<std::string, double>>{{"m", 1.0}, {"cm", 0.01}, {"MM", 1e-3}}) {
    HandBuiltC3d built;
    built.units = units;
    const MarkerRecording recording = readC3d(built.build(), "x.c3d");
    expectHandBuiltContent(recording, built, metresPerUnit);
  }
  HandBuiltC3d unknown;
  unknown.units = "furlong";
  const MarkerRecording recording = readC3d(unknown.build(), "x.c3d");
  expectHandBuiltContent(recording, unknown, 1e-3);
  EXPECT_TRUE(hasWarningContaining(recording, "POINT:UNITS 'furlong' not recognised"));
}

TEST(C3dReader, MissingLabelsAreGeneratedWithAWarning) {
  HandBuiltC3d built;
  built.points = 3;
  built.labels = {"ONLY"};
  const MarkerRecording recording = readC3d(built.build(), "x.c3d");
  EXPECT_EQ(recording.names, (std::vector<std::string>{"ONLY", "Point2", "Point3"}));
  EXPECT_TRUE(hasWarningContaining(recording, "2 of 3 points have no label"));

  built.labels = {};
  EXPECT_EQ(readC3d(built.build(), "x.c3d").names[0], "Point1");
}

TEST(C3dReader, DuplicateLabelsAreKeptWithAWarning) {
  HandBuiltC3d built;
  built.labels = {"SAME", "SAME"};
  const MarkerRecording recording = readC3d(built.build(), "x.c3d");
  EXPECT_EQ(recording.names, (std::vector<std::string>{"SAME", "SAME"}));
  EXPECT_TRUE(hasWarningContaining(recording, "label 'SAME' is used by more than one point"));
}

TEST(C3dReader, FramesParameterDisagreeingWithTheHeaderWarnsAndTrustsTheHeader) {
  HandBuiltC3d built;
  built.pointFrames = 4;
  const MarkerRecording recording = readC3d(built.build(), "x.c3d");
  expectHandBuiltContent(recording, built);
  EXPECT_TRUE(hasWarningContaining(recording, "POINT:FRAMES says 4"));
}

TEST(C3dReader, EmptyHeaderFrameRangeFallsBackOnFramesParameter) {
  HandBuiltC3d built;
  built.firstFrame = 1;
  built.headerLastFrame = 0;
  const MarkerRecording recording = readC3d(built.build(), "x.c3d");
  expectHandBuiltContent(recording, built);
  EXPECT_TRUE(hasWarningContaining(recording, "header says 0 frames"));
}

TEST(C3dReader, DataStartParameterZeroWarnsAndUsesTheHeader) {
  HandBuiltC3d built;
  built.pointDataStart = 0;
  const MarkerRecording recording = readC3d(built.build(), "x.c3d");
  expectHandBuiltContent(recording, built);
  EXPECT_TRUE(hasWarningContaining(recording, "POINT:DATA_START 0"));
}

TEST(C3dReader, UnusableHeaderDataStartFallsBackOnTheParameter) {
  HandBuiltC3d built;
  const std::string good = built.build();
  const int dataStart =
      c3d::getUint16(reinterpret_cast<const unsigned char*>(good.data()) + 16, Processor::Intel);
  built.headerDataStart = 0;
  built.pointDataStart = dataStart;
  const MarkerRecording recording = readC3d(built.build(), "x.c3d");
  expectHandBuiltContent(recording, built);
  EXPECT_TRUE(hasWarningContaining(recording, "using block " + std::to_string(dataStart)));
}

TEST(C3dReader, ShortDataSectionGivesTheCompleteFramesWithAWarning) {
  HandBuiltC3d built;
  built.frames = 3;
  std::string bytes = built.build();
  bytes.resize(bytes.size() - 5);  // ends inside frame 3
  const MarkerRecording recording = readC3d(bytes, "x.c3d");
  EXPECT_EQ(recording.frameCount(), 2u);
  EXPECT_TRUE(hasWarningContaining(recording, "holds only 2 complete frames"));
}

TEST(C3dReader, ZeroParameterRateFallsBackOnTheHeaderRate) {
  HandBuiltC3d built;
  built.pointRate_hz = 0.0f;
  built.headerRate_hz = 240.0f;
  const MarkerRecording recording = readC3d(built.build(), "x.c3d");
  EXPECT_DOUBLE_EQ(recording.rate_hz, 240.0);
  EXPECT_TRUE(hasWarningContaining(recording, "POINT:RATE is 0 Hz"));
}

TEST(C3dReader, ReadsWhatTheWriterWrites) {
  MarkerRecording markers;
  markers.names = {"club:toe", "club:heel"};
  markers.rate_hz = 200.0;
  markers.positions_m.setConstant(4, 6, 0.25);
  markers.positions_m(2, 3) = std::numeric_limits<double>::quiet_NaN();
  const MarkerRecording read = readC3d(writeC3d(markers), "w.c3d");
  EXPECT_EQ(read.names, markers.names);
  EXPECT_EQ(read.gapCount(), 1u);
  EXPECT_TRUE(read.isGap(2, 1));
  EXPECT_NEAR(read.positions_m(0, 0), 0.25, 1e-7);
}

// ---------------------------------------------------------------------------------------
// Malformed inputs: a ReadError with a reason, naming the file and a byte offset.

struct MalformedCase {
  const char* name;
  std::function<std::string()> bytes;
  const char* reasonContains;
};

std::string validFile() {
  return HandBuiltC3d{}.build();
}

std::string withWord(std::string bytes, std::size_t offset, int value) {
  unsigned char word[2];
  c3d::putInt16(word, static_cast<std::int16_t>(value), Processor::Intel);
  bytes[offset] = static_cast<char>(word[0]);
  bytes[offset + 1] = static_cast<char>(word[1]);
  return bytes;
}

const std::vector<MalformedCase>& malformedCases() {
  static const std::vector<MalformedCase> cases = {
      {"empty", [] { return std::string(); }, "empty file"},
      {"shorter than a block", [] { return validFile().substr(0, 100); },
       "shorter than the 512-byte C3D header"},
      {"wrong key byte",
       [] {
         std::string bytes = validFile();
         bytes[1] = 0x12;
         return bytes;
       },
       "not a C3D file: byte 1 is 0x12, expected 0x50"},
      {"parameter pointer past the end",
       [] {
         std::string bytes = validFile();
         bytes[0] = static_cast<char>(200);
         return bytes;
       },
       "C3D parameter block points past end of file"},
      {"parameter pointer zero",
       [] {
         std::string bytes = validFile();
         bytes[0] = 0;
         return bytes;
       },
       "parameter block pointer is 0"},
      {"unknown processor",
       [] {
         std::string bytes = validFile();
         bytes[512 + 3] = 83;
         return bytes;
       },
       "unknown C3D processor type 83"},
      {"truncated mid-parameter", [] { return validFile().substr(0, 512 + 40); },
       "parameter section is truncated"},
      {"truncated mid-data block",
       [] {
         HandBuiltC3d built;
         built.frames = 1;
         const std::string bytes = built.build();
         return bytes.substr(0, bytes.size() - 3);
       },
       "header claims 1 frames x 2 points (a 16-byte data section) but the file holds"},
      {"header claims a 1-GB data section",
       [] {
         // 65535 frames x 1024 points x 16 bytes; POINT:USED disagrees (a warning only).
         HandBuiltC3d built;
         built.floatData = true;
         built.headerLastFrame = 65535;
         return withWord(built.build(), 2, 1024);
       },
       "header claims 65535 frames x 1024 points (a 1-GB data section) but the file holds"},
      {"parameter chain loops",
       [] {
         // The first record (group POINT) points back to itself: -(2 + 5) from its link.
         return withWord(validFile(), 512 + 4 + 2 + 5, -7);
       },
       "parameter chain loops"},
      {"huge parameter dimensions",
       [] {
         HandBuiltC3d built;
         built.labels = {std::string(200, 'L'), std::string(200, 'R')};
         std::string bytes = built.build();
         const std::size_t labels = bytes.find("LABELS");
         bytes[labels + 6 + 2 + 1] = 7;  // 7 dimensions of the bytes that follow
         return bytes;
       },
       "data of parameter LABELS at byte"},
      {"zero rate",
       [] {
         HandBuiltC3d built;
         built.headerRate_hz = 0.0f;
         built.pointRate_hz = 0.0f;
         return built.build();
       },
       "frame rate is 0 Hz"},
      {"NaN rate",
       [] {
         HandBuiltC3d built;
         built.headerRate_hz = std::nanf("");
         built.pointRate_hz = -5.0f;
         return built.build();
       },
       "zero, negative or not a number"},
      {"no points", [] { return withWord(validFile(), 2, 0); }, "holds no 3D points"},
      {"data start inside the header",
       [] {
         HandBuiltC3d built;
         built.headerDataStart = 1;
         built.pointDataStart = 1;
         return built.build();
       },
       "data start block 1 is not after the parameter block"},
      {"random junk",
       [] {
         std::mt19937 random(12345);
         std::string bytes(4096, '\0');
         for (char& c : bytes) c = static_cast<char>(random() & 0xFF);
         bytes[1] = 0x7F;
         return bytes;
       },
       "not a C3D file: byte 1 is 0x7F"},
  };
  return cases;
}

TEST(C3dMalformed, EveryCaseIsAReadErrorWithAReason) {
  for (const MalformedCase& malformed : malformedCases()) {
    SCOPED_TRACE(malformed.name);
    const std::string bytes = malformed.bytes();
    try {
      readC3d(bytes, "bad.c3d");
      ADD_FAILURE() << "no ReadError";
    } catch (const ReadError& error) {
      EXPECT_NE(error.reason().find(malformed.reasonContains), std::string::npos)
          << "reason: " << error.reason();
      EXPECT_EQ(error.file(), "bad.c3d");
      EXPECT_NE(error.byteOffset(), ReadError::kNoOffset);
    }
  }
}

/// A cheap in-test fuzzer: random byte changes to valid files of every flavour read or
/// throw ReadError, never anything else (run it under ASan/UBSan for the full value).
TEST(C3dMalformed, RandomlyCorruptedFilesNeverThrowAnythingButReadError) {
  std::mt19937 random(2024);
  std::vector<std::string> seeds;
  for (Processor processor : {Processor::Intel, Processor::Dec, Processor::Mips}) {
    for (bool floatData : {false, true}) {
      HandBuiltC3d built;
      built.processor = processor;
      built.floatData = floatData;
      built.analogWordsPerFrame = 2;
      seeds.push_back(built.build());
    }
  }
  std::size_t readOk = 0;
  std::size_t rejected = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    std::string bytes = seeds[static_cast<std::size_t>(trial) % seeds.size()];
    const int changes = 1 + static_cast<int>(random() % 8);
    for (int i = 0; i < changes; ++i) {
      // Mostly the header and parameter section, where the structure is.
      const std::size_t span =
          (random() % 4 == 0) ? bytes.size() : std::min<std::size_t>(bytes.size(), 700);
      bytes[random() % span] = static_cast<char>(random() & 0xFF);
    }
    if (random() % 5 == 0) bytes.resize(random() % bytes.size());
    try {
      const MarkerRecording recording = readC3d(bytes, "fuzz.c3d");
      EXPECT_EQ(static_cast<std::size_t>(recording.positions_m.cols()),
                3 * recording.markerCount());
      ++readOk;
    } catch (const ReadError&) {
      ++rejected;
    }
  }
  EXPECT_GT(readOk, 0u);
  EXPECT_GT(rejected, 0u);
}

// ---------------------------------------------------------------------------------------
// Real files (skipped when ../shared/data/external is absent).

MarkerRecording readExternal(const std::filesystem::path& path) {
  return readC3d(readFileBytes(path.string()), path.string());
}

/// Same names, rate, gap mask and coordinates within `tolerance_m`.
void expectSameMarkers(const MarkerRecording& actual, const MarkerRecording& expected,
                       double tolerance_m) {
  ASSERT_EQ(actual.names, expected.names);
  ASSERT_EQ(actual.frameCount(), expected.frameCount());
  EXPECT_DOUBLE_EQ(actual.rate_hz, expected.rate_hz);
  double worst_m = 0.0;
  std::size_t maskDifferences = 0;
  for (std::size_t frame = 0; frame < expected.frameCount(); ++frame) {
    for (std::size_t marker = 0; marker < expected.markerCount(); ++marker) {
      if (actual.isGap(frame, marker) != expected.isGap(frame, marker)) ++maskDifferences;
      if (actual.isGap(frame, marker) || expected.isGap(frame, marker)) continue;
      worst_m =
          std::max(worst_m, (actual.position(frame, marker) - expected.position(frame, marker))
                                .cwiseAbs()
                                .maxCoeff());
    }
  }
  EXPECT_EQ(maskDifferences, 0u);
  EXPECT_LE(worst_m, tolerance_m);
}

TEST(C3dReaderExternal, Sample01ReferenceFile) {
  const auto path = test::externalData("btkdata-c3d-org/sample01/Eb015pi.c3d");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const MarkerRecording recording = readExternal(path);
  EXPECT_EQ(recording.markerCount(), 26u);
  EXPECT_EQ(recording.frameCount(), 450u);
  EXPECT_DOUBLE_EQ(recording.rate_hz, 50.0);
  EXPECT_EQ(recording.firstFrame, 1);
  EXPECT_EQ(recording.sourceUnits, "mm");
  EXPECT_EQ(recording.gapCount(), 226u);
  EXPECT_EQ(recording.names[0], "RFT1");
  const Eigen::Vector3d rft1_mm = 1000.0 * recording.position(0, 0);
  EXPECT_NEAR(rft1_mm.x(), 248.583, 1e-3);
  EXPECT_NEAR(rft1_mm.y(), 226.833, 1e-3);
  EXPECT_NEAR(rft1_mm.z(), 37.417, 1e-3);
  EXPECT_TRUE(recording.provenance.warnings.empty());
}

TEST(C3dReaderExternal, AllSample01AndSample08VariantsDecodeTheSame) {
  const auto referencePath = test::externalData("btkdata-c3d-org/sample01/Eb015pi.c3d");
  PUTTKIN_REQUIRE_EXTERNAL(referencePath);
  const MarkerRecording reference = readExternal(referencePath);
  for (const char* variant :
       {"sample01/Eb015pr.c3d", "sample01/Eb015si.c3d", "sample01/Eb015sr.c3d",
        "sample01/Eb015vi.c3d", "sample01/Eb015vr.c3d", "sample08/TESTAPI.c3d",
        "sample08/TESTBPI.c3d", "sample08/TESTCPI.c3d", "sample08/TESTDPI.c3d"}) {
    SCOPED_TRACE(variant);
    const auto path = test::externalData(std::string("btkdata-c3d-org/") + variant);
    PUTTKIN_REQUIRE_EXTERNAL(path);
    const MarkerRecording recording = readExternal(path);
    EXPECT_EQ(recording.gapCount(), 226u);
    expectSameMarkers(recording, reference, 1e-7);  // 0.0001 mm
  }
}

TEST(C3dReaderExternal, GolfSwingWithBrokenParametersTrustsHeaderAndFileSize) {
  const auto path = test::externalData("btkdata-c3d-org/sample13/golfswing.c3d");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const MarkerRecording recording = readExternal(path);
  EXPECT_EQ(recording.frameCount(), 514u);
  EXPECT_EQ(recording.markerCount(), 29u);
  EXPECT_NEAR(recording.rate_hz, 107.527, 1e-3);
  EXPECT_EQ(recording.names.front(), "Channel103");
  EXPECT_EQ(recording.names.back(), "Channel831");
  EXPECT_EQ(recording.gapCount(), 0u);
  EXPECT_TRUE(hasWarningContaining(recording, "POINT:FRAMES says 515"));
  EXPECT_TRUE(hasWarningContaining(recording, "POINT:DATA_START 0"));
}

TEST(C3dReaderExternal, ViconNexusMarkersAndAnalogs) {
  const auto path = test::externalData("pyomeca-vicon-nexus/markers_analogs.c3d");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const MarkerRecording recording = readExternal(path);
  EXPECT_EQ(recording.markerCount(), 51u);
  EXPECT_EQ(recording.frameCount(), 580u);
  EXPECT_DOUBLE_EQ(recording.rate_hz, 100.0);
  EXPECT_EQ(recording.gapCount(), 305u);
  EXPECT_EQ(recording.names[0], "boite:gauche_ext");
  EXPECT_TRUE(recording.indexOf("Daphnee:ASISr").has_value());
  EXPECT_TRUE(recording.provenance.warnings.empty());
}

TEST(C3dReaderExternal, OpenSimWalkingTrial) {
  const auto path = test::externalData("opensim-core/c3d/walking2.c3d");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const MarkerRecording recording = readExternal(path);
  EXPECT_EQ(recording.markerCount(), 44u);
  EXPECT_EQ(recording.frameCount(), 1249u);
  EXPECT_DOUBLE_EQ(recording.rate_hz, 250.0);
  EXPECT_EQ(recording.gapCount(), 27567u);
}

}  // namespace
}  // namespace puttkin::io
