// The malformed-input table (docs/FILE_FORMATS.md, "Robustness"), through the same entry point the
// CLI and the workstation use (format detection, then the reader). Each case must end in a
// ReadError naming the file, the line (text) or byte offset (C3D), and a plain reason, or,
// for the benign variants (BOM, CRLF), in the same numbers as the clean file.

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "core/io/c3d_writer.h"
#include "core/io/file_format.h"
#include "core/io/marker_writers.h"
#include "core/io/read_error.h"

namespace puttkin::io {
namespace {

const std::string kXsensHeader =
    "// General information:\n//  MT Manager version: 2019.2.0\n// Coordinate system: ENU\n"
    "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n";  // lines 1-4

std::string xsensRow(int k, const std::string& accY = "0.000000") {
  return std::to_string(k) + "\t" + std::to_string(1000 + 100 * k) + "\t0.010000\t" + accY +
         "\t9.810000\t0.001000\t0.002000\t0.003000\n";
}

std::string xsensFile(int rows) {
  std::string file = kXsensHeader;
  for (int k = 0; k < rows; ++k) file += xsensRow(k);
  return file;
}

MarkerRecording smallMarkers() {
  MarkerRecording markers;
  markers.names = {"putter:heel", "putter:toe"};
  markers.rate_hz = 100.0;
  markers.positions_m = Eigen::MatrixXd::Constant(20, 6, 0.5);
  return markers;
}

// Byte offset of the point data: header word 9 holds its 1-based 512-byte block number.
std::size_t c3dDataStart(const std::string& c3d) {
  const auto block = static_cast<unsigned char>(c3d[16]) | static_cast<unsigned char>(c3d[17]) << 8;
  return (static_cast<std::size_t>(block) - 1) * 512;
}

struct MalformedCase {
  const char* name;
  std::string content;
  std::size_t line;        ///< expected line (text formats), 0 for none
  std::size_t byteOffset;  ///< expected offset (C3D) or ReadError::kNoOffset
  const char* reason;      ///< substring of the reason
};

std::string withLastLine(std::string file, const std::string& line) {
  return file + line;
}

std::vector<MalformedCase> malformedCases() {
  constexpr std::size_t none = ReadError::kNoOffset;
  std::string bigC3d = writeC3d(smallMarkers());
  // Header words 4 and 5 (bytes 6..9): first and last frame; claim 65535 frames of 2 points.
  bigC3d[6] = 1, bigC3d[7] = 0, bigC3d[8] = '\xFF', bigC3d[9] = '\xFF';
  const std::string c3d = writeC3d(smallMarkers());
  std::string numericBackwards = "0.00 0 0 9.81 0 0 0\n0.01 0 0 9.81 0 0 0\n0.005 0 0 9.81 0 0 0\n";
  return {
      {"empty file", "", 0, none, "the file is empty"},
      {"header only", kXsensHeader, 0, none, "no data"},
      {"row cut mid-line", xsensFile(3) + "3\t1300\t0.01\n" + xsensRow(4), 8, none, "fields"},
      {"binary junk",
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0junk\xff\xfe",
                   17),
       0, none, "unrecognised format"},
      {"comma rows under a tab header", kXsensHeader + "0,1000,0.01,0,9.81,0.001,0.002,0.003\n", 5,
       none, "fields"},
      {"non-numeric cell", withLastLine(xsensFile(2), xsensRow(2, "abc")), 7, none, "'abc'"},
      {"1e308", withLastLine(xsensFile(2), xsensRow(2, "1e308")), 7, none, "Acc_Y"},
      {"inf", withLastLine(xsensFile(2), xsensRow(2, "inf")), 7, none, "'inf'"},
      {"duplicate column",
       "// MT Manager version: "
       "2019.2.0\nPacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tAcc_X\n1\t0\t0\t9.8\t0\n",
       2, none, "twice"},
      {"missing column",
       "// MT Manager version: "
       "2019.2.0\nPacketCounter\tSampleTimeFine\tGyr_X\tGyr_Z\n1\t100\t0\t0\n",
       2, none, "Gyr_Y"},
      {"non-monotonic time", numericBackwards, 3, none, "time"},
      {"C3D claiming a 1-GB data section, no frame in the file",
       bigC3d.substr(0, c3dDataStart(bigC3d)), 0, 0, "claims"},
      {"C3D cut mid-block", c3d.substr(0, 700), 0, 0, ""},
      {"Vicon CSV without frames",
       "Trajectories\n100\n,,S:a,,\nFrame,Sub Frame,X,Y,Z\n,,mm,mm,mm\n", 0, none, "no"},
  };
}

TEST(MalformedInputs, EveryCaseIsAReadErrorWithWhereAndWhy) {
  ImuReadOptions options;
  options.rate_hz = 100.0;
  for (const MalformedCase& c : malformedCases()) {
    SCOPED_TRACE(c.name);
    try {
      readRecording(c.content, "bad-input.txt", options);
      ADD_FAILURE() << "no error for: " << c.name;
    } catch (const ReadError& error) {
      EXPECT_EQ(error.file(), "bad-input.txt");
      EXPECT_FALSE(error.reason().empty());
      EXPECT_NE(error.reason().find(c.reason), std::string::npos) << error.what();
      if (c.line > 0) EXPECT_EQ(error.line(), c.line) << error.what();
      if (c.byteOffset == 0) EXPECT_NE(error.byteOffset(), ReadError::kNoOffset) << error.what();
    }
  }
}

// A header that claims far more frames than the file holds loads what the file holds, says
// so, and allocates nothing for the claim (the golfswing.c3d policy: trust the file size).
TEST(MalformedInputs, OverclaimingC3dHeaderLoadsWhatTheFileHoldsWithAWarning) {
  std::string c3d = writeC3d(smallMarkers());
  c3d[6] = 1, c3d[7] = 0, c3d[8] = '\xFF', c3d[9] = '\xFF';  // frames 1..65535
  const auto markers = std::get<MarkerRecording>(readRecording(c3d, "claims.c3d"));
  // The last block's zero padding reads as frames too; the 20 real ones come first.
  ASSERT_GE(markers.frameCount(), 20u);
  EXPECT_LE(markers.frameCount(), 32u);
  EXPECT_TRUE(markers.positions_m.topRows(20).isApproxToConstant(0.5, 1e-6));
  ASSERT_FALSE(markers.provenance.warnings.empty());
  EXPECT_NE(markers.provenance.warnings.front().message.find("65535"), std::string::npos)
      << markers.provenance.warnings.front().message;
}

TEST(MalformedInputs, BomAndCrlfReadTheSameNumbers) {
  const std::string clean = xsensFile(5);
  std::string crlf;
  for (char ch : clean) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  const auto reference = std::get<ImuRecording>(readRecording(clean, "clean.txt"));
  for (const std::string& variant : {"\xEF\xBB\xBF" + clean, crlf, "\xEF\xBB\xBF" + crlf}) {
    const auto recording = std::get<ImuRecording>(readRecording(variant, "variant.txt"));
    ASSERT_EQ(recording.size(), reference.size());
    EXPECT_EQ(recording.acc_m_s2, reference.acc_m_s2);
    EXPECT_EQ(recording.gyro_rad_s, reference.gyro_rad_s);
    EXPECT_EQ(recording.time_s, reference.time_s);
  }
  const std::string vicon = writeViconCsv(smallMarkers());
  std::string viconCrlf;
  for (char ch : vicon) viconCrlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  const auto markers = std::get<MarkerRecording>(readRecording("\xEF\xBB\xBF" + viconCrlf, "v"));
  EXPECT_EQ(markers.positions_m, std::get<MarkerRecording>(readRecording(vicon, "v")).positions_m);
}

}  // namespace
}  // namespace puttkin::io
