#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/file_format.h"
#include "core/io/read_error.h"
#include "core/io/text.h"
#include "tests/test_support.h"

namespace puttkin::io {
namespace {

TEST(DetectFormat, FromContentNotName) {
  EXPECT_EQ(detectFormat("// Update Rate: 100.0Hz\nPacketCounter\tAcc_X\n"),
            FileFormat::XsensMtManager);
  EXPECT_EQ(detectFormat("PacketCounter\tSampleTimeFine\tAcc_X\n1\t2\t3\n"),
            FileFormat::XsensMtManager);
  EXPECT_EQ(detectFormat("sep=,\nDOT identifier:,D4:22:CD:00:03:20\n"
                         "PacketCounter,SampleTimeFine,Acc_X\n"),
            FileFormat::XsensDot);
  EXPECT_EQ(detectFormat("Trajectories\n100\n"), FileFormat::ViconNexusCsv);
  EXPECT_EQ(detectFormat("Devices,,,\n2000,,,\n\nTrajectories\n"), FileFormat::ViconNexusCsv);
  EXPECT_EQ(detectFormat("0.00 0 0 9.81 0 0 0\n"), FileFormat::NumericTable);
  EXPECT_EQ(detectFormat("0.00,0,0,9.81,0,0,0\n"), FileFormat::NumericTable);
  EXPECT_EQ(detectFormat("time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n"), FileFormat::NumericTable);
  EXPECT_EQ(detectFormat(std::string("\x02\x50", 2) + std::string(510, '\0')), FileFormat::C3d);
  EXPECT_EQ(detectFormat("hello world\n"), FileFormat::Unknown);
  EXPECT_EQ(detectFormat(""), FileFormat::Unknown);
  EXPECT_EQ(detectFormat("\xEF\xBB\xBF// MT Manager version: 2019.2.0\n"),
            FileFormat::XsensMtManager);
}

TEST(ReadRecording, UnknownAndEmptyInputsGiveReasons) {
  try {
    readRecording("", "empty.txt");
    FAIL();
  } catch (const ReadError& error) {
    EXPECT_EQ(error.reason(), "the file is empty");
  }
  try {
    readRecording("hello world\n", "hello.txt");
    FAIL();
  } catch (const ReadError& error) {
    EXPECT_NE(error.reason().find("unrecognised format"), std::string::npos);
  }
}

TEST(ReadRecording, WrongKindIsAnError) {
  const auto c3d = test::externalData("btkdata-c3d-org/sample01/Eb015pi.c3d");
  PUTTKIN_REQUIRE_EXTERNAL(c3d);
  EXPECT_THROW(readImuFile(c3d.string()), ReadError);
  EXPECT_EQ(readMarkerFile(c3d.string()).provenance.format, "c3d");
}

// Every real file of the external set is recognised by content.
TEST(DetectFormat, RecognisesEveryExternalFile) {
  const auto root = test::externalData("");
  PUTTKIN_REQUIRE_EXTERNAL(root);
  const std::pair<const char*, FileFormat> expected[] = {
      {"opensim-core/xsens", FileFormat::XsensMtManager},
      {"btkdata-c3d-org/sample01", FileFormat::C3d},
      {"btkdata-c3d-org/sample08", FileFormat::C3d},
      {"btkdata-c3d-org/sample13", FileFormat::C3d},
      {"opensim-core/c3d", FileFormat::C3d},
  };
  int checked = 0;
  for (const auto& [folder, format] : expected) {
    for (const auto& entry : std::filesystem::directory_iterator(root / folder)) {
      const auto extension = entry.path().extension();
      if (extension != ".txt" && extension != ".c3d") continue;
      if (entry.path().filename() == "readme.txt") continue;
      EXPECT_EQ(detectFormat(readFileBytes(entry.path().string())), format) << entry.path();
      ++checked;
    }
  }
  EXPECT_EQ(checked, 13 + 6 + 4 + 1 + 1);
  EXPECT_EQ(detectFormat(readFileBytes((root / "pyomeca-vicon-nexus/markers.csv").string())),
            FileFormat::ViconNexusCsv);
  EXPECT_EQ(detectFormat(readFileBytes((root / "xio-fusion/sensor_data.csv").string())),
            FileFormat::NumericTable);
}

}  // namespace
}  // namespace puttkin::io
