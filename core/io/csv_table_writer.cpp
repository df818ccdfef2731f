#include "core/io/csv_table_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/io/atomic_file.h"

namespace puttkin::io {
namespace {

void appendLine(const std::vector<std::string>& cells, std::string& out) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) out += ',';
    out += quoteCsvCell(cells[i]);
  }
  out += '\n';
}

}  // namespace

std::string formatNumber(double value, int significantDigits) {
  if (std::isnan(value)) return {};
  if (value == 0.0) return "0";  // also for -0, which would print as "-0"
  const int precision = std::clamp(significantDigits, 1, 17);
  // General format is at most sign, 17 digits, point and "e-308": 64 bytes is plenty.
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, precision);
  return std::string(buffer, result.ptr);
}

std::string quoteCsvCell(const std::string& cell) {
  if (cell.find_first_of(",\"\r\n") == std::string::npos) return cell;
  std::string quoted = "\"";
  for (char c : cell) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::string formatCsv(const CsvTable& table) {
  std::string out;
  appendLine(table.header, out);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (table.rows[r].size() != table.header.size()) {
      throw WriteError({}, "row " + std::to_string(r + 1) + " has " +
                               std::to_string(table.rows[r].size()) + " cells, the header " +
                               std::to_string(table.header.size()) + " names");
    }
    appendLine(table.rows[r], out);
  }
  return out;
}

std::string formatCsvTable(const std::vector<std::string>& header, const Eigen::MatrixXd& rows,
                           int significantDigits) {
  const auto columns = static_cast<std::size_t>(rows.cols());
  if (rows.rows() > 0 && columns != header.size()) {
    throw WriteError({}, "the table has " + std::to_string(columns) + " columns, the header " +
                             std::to_string(header.size()) + " names");
  }
  std::string out;
  // About 12 characters per number: one allocation for typical tables.
  out.reserve((header.size() + 1) * 12 * static_cast<std::size_t>(rows.rows() + 1));
  appendLine(header, out);
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    for (Eigen::Index c = 0; c < rows.cols(); ++c) {
      if (c > 0) out += ',';
      out += formatNumber(rows(r, c), significantDigits);
    }
    out += '\n';
  }
  return out;
}

}  // namespace puttkin::io
