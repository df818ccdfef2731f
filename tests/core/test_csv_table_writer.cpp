#include "core/io/csv_table_writer.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/io/atomic_file.h"
#include "core/io/text.h"

namespace puttkin::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(FormatNumber, ShortestFormWithTheRequestedSignificantDigits) {
  EXPECT_EQ(formatNumber(1.5, 10), "1.5");
  EXPECT_EQ(formatNumber(-0.25, 10), "-0.25");
  EXPECT_EQ(formatNumber(100.0, 10), "100");
  EXPECT_EQ(formatNumber(1.0 / 3.0, 4), "0.3333");
  EXPECT_EQ(formatNumber(123456.0, 3), "1.23e+05");
  EXPECT_EQ(formatNumber(1.5e-7, 10), "1.5e-07");
}

TEST(FormatNumber, SpecialValues) {
  EXPECT_EQ(formatNumber(kNaN, 10), "");
  EXPECT_EQ(formatNumber(-0.0, 10), "0");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity(), 10), "inf");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity(), 10), "-inf");
}

TEST(FormatNumber, DigitsAreClampedAndSeventeenRoundTrip) {
  EXPECT_EQ(formatNumber(0.1234, 0), "0.1");
  const double value = 0.1 + 0.2;
  const std::string text = formatNumber(value, 99);
  EXPECT_EQ(parseCell(text).value, value) << text;
}

TEST(QuoteCsvCell, QuotesOnlyWhenRfc4180NeedsIt) {
  EXPECT_EQ(quoteCsvCell("plain text"), "plain text");
  EXPECT_EQ(quoteCsvCell("a,b"), "\"a,b\"");
  EXPECT_EQ(quoteCsvCell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(quoteCsvCell("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(quoteCsvCell("cr\r"), "\"cr\r\"");
  EXPECT_EQ(quoteCsvCell(""), "");
}

TEST(FormatCsvTable, HeaderThenOneLinePerRowWithGapsEmpty) {
  Eigen::MatrixXd rows(2, 3);
  rows << 0.0, 0.5, -1.25, 0.01, kNaN, 2.0;
  EXPECT_EQ(formatCsvTable({"time_s", "x_m", "vx_m_s"}, rows),
            "time_s,x_m,vx_m_s\n0,0.5,-1.25\n0.01,,2\n");
}

TEST(FormatCsvTable, SignificantDigitsApplyToEveryCell) {
  Eigen::MatrixXd rows(1, 2);
  rows << 1.0 / 3.0, 2.0 / 3.0;
  EXPECT_EQ(formatCsvTable({"a", "b"}, rows, 3), "a,b\n0.333,0.667\n");
}

TEST(FormatCsvTable, EmptyTableIsTheHeaderOnly) {
  EXPECT_EQ(formatCsvTable({"time_s", "x_m"}, Eigen::MatrixXd()), "time_s,x_m\n");
}

TEST(FormatCsvTable, ColumnCountMismatchIsAWriteError) {
  EXPECT_THROW(formatCsvTable({"a", "b"}, Eigen::MatrixXd::Zero(2, 3)), WriteError);
}

TEST(FormatCsv, MixedTextAndNumbersQuotedPerRfc4180) {
  CsvTable table;
  table.header = {"putt", "note", "face_angle_deg"};
  table.rows = {{"1", "left, short", formatNumber(-0.75, 10)},
                {"2", "said \"good\"", formatNumber(kNaN, 10)}};
  EXPECT_EQ(formatCsv(table),
            "putt,note,face_angle_deg\n"
            "1,\"left, short\",-0.75\n"
            "2,\"said \"\"good\"\"\",\n");
}

TEST(FormatCsv, RowOfWrongWidthIsAWriteErrorNamingTheRow) {
  CsvTable table;
  table.header = {"a", "b"};
  table.rows = {{"1", "2"}, {"3"}};
  try {
    formatCsv(table);
    FAIL() << "expected WriteError";
  } catch (const WriteError& error) {
    EXPECT_NE(error.reason().find("row 2"), std::string::npos) << error.what();
  }
}

/// Sets a locale whose decimal separator is a comma for the test's duration and restores
/// the previous C and C++ global locales afterwards.
class CommaLocale {
 public:
  CommaLocale() : previousGlobal_(std::locale()), previousC_(std::setlocale(LC_ALL, nullptr)) {
    for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "fr_FR.UTF-8", "fr_FR.utf8",
                             "fr_FR", "nl_NL.UTF-8", "it_IT.UTF-8", "es_ES.UTF-8", "ru_RU.UTF-8"}) {
      try {
        std::locale::global(std::locale(name));  // also sets the C locale
      } catch (const std::runtime_error&) {
        // Not installed as a C++ locale: the C locale alone may still be available.
        if (std::setlocale(LC_NUMERIC, name) == nullptr) continue;
      }
      if (*std::localeconv()->decimal_point == ',') {
        name_ = name;
        return;
      }
    }
  }
  ~CommaLocale() {
    std::locale::global(previousGlobal_);
    std::setlocale(LC_ALL, previousC_.c_str());
  }
  CommaLocale(const CommaLocale&) = delete;
  CommaLocale& operator=(const CommaLocale&) = delete;

  bool active() const { return !name_.empty(); }
  const std::string& name() const { return name_; }

 private:
  std::locale previousGlobal_;
  std::string previousC_;
  std::string name_;
};

TEST(FormatNumber, UsesAPointEvenUnderACommaLocale) {
  const CommaLocale locale;
  if (!locale.active()) GTEST_SKIP() << "no locale with a decimal comma is installed";

  // The locale is really in effect: printf would write a comma...
  char printed[32];
  std::snprintf(printed, sizeof printed, "%.2f", 1.5);
  ASSERT_EQ(std::string(printed), "1,50") << locale.name();

  // ...and our formatting does not.
  EXPECT_EQ(formatNumber(1.5, 10), "1.5");
  EXPECT_EQ(formatNumber(-1234.5678, 10), "-1234.5678");
  Eigen::MatrixXd rows(1, 2);
  rows << 0.25, 3.0e-9;
  EXPECT_EQ(formatCsvTable({"time_s", "x_m"}, rows), "time_s,x_m\n0.25,3e-09\n");
}

}  // namespace
}  // namespace puttkin::io
