// puttkin-cli report: the sample session's PDF report and CSV tables, with no display. The
// PDF is read back as another tool reads it (pdftotext, pdfinfo, pdftoppm from poppler) and
// its tables are checked against the CSV files written beside it.

#include <gtest/gtest.h>

#include <QImage>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/analysis/stroke_metrics.h"
#include "tests/cli/cli_runner.h"

namespace {

using Row = std::map<std::string, std::string>;

/// The rows of a CSV file keyed by its header; cells missing at the end of a line are empty.
std::vector<Row> readCsvRows(const std::filesystem::path& path) {
  const std::vector<std::vector<std::string>> lines = readCsv(path);
  std::vector<Row> rows;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    Row row;
    for (std::size_t c = 0; c < lines[0].size(); ++c) {
      row[lines[0][c]] = c < lines[l].size() ? lines[l][c] : std::string();
    }
    rows.push_back(row);
  }
  return rows;
}

const Row* findRow(const std::vector<Row>& rows, const Row& keys) {
  for (const Row& row : rows) {
    bool match = true;
    for (const auto& [key, value] : keys) match = match && row.count(key) && row.at(key) == value;
    if (match) return &row;
  }
  return nullptr;
}

/// The numbers of the first line of `text` that starts (after spaces) with `label` and holds
/// at least `atLeast` numbers after it, in order ("-" for a missing value is skipped). A
/// figure's title that starts like a table row holds none.
std::vector<double> numbersAfter(const std::string& text, const std::string& label,
                                 std::size_t atLeast) {
  std::stringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    // pdftotext -layout pads cells with runs of spaces: one space is one gap.
    line = std::regex_replace(line, std::regex(" +"), " ");
    const std::size_t start = line.find_first_not_of(' ');
    if (start == std::string::npos || line.compare(start, label.size(), label) != 0) continue;
    std::vector<double> numbers;
    const std::string rest = line.substr(start + label.size());
    static const std::regex number(R"((^|\s|\()(-?\d+(\.\d+)?))");
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), number);
         it != std::sregex_iterator(); ++it) {
      numbers.push_back(std::stod((*it)[2]));
    }
    if (numbers.size() >= atLeast) return numbers;
  }
  return {};
}

/// The text of page `page` (1-based) of pdftotext's output (pages end with a form feed).
std::string pageText(const std::string& text, int page) {
  std::size_t begin = 0;
  for (int p = 1; p < page; ++p) {
    begin = text.find('\f', begin);
    if (begin == std::string::npos) return {};
    ++begin;
  }
  return text.substr(begin, text.find('\f', begin) - begin);
}

/// A value printed with `decimals` decimals shows `csvValue` (6 significant digits).
void expectShown(double shown, const std::string& csvValue, int decimals, const std::string& what) {
  ASSERT_FALSE(csvValue.empty()) << what << ": no value in the CSV";
  EXPECT_LE(std::abs(shown - std::stod(csvValue)), 0.5 * std::pow(10.0, -decimals) + 1e-9)
      << what << ": PDF " << shown << ", CSV " << csvValue;
}

class CliReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                        ("puttkin_cli_report_" + std::to_string(::getpid())));
    std::filesystem::remove_all(*folder_);
    // No display, no platform chosen: the report must still paint its PDF.
    result_ = new ProcessResult(runCommand(
        "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " + std::string(PUTTKIN_CLI_PATH),
        "report " + sample("session.json") + " --pipelines standard,proposed --pdf " +
            (*folder_ / "report.pdf").string() + " --csv " + (*folder_ / "csv").string()));
    text_ = new std::string(
        runCommand("pdftotext", "-layout " + (*folder_ / "report.pdf").string() + " -").out);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*folder_);
    delete folder_;
    delete result_;
    delete text_;
  }
  static std::filesystem::path* folder_;
  static ProcessResult* result_;
  static std::string* text_;
};
std::filesystem::path* CliReport::folder_ = nullptr;
ProcessResult* CliReport::result_ = nullptr;
std::string* CliReport::text_ = nullptr;

const puttkin::analysis::StrokeMetricField& field(const std::string& column) {
  for (const auto& f : puttkin::analysis::strokeMetricFields()) {
    if (f.column == column) return f;
  }
  throw std::logic_error(column);
}

