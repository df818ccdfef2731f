#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/io/read_error.h"
#include "core/io/text.h"

namespace puttkin::io {
namespace {

TEST(SplitLines, HandlesLfCrlfCrBomAndMissingFinalNewline) {
  const auto lines = splitLines(
      "\xEF\xBB\xBF"
      "a\r\nb\nc\rd");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].text, "a");
  EXPECT_EQ(lines[1].text, "b");
  EXPECT_EQ(lines[2].text, "c");
  EXPECT_EQ(lines[3].text, "d");
  EXPECT_EQ(lines[3].number, 4u);
  EXPECT_TRUE(splitLines("").empty());
  EXPECT_EQ(splitLines("\n\n").size(), 2u);
}

TEST(SplitFields, KeepsEmptyFields) {
  const auto fields = splitFields("1,,3,", ',');
  ASSERT_EQ(fields.size(), 4u);
  EXPECT_EQ(fields[1], "");
  EXPECT_EQ(fields[3], "");
  // Space-delimited Xsens exports show an empty field as one more space.
  EXPECT_EQ(splitFields("51400  0.07", ' ').size(), 3u);
  EXPECT_EQ(splitWhitespace("  1 \t 2  3 ").size(), 3u);
}

TEST(DetectDelimiter, PrefersTheMostFrequentSeparator) {
  EXPECT_EQ(detectDelimiter("PacketCounter\tAcc_X\tAcc_Y"), '\t');
  EXPECT_EQ(detectDelimiter("PacketCounter,Acc_X,Acc_Y"), ',');
  EXPECT_EQ(detectDelimiter("PacketCounter;Acc_X;Acc_Y"), ';');
  EXPECT_EQ(detectDelimiter("PacketCounter Acc_X Acc_Y"), ' ');
  EXPECT_EQ(detectDelimiter("   "), '\0');
}

TEST(ParseCell, NumbersMissingAndInvalid) {
  EXPECT_EQ(parseCell(" 1.5 ").kind, CellKind::Number);
  EXPECT_DOUBLE_EQ(parseCell("+1.5e-3").value, 1.5e-3);
  EXPECT_DOUBLE_EQ(parseCell("\"-2\"").value, -2.0);
  EXPECT_DOUBLE_EQ(parseCell("03583").value, 3583.0);
  EXPECT_DOUBLE_EQ(parseCell("1e308").value, 1e308);  // finite: plausibility is the reader's
  for (const char* missing : {"", "  ", "NaN", "nan", "N/A"}) {
    EXPECT_EQ(parseCell(missing).kind, CellKind::Missing) << missing;
    EXPECT_TRUE(std::isnan(parseCell(missing).value));
  }
  for (const char* invalid : {"abc", "1.5x", "inf", "-inf", "1e999", "1,5", "0x10", "--1"}) {
    EXPECT_EQ(parseCell(invalid).kind, CellKind::Invalid) << invalid;
  }
}

TEST(ParseCell, IgnoresTheGlobalLocale) {
  // A German locale writes 1,5; our files always use '.', whatever the user's locale.
  const char* previous = std::setlocale(LC_NUMERIC, nullptr);
  const std::string saved = previous ? previous : "C";
  if (!std::setlocale(LC_NUMERIC, "de_DE.UTF-8")) GTEST_SKIP() << "de_DE.UTF-8 not installed";
  EXPECT_DOUBLE_EQ(parseCell("1.5").value, 1.5);
  std::setlocale(LC_NUMERIC, saved.c_str());
}

TEST(QuoteCell, ShortensAndMasksControlCharacters) {
  EXPECT_EQ(quoteCell("abc"), "'abc'");
  EXPECT_EQ(quoteCell(std::string(50, 'x')), "'" + std::string(40, 'x') + "...'");
  EXPECT_EQ(quoteCell(std::string("a\0b", 3)), "'a?b'");
}

TEST(ReadFileBytes, ReadsAndReportsErrors) {
  const auto path = std::filesystem::temp_directory_path() / "puttkin_text_test.bin";
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string("a\0b", 3);
  }
  EXPECT_EQ(readFileBytes(path.string()), std::string("a\0b", 3));
  try {
    readFileBytes(path.string(), 2);
    FAIL() << "expected a ReadError for a file over the size limit";
  } catch (const ReadError& error) {
    EXPECT_NE(error.reason().find("larger than"), std::string::npos);
  }
  std::filesystem::remove(path);
  try {
    readFileBytes("/nonexistent/x.txt");
    FAIL() << "expected a ReadError for a missing file";
  } catch (const ReadError& error) {
    EXPECT_EQ(error.file(), "/nonexistent/x.txt");
    EXPECT_STREQ(error.what(), "/nonexistent/x.txt: cannot open the file");
  }
}

TEST(ReadError, MessageNamesFileLineOrOffset) {
  EXPECT_STREQ(ReadError::atLine("a.txt", 812, "'abc' is not a number").what(),
               "a.txt:812: 'abc' is not a number");
  EXPECT_STREQ(ReadError::atOffset("b.c3d", 1024, "truncated").what(),
               "b.c3d: byte 1024: truncated");
  EXPECT_EQ(ReadError::atOffset("b.c3d", 1024, "truncated").byteOffset(), 1024u);
}

}  // namespace
}  // namespace puttkin::io
