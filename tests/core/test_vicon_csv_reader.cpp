#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/io/marker_readers.h"
#include "core/io/read_error.h"
#include "core/io/text.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

// Two markers; lines 1 to 5, so the first data row is line 6.
const std::string kHeader =
    "Trajectories\n"
    "100\n"
    ",,s:a,,,s:b,,\n"
    "Frame,Sub Frame,X,Y,Z,X,Y,Z\n"
    ",,mm,mm,mm,mm,mm,mm\n";

MarkerRecording read(const std::string& content) {
  return readViconCsv(content, "test.csv");
}

bool anyWarningContains(const MarkerRecording& recording, const std::string& text,
                        std::size_t line) {
  for (const ReadWarning& warning : recording.provenance.warnings) {
    if (warning.line == line && warning.message.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(ViconCsvReader, ReadsNamesRateFramesAndMetres) {
  const MarkerRecording markers = read(kHeader +
                                       "1,0,44.1628,-276.862,675.697,1,2,3\n"
                                       "2,0,44.5,-276.5,675.5,-1,-2,-3\n");
  EXPECT_EQ(markers.names, (std::vector<std::string>{"s:a", "s:b"}));
  EXPECT_EQ(markers.rate_hz, 100.0);
  EXPECT_EQ(markers.firstFrame, 1);
  ASSERT_EQ(markers.frameCount(), 2u);
  EXPECT_NEAR(markers.position(0, 0).x(), 0.0441628, 1e-12);
  EXPECT_NEAR(markers.position(0, 0).y(), -0.276862, 1e-12);
  EXPECT_NEAR(markers.position(0, 0).z(), 0.675697, 1e-12);
  EXPECT_NEAR(markers.position(1, 1).z(), -0.003, 1e-12);
  EXPECT_EQ(markers.sourceUnits, "mm");
  EXPECT_EQ(markers.provenance.format, "vicon-nexus-csv");
  EXPECT_EQ(markers.provenance.file, "test.csv");
  EXPECT_TRUE(markers.provenance.warnings.empty());
  EXPECT_EQ(markers.gapCount(), 0u);
}

TEST(ViconCsvReader, EmptyTripleIsAGap) {
  const MarkerRecording markers = read(kHeader +
                                       "1,0,1,2,3,4,5,6\n"
                                       "2,0,,,,4,5,6\n");
  EXPECT_TRUE(markers.isGap(1, 0));
  EXPECT_TRUE(markers.position(1, 0).array().isNaN().all());
  EXPECT_FALSE(markers.isGap(1, 1));
  EXPECT_EQ(markers.gapCount(), 1u);
  EXPECT_TRUE(markers.provenance.warnings.empty());
}

TEST(ViconCsvReader, PartialTripleIsAGapWithOneWarning) {
  const MarkerRecording markers = read(kHeader +
                                       "1,0,1,,3,4,5,6\n"
                                       "2,0,1,2,3,,,6\n");
  EXPECT_TRUE(markers.isGap(0, 0));
  EXPECT_TRUE(markers.position(0, 0).array().isNaN().all()) << "all three NaN, not one";
  EXPECT_TRUE(markers.isGap(1, 1));
  EXPECT_EQ(markers.gapCount(), 2u);
  ASSERT_EQ(markers.provenance.warnings.size(), 1u);
  EXPECT_TRUE(anyWarningContains(markers, "2 sample(s)", 6));
  EXPECT_TRUE(anyWarningContains(markers, "'s:a'", 6));
}

TEST(ViconCsvReader, FirstFrameIsTheFirstRowsFrameNumber) {
  const MarkerRecording markers = read(kHeader +
                                       "120,0,1,2,3,4,5,6\n"
                                       "121,0,1,2,3,4,5,6\n");
  EXPECT_EQ(markers.firstFrame, 120);
  EXPECT_EQ(markers.frameCount(), 2u);
}

TEST(ViconCsvReader, SkippedFramesAreFilledWithGapsAndWarned) {
  const MarkerRecording markers = read(kHeader +
                                       "1,0,1,2,3,4,5,6\n"
                                       "4,0,1,2,3,4,5,6\n");
  ASSERT_EQ(markers.frameCount(), 4u);
  for (std::size_t marker = 0; marker < 2; ++marker) {
    EXPECT_TRUE(markers.isGap(1, marker));
    EXPECT_TRUE(markers.isGap(2, marker));
    EXPECT_FALSE(markers.isGap(3, marker));
  }
  EXPECT_NEAR(markers.position(3, 1).z(), 0.006, 1e-12);
  EXPECT_TRUE(anyWarningContains(markers, "2 frame(s) missing before frame 4", 7));
}

TEST(ViconCsvReader, RowsPaddedWithCommasAsAfterASpreadsheet) {
  const MarkerRecording markers = read(
      "Trajectories,,,,,,,,,\n"
      "100,,,,,,,,,\n"
      ",,s:a,,,s:b,,,,\n"
      "Frame,Sub Frame,X,Y,Z,X,Y,Z,,\n"
      ",,mm,mm,mm,mm,mm,mm,,\n"
      "1,0,1,2,3,,,,,\n"
      "2,0,1,2,3,4,5,6,,\n"
      ",,,,,,,,,\n"
      "ignored,after,the,blank,line\n");
  EXPECT_EQ(markers.names.size(), 2u);
  EXPECT_EQ(markers.frameCount(), 2u);
  EXPECT_TRUE(markers.isGap(0, 1));
  EXPECT_EQ(markers.gapCount(), 1u);
}

TEST(ViconCsvReader, TrajectoriesAfterADevicesSectionAndBeforeAnother) {
  const std::string devices =
      "Devices\n"
      "2000\n"
      ",,Imported EMG,\n"
      "Frame,Sub Frame,EMG1\n"
      ",,V\n"
      "1,0,0.5\n"
      "1,1,0.25\n"
      "\n";
  const std::string modelOutputs =
      "\n"
      "Model Outputs\n"
      "100\n"
      ",,s:Angle,,\n"
      "Frame,Sub Frame,X,Y,Z\n"
      ",,deg,deg,deg\n"
      "1,0,10,20,30\n";
  const MarkerRecording markers =
      read(devices + kHeader + "7,0,1,2,3,4,5,6\n8,0,1,2,3,4,5,6\n" + modelOutputs);
  EXPECT_EQ(markers.names, (std::vector<std::string>{"s:a", "s:b"}));
  EXPECT_EQ(markers.frameCount(), 2u);
  EXPECT_EQ(markers.firstFrame, 7);
  EXPECT_EQ(markers.rate_hz, 100.0);
}

TEST(ViconCsvReader, ErrorLinesCountFromTheStartOfTheFile) {
  const std::string devices = "Devices\n2000\n\n";  // 3 lines before the section
  try {
    read(devices + kHeader + "1,0,abc,2,3,4,5,6\n");
    FAIL() << "expected ReadError";
  } catch (const ReadError& error) {
    EXPECT_EQ(error.line(), 9u);
  }
}

TEST(ViconCsvReader, SemicolonAndTabDelimiters) {
  for (const char delimiter : {';', '\t'}) {
    std::string content = kHeader + "1,0,1.5,2,3,4,5,6\n";
    for (char& c : content) {
      if (c == ',') c = delimiter;
    }
    const MarkerRecording markers = read(content);
    EXPECT_EQ(markers.names.size(), 2u) << "delimiter " << int{delimiter};
    EXPECT_NEAR(markers.position(0, 0).x(), 0.0015, 1e-12);
  }
}

TEST(ViconCsvReader, DecimalCommaInASemicolonFileIsExplained) {
  std::string content = kHeader;
  for (char& c : content) {
    if (c == ',') c = ';';
  }
  try {
    read(content + "1;0;1,5;2;3;4;5;6\n");
    FAIL() << "expected ReadError";
  } catch (const ReadError& error) {
    EXPECT_EQ(error.line(), 6u);
    EXPECT_NE(error.reason().find("'1,5' is not a number"), std::string::npos) << error.what();
    EXPECT_NE(error.reason().find("decimal separator"), std::string::npos) << error.what();
  }
}

TEST(ViconCsvReader, ByteOrderMarkAndCrlf) {
  std::string content;
  for (char c : kHeader + "1,0,1,2,3,4,5,6\n2,0,1,2,3,4,5,6\n") {
    if (c == '\n') content += '\r';
    content += c;
  }
  const MarkerRecording markers = read("\xEF\xBB\xBF" + content);
  EXPECT_EQ(markers.names, (std::vector<std::string>{"s:a", "s:b"}));
  EXPECT_EQ(markers.frameCount(), 2u);
  EXPECT_NEAR(markers.position(1, 1).z(), 0.006, 1e-12);
}

TEST(ViconCsvReader, MetresAndCentimetres) {
  const MarkerRecording inMetres =
      read("Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Y,Z\n,,m,m,m\n1,0,0.5,-1.25,2\n");
  EXPECT_EQ(inMetres.sourceUnits, "m");
  EXPECT_EQ(inMetres.position(0, 0), Eigen::Vector3d(0.5, -1.25, 2.0));

  const MarkerRecording inCentimetres =
      read("Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Y,Z\n,,cm,cm,cm\n1,0,50,-125,200\n");
  EXPECT_EQ(inCentimetres.sourceUnits, "cm");
  EXPECT_TRUE(inCentimetres.position(0, 0).isApprox(Eigen::Vector3d(0.5, -1.25, 2.0), 1e-15));
}

TEST(ViconCsvReader, DuplicateNamesGetASuffixAndAWarning) {
  const MarkerRecording markers = read(
      "Trajectories\n100\n,,s:a,,,s:a,,,s:a_2,,\n"
      "Frame,Sub Frame,X,Y,Z,X,Y,Z,X,Y,Z\n,,mm,mm,mm,mm,mm,mm,mm,mm,mm\n"
      "1,0,1,2,3,4,5,6,7,8,9\n");
  EXPECT_EQ(markers.names, (std::vector<std::string>{"s:a", "s:a_3", "s:a_2"}));
  EXPECT_TRUE(anyWarningContains(markers, "duplicate marker name 's:a' renamed 's:a_3'", 3));
}

TEST(ViconCsvReader, FractionalRateAndFramesFromZero) {
  const MarkerRecording markers = read(
      "Trajectories\n148.5\n,,s:a,,\nFrame,Sub Frame,X,Y,Z\n,,mm,mm,mm\n0,0,1,2,3\n1,0,1,2,3\n");
  EXPECT_EQ(markers.rate_hz, 148.5);
  EXPECT_EQ(markers.firstFrame, 0);
}

/// One malformed input: where the error must point and what its reason must say.
struct MalformedCase {
  const char* name;
  std::string content;
  std::size_t line;
  const char* reason;
};

std::string withRow(const std::string& row) {
  return kHeader + row + "\n";
}

std::vector<MalformedCase> malformedCases() {
  return {
      {"empty file", "", 0, "no 'Trajectories' section"},
      {"only blank lines", "\n,,,\n\n", 0, "no 'Trajectories' section"},
      {"devices only", "Devices\n2000\n,,EMG\nFrame,Sub Frame,1\n,,V\n1,0,0.5\n", 0,
       "no 'Trajectories' section (sections found: 'Devices')"},
      {"title only", "Trajectories\n", 2, "the rate line is missing"},
      {"title then blank line", "Trajectories\n\n100\n", 2, "the rate line is missing"},
      {"rate not a number", "Trajectories\nfast\n", 2, "'fast' is not a positive number"},
      {"rate zero", "Trajectories\n0\n", 2, "'0' is not a positive number"},
      {"rate negative", "Trajectories,,\n-100,,\n", 2, "'-100' is not a positive number"},
      {"rate infinite", "Trajectories\ninf\n", 2, "'inf' is not a positive number"},
      {"names row missing", "Trajectories\n100\n", 3, "the marker names row is missing"},
      {"header row missing", "Trajectories\n100\n,,s:a,,\n", 4, "header row is missing"},
      {"header row of another table", "Trajectories\n100\n,,s:a,,\nTime,X,Y,Z\n,,mm,mm,mm\n", 4,
       "expected the 'Frame,Sub Frame,X,Y,Z,...' header row, found 'Time,X,Y,Z'"},
      {"header axes out of order",
       "Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Z,Y\n,,mm,mm,mm\n1,0,1,2,3\n", 4,
       "column 4 of the header row is 'Z', expected 'Y'"},
      {"header incomplete triple", "Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Y,Z,X\n", 4,
       "4 coordinate columns"},
      {"header without markers", "Trajectories\n100\n,,s:a,,\nFrame,Sub Frame\n", 4,
       "0 coordinate columns"},
      {"more names than markers",
       "Trajectories\n100\n,,s:a,,,s:b,,\nFrame,Sub Frame,X,Y,Z\n,,mm,mm,mm\n", 3,
       "the names row names 2 marker(s), the header row below it has 1"},
      {"fewer names than markers",
       "Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Y,Z,X,Y,Z\n,,mm,mm,mm,mm,mm,mm\n", 3,
       "names 1 marker(s), the header row below it has 2"},
      {"name over a Y column", "Trajectories\n100\n,,,s:a,\nFrame,Sub Frame,X,Y,Z\n", 3,
       "marker name 's:a' in column 4 is not over an X column"},
      {"name missing in the middle", "Trajectories\n100\n,,,,,s:b,,\nFrame,Sub Frame,X,Y,Z,X,Y,Z\n",
       3, "no marker name over column 3"},
      {"units row missing, data instead",
       "Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Y,Z\n1,0,1,2,3\n", 5,
       "the units row (',,mm,mm,mm,...') is missing"},
      {"units row missing at end of file", "Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Y,Z\n", 5,
       "the units row is missing"},
      {"unknown unit", "Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Y,Z\n,,in,in,in\n", 5,
       "the unit 'in' in column 3 is not one of mm, cm, m"},
      {"unit missing", "Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Y,Z\n,,mm,mm\n", 5,
       "the unit '' in column 5"},
      {"mixed units", "Trajectories\n100\n,,s:a,,\nFrame,Sub Frame,X,Y,Z\n,,mm,m,mm\n", 5,
       "mixed units: 'mm' and 'm' in column 4"},
      {"header only, no frames", kHeader, 6, "no frames after the units row"},
      {"header then blank line", kHeader + "\n1,0,1,2,3,4,5,6\n", 6, "no frames"},
      {"non-numeric cell", withRow("1,0,abc,2,3,4,5,6"), 6, "'abc' is not a number (column 3)"},
      {"infinite cell", withRow("1,0,1,2,3,4,inf,6"), 6, "'inf' is not a number (column 7)"},
      {"overflowing cell", withRow("1,0,1,2,1e999,4,5,6"), 6, "'1e999' is not a number"},
      {"implausible coordinate", withRow("1,0,1,2,3,4,5,1e308"), 6,
       "implausible coordinate '1e308' in column 8"},
      {"just over 1 km", withRow("1,0,1,2,3,-1000000.5,5,6"), 6, "implausible coordinate"},
      {"implausible coordinate in a partial triple", withRow("1,0,,,1e7,4,5,6"), 6,
       "implausible coordinate '1e7' in column 5"},
      {"truncated row", withRow("1,0,1,2,3,4"), 6, "truncated row: 6 fields, 8 expected"},
      {"truncated last line", kHeader + "1,0,1,2,3,4,5,6\n2,0,1,2,3,4,", 7, "truncated row"},
      {"value after the last marker", withRow("1,0,1,2,3,4,5,6,7"), 6,
       "unexpected value '7' in column 9, after the last marker"},
      {"fractional frame number", withRow("1.5,0,1,2,3,4,5,6"), 6,
       "the frame number '1.5' is not an integer"},
      {"missing frame number", withRow(",0,1,2,3,4,5,6"), 6, "the frame number '' is not"},
      {"frame number too large", withRow("3000000000,0,1,2,3,4,5,6"), 6, "not an integer"},
      {"repeated frame", kHeader + "1,0,1,2,3,4,5,6\n1,0,1,2,3,4,5,6\n", 7,
       "frame 1 after frame 1: frame numbers must increase"},
      {"decreasing frame", kHeader + "5,0,1,2,3,4,5,6\n4,0,1,2,3,4,5,6\n", 7,
       "frame 4 after frame 5"},
      {"huge frame jump", kHeader + "1,0,1,2,3,4,5,6\n2000000000,0,1,2,3,4,5,6\n", 7,
       "too many missing frames"},
  };
}

TEST(ViconCsvReader, MalformedInputsGiveTheLineAndReason) {
  for (const MalformedCase& test : malformedCases()) {
    try {
      read(test.content);
      ADD_FAILURE() << test.name << ": no error";
    } catch (const ReadError& error) {
      EXPECT_EQ(error.line(), test.line) << test.name << ": " << error.what();
      EXPECT_NE(error.reason().find(test.reason), std::string::npos)
          << test.name << ": reason '" << error.reason() << "' lacks '" << test.reason << "'";
      EXPECT_EQ(error.file(), "test.csv") << test.name;
    }
  }
}

// A short in-process fuzz: mutations of a valid file must give a recording or a ReadError,
// never another exception (the libFuzzer target does the thorough job).
TEST(ViconCsvReader, MutatedInputsOnlyEverThrowReadError) {
  const std::string valid = kHeader + "1,0,1,2,3,,,\n2,0,1,2,3,4,5,6\n3,0,1,,3,4,5,6\n";
  const std::string alphabet = ",;\t\r\n0123456789.-+eE: \"abcmXYZ\xEF\xBB\xBF";
  std::mt19937 random(12345);
  auto pick = [&random](std::size_t size) {
    return std::uniform_int_distribution<std::size_t>(0, size - 1)(random);
  };
  for (int iteration = 0; iteration < 3000; ++iteration) {
    std::string content = valid;
    const int edits = 1 + static_cast<int>(pick(4));
    for (int e = 0; e < edits && !content.empty(); ++e) {
      const std::size_t at = pick(content.size());
      switch (pick(3)) {
        case 0: content[at] = alphabet[pick(alphabet.size())]; break;
        case 1: content.erase(at, 1 + pick(8)); break;
        default: content.insert(at, 1, alphabet[pick(alphabet.size())]); break;
      }
    }
    try {
      const MarkerRecording markers = read(content);
      ASSERT_EQ(static_cast<std::size_t>(markers.positions_m.cols()), 3 * markers.markerCount());
      ASSERT_GT(markers.frameCount(), 0u);
    } catch (const ReadError&) {
      // expected for most mutations
    }
  }
}

TEST(ViconCsvReaderRealFile, PyomecaMarkersCsv) {
  const auto path = test::externalData("pyomeca-vicon-nexus/markers.csv");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const MarkerRecording markers = readViconCsv(readFileBytes(path.string()), path.string());

  EXPECT_EQ(markers.frameCount(), 580u);
  EXPECT_EQ(markers.markerCount(), 51u);
  EXPECT_EQ(markers.rate_hz, 100.0);
  EXPECT_EQ(markers.firstFrame, 1);
  EXPECT_EQ(markers.gapCount(), 305u);
  EXPECT_EQ(markers.sourceUnits, "mm");
  EXPECT_TRUE(markers.provenance.warnings.empty());
  EXPECT_EQ(markers.names.front(), "boite:gauche_ext");
  EXPECT_EQ(markers.names.back(), "Daphnee:LATH");
  EXPECT_TRUE(markers.indexOf("Daphnee:ASISr").has_value());
  // Line 6: 1,0,44.1628,-276.862,675.697,...
  EXPECT_NEAR(markers.position(0, 0).x(), 0.0441628, 1e-12);
  EXPECT_NEAR(markers.position(0, 0).y(), -0.276862, 1e-12);
  EXPECT_NEAR(markers.position(0, 0).z(), 0.675697, 1e-12);

  // The box is rigid: a distance between two of its markers is constant to a fraction of a
  // millimetre, which only holds when every column landed on the right marker and axis.
  const std::size_t left = *markers.indexOf("boite:gauche_ext");
  const std::size_t right = *markers.indexOf("boite:droite_ext");
  double sum = 0.0, sumOfSquares = 0.0;
  int samples = 0;
  for (std::size_t frame = 0; frame < markers.frameCount(); ++frame) {
    if (markers.isGap(frame, left) || markers.isGap(frame, right)) continue;
    const double distance = (markers.position(frame, left) - markers.position(frame, right)).norm();
    sum += distance;
    sumOfSquares += distance * distance;
    ++samples;
  }
  ASSERT_GT(samples, 500);
  const double mean = sum / samples;
  EXPECT_LT(std::sqrt(std::max(0.0, sumOfSquares / samples - mean * mean)), 0.5e-3);
}

TEST(ViconCsvReaderRealFile, PyomecaAnalogsCsvHasNoTrajectories) {
  const auto path = test::externalData("pyomeca-vicon-nexus/analogs.csv");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  try {
    readViconCsv(readFileBytes(path.string()), path.string());
    FAIL() << "expected ReadError";
  } catch (const ReadError& error) {
    EXPECT_NE(error.reason().find("no 'Trajectories' section"), std::string::npos) << error.what();
    EXPECT_NE(error.reason().find("'Devices'"), std::string::npos) << error.what();
    EXPECT_EQ(error.file(), path.string());
  }
}

}  // namespace
}  // namespace puttkin::io