TEST_F(CliReport, WritesThePdfAndEveryCsvWithoutADisplay) {
  ASSERT_EQ(result_->exitCode, 0) << result_->err;
  const std::filesystem::path csv = *folder_ / "csv";
  for (const char* file : {"metrics.csv", "consistency.csv", "table.csv", "runtimes.csv",
                           "trial_01/summary.json", "trial_01/proposed/head.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(csv / file)) << file;
  }
  std::ifstream metrics(csv / "metrics.csv");
  std::string header;
  std::getline(metrics, header);
  EXPECT_EQ(header.rfind("trial,source,backswing_time_s,downswing_time_s,", 0), 0u) << header;
  EXPECT_NE(header.find("face_angle_impact_deg"), std::string::npos);
  EXPECT_NE(header.find("backswing_length_mm"), std::string::npos);
}

TEST_F(CliReport, HasATitleBlockAndNumberedPagesForTheSummaryAndEveryTrial) {
  ASSERT_EQ(result_->exitCode, 0) << result_->err;
  const ProcessResult info = runCommand("pdfinfo", (*folder_ / "report.pdf").string());
  std::smatch match;
  ASSERT_TRUE(std::regex_search(info.out, match, std::regex(R"(Pages:\s+(\d+))"))) << info.out;
  const int pages = std::stoi(match[1]);
  EXPECT_NE(result_->out.find("(" + std::to_string(pages) + " pages, 22 trials)"),
            std::string::npos)
      << result_->out;
  EXPECT_GE(pages, 1 + 22);
  for (int page = 1; page <= pages; ++page) {
    EXPECT_NE(pageText(*text_, page)
                  .find("Page " + std::to_string(page) + " of " + std::to_string(pages)),
              std::string::npos)
        << "page " << page;
  }
  const std::string first = pageText(*text_, 1);
  for (const char* entry : {"Putting stroke report", "Session", "Puttkin sample session",
                            "Putter model", "Date", "Program", "Puttkin 0."}) {
    EXPECT_NE(first.find(entry), std::string::npos) << entry;
  }
  for (int trial = 1; trial <= 22; ++trial) {
    char name[32];
    std::snprintf(name, sizeof name, "Trial trial_%02d", trial);
    EXPECT_NE(text_->find(name), std::string::npos) << name;
  }
}

TEST_F(CliReport, TheSummaryTablesHoldTheNumbersOfTheCsvFiles) {
  ASSERT_EQ(result_->exitCode, 0) << result_->err;
  const std::vector<Row> consistency = readCsvRows(*folder_ / "csv" / "consistency.csv");
  // The summary's consistency table is of the proposed pipeline, reference columns beside.
  const std::string summary = pageText(*text_, 1) + pageText(*text_, 2);
  int checked = 0;
  for (const auto& f : puttkin::analysis::strokeMetricFields()) {
    const std::vector<double> shown = numbersAfter(summary, f.label, 6);
    ASSERT_GE(shown.size(), 6u) << f.label;
    const Row* row = findRow(consistency, {{"source", "proposed"}, {"metric", f.column}});
    const Row* reference = findRow(consistency, {{"source", "reference"}, {"metric", f.column}});
    ASSERT_TRUE(row && reference) << f.column;
    expectShown(shown[0], row->at("mean"), f.displayDecimals, std::string(f.label) + " mean");
    expectShown(shown[1], row->at("std"), f.displayDecimals, std::string(f.label) + " SD");
    expectShown(shown[2], row->at("min"), f.displayDecimals, std::string(f.label) + " min");
    expectShown(shown[3], row->at("max"), f.displayDecimals, std::string(f.label) + " max");
    EXPECT_EQ(shown[4], std::stod(row->at("trials"))) << f.label;
    ASSERT_GE(shown.size(), 6u);
    expectShown(shown[5], reference->at("mean"), f.displayDecimals,
                std::string(f.label) + " reference mean");
    ++checked;
  }
  EXPECT_EQ(checked, 17);

  // The validation table: mean +- SD (median) of the swing RMSE, as in table.csv.
  const std::vector<Row> table = readCsvRows(*folder_ / "csv" / "table.csv");
  for (const char* sensor : {"shaft", "head"}) {
    const std::vector<double> shown = numbersAfter(summary, std::string("proposed ") + sensor, 9);
    ASSERT_GE(shown.size(), 9u) << sensor;
    const Row* orientation = findRow(table, {{"pipeline", "proposed"},
                                             {"sensor", sensor},
                                             {"metric", "orientation_deg"},
                                             {"phase", "swing"}});
    const Row* position = findRow(table, {{"pipeline", "proposed"},
                                          {"sensor", sensor},
                                          {"metric", "position_m"},
                                          {"phase", "swing"}});
    ASSERT_TRUE(orientation && position);
    expectShown(shown[0], orientation->at("mean"), 2, std::string(sensor) + " orientation mean");
    expectShown(shown[2], orientation->at("median"), 2,
                std::string(sensor) + " orientation median");
    expectShown(shown[3] / 1000.0, position->at("mean"), 4, std::string(sensor) + " position mean");
    expectShown(shown[4] / 1000.0, position->at("std"), 4, std::string(sensor) + " position SD");
  }
}

TEST_F(CliReport, ATrialPageHoldsItsMetricsAsInMetricsCsv) {
  ASSERT_EQ(result_->exitCode, 0) << result_->err;
  const std::vector<Row> metrics = readCsvRows(*folder_ / "csv" / "metrics.csv");
  const std::size_t begin = text_->find("Trial trial_01");
  const std::size_t end = text_->find("Trial trial_02");
  ASSERT_NE(begin, std::string::npos);
  const std::string trial = text_->substr(begin, end - begin);
  for (const char* column :
       {"tempo_ratio", "face_angle_impact_deg", "backswing_length_mm", "head_speed_impact_m_s"}) {
    const auto& f = field(column);
    const std::vector<double> shown = numbersAfter(trial, f.label, 3);
    ASSERT_EQ(shown.size(), 3u) << f.label;  // standard, proposed, reference
    int source = 0;
    for (const char* name : {"standard", "proposed", "reference"}) {
      const Row* row = findRow(metrics, {{"trial", "trial_01"}, {"source", name}});
      ASSERT_NE(row, nullptr) << name;
      expectShown(shown[source++], row->at(column), f.displayDecimals,
                  std::string(name) + " " + column);
    }
  }
  // The difference rows are estimate less reference.
  const Row* proposed = findRow(metrics, {{"trial", "trial_01"}, {"source", "proposed"}});
  const Row* reference = findRow(metrics, {{"trial", "trial_01"}, {"source", "reference"}});
  const Row* difference =
      findRow(metrics, {{"trial", "trial_01"}, {"source", "proposed-reference"}});
  ASSERT_TRUE(proposed && reference && difference);
  EXPECT_NEAR(std::stod(difference->at("tempo_ratio")),
              std::stod(proposed->at("tempo_ratio")) - std::stod(reference->at("tempo_ratio")),
              1e-4);
}

TEST_F(CliReport, PagesRenderToImagesThatAreNotBlank) {
  ASSERT_EQ(result_->exitCode, 0) << result_->err;
  for (int page : {1, 3}) {
    const std::filesystem::path prefix = *folder_ / ("page" + std::to_string(page));
    const std::string pageNumber = std::to_string(page);
    ASSERT_EQ(
        runCommand("pdftoppm", "-r 50 -png -singlefile -f " + pageNumber + " -l " + pageNumber +
                                   " " + (*folder_ / "report.pdf").string() + " " + prefix.string())
            .exitCode,
        0);
    const QImage image(QString::fromStdString(prefix.string() + ".png"));
    ASSERT_FALSE(image.isNull()) << "page " << page;
    // A4 at 50 dpi; ink (darker than light grey) on a good share of it, several colours.
    EXPECT_NEAR(image.width(), 413, 2);
    int ink = 0;
    int coloured = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const QRgb pixel = image.pixel(x, y);
        if (qGray(pixel) < 160) ++ink;
        if (std::abs(qRed(pixel) - qGreen(pixel)) > 40 ||
            std::abs(qGreen(pixel) - qBlue(pixel)) > 40)
          ++coloured;
      }
    }
    const double area = static_cast<double>(image.width()) * image.height();
    EXPECT_GT(ink / area, 0.01) << "page " << page << ": " << ink << " dark pixels";
    EXPECT_GT(coloured, 200) << "page " << page << ": the figures' colours are missing";
  }
}

}  // namespace
