#include "core/io/text.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <system_error>

#include "core/io/read_error.h"

namespace puttkin::io {

std::vector<TextLine> splitLines(std::string_view content) {
  std::vector<TextLine> lines;
  if (content.substr(0, 3) == "\xEF\xBB\xBF") content.remove_prefix(3);
  std::size_t number = 1;
  std::size_t start = 0;
  const std::size_t n = content.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = content[i];
    if (c != '\n' && c != '\r') continue;
    lines.push_back({content.substr(start, i - start), number++});
    if (c == '\r' && i + 1 < n && content[i + 1] == '\n') ++i;
    start = i + 1;
  }
  if (start < n) lines.push_back({content.substr(start), number});
  return lines;
}

std::vector<std::string_view> splitFields(std::string_view line, char delimiter) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, start);
    if (end == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return fields;
    }
    fields.push_back(line.substr(start, end - start));
    start = end + 1;
  }
}

std::vector<std::string_view> splitWhitespace(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < n && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

std::string_view trimCell(std::string_view cell) {
  auto isSpace = [](char c) { return c == ' ' || c == '\t'; };
  while (!cell.empty() && isSpace(cell.front())) cell.remove_prefix(1);
  while (!cell.empty() && isSpace(cell.back())) cell.remove_suffix(1);
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') {
    cell = cell.substr(1, cell.size() - 2);
  }
  return cell;
}

char detectDelimiter(std::string_view headerLine) {
  if (trimCell(headerLine).empty()) return '\0';
  std::size_t best = 0;
  char delimiter = ' ';
  for (char candidate : {'\t', ',', ';'}) {
    std::size_t count = 0;
    for (char c : headerLine) count += (c == candidate) ? 1 : 0;
    if (count > best) {
      best = count;
      delimiter = candidate;
    }
  }
  return delimiter;
}

Cell parseCell(std::string_view cell) {
  cell = trimCell(cell);
  if (cell.empty() || cell == "NaN" || cell == "nan" || cell == "NAN" || cell == "N/A" ||
      cell == "-nan") {
    return {CellKind::Missing, std::numeric_limits<double>::quiet_NaN()};
  }
  if (cell.front() == '+') cell.remove_prefix(1);
  double value = 0.0;
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
  if (error != std::errc() || end != last || !std::isfinite(value)) {
    return {CellKind::Invalid, 0.0};
  }
  return {CellKind::Number, value};
}

std::string quoteCell(std::string_view cell) {
  constexpr std::size_t kMax = 40;
  std::string text;
  for (char c : cell.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    text += (u < 0x20 || u == 0x7F) ? '?' : c;
  }
  if (cell.size() > kMax) text += "...";
  return "'" + text + "'";
}

std::string readFileBytes(const std::string& path, std::size_t maxBytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReadError::atLine(path, 0, "cannot open the file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw ReadError::atLine(path, 0, "cannot determine the file size");
  if (static_cast<std::uint64_t>(size) > maxBytes) {
    throw ReadError::atLine(path, 0,
                            "file is " + std::to_string(size) + " bytes, larger than the " +
                                std::to_string(maxBytes) + "-byte limit");
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0, std::ios::beg);
  if (size > 0 && !in.read(bytes.data(), size)) {
    throw ReadError::atLine(path, 0, "read failed after " + std::to_string(in.gcount()) + " bytes");
  }
  return bytes;
}

}  // namespace puttkin::io
