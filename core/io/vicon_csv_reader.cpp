// Vicon Nexus CSV export, "Trajectories" section:
//
//   Trajectories                      <- section title (other sections may come before)
//   100                               <- rate in Hz
//   ,,Subject:Marker,,,Subject:Other,,  <- each name over the first of its 3 columns
//   Frame,Sub Frame,X,Y,Z,X,Y,Z
//   ,,mm,mm,mm,mm,mm,mm
//   1,0,44.1628,-276.862,675.697,,,    <- an occluded marker is three empty cells
//                                     <- a blank line (or only commas) ends the section
//
// Any row may be padded with delimiters to the width of the table (spreadsheet re-saves).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "core/io/marker_readers.h"
#include "core/io/read_error.h"
#include "core/io/text.h"

namespace puttkin::io {
namespace {

constexpr const char* kFormatId = "vicon-nexus-csv";
constexpr const char* kSectionTitle = "Trajectories";
constexpr std::size_t kLeadingColumns = 2;  // Frame, Sub Frame
// A coordinate farther than 1 km from the origin is a corrupt file, not a capture volume.
constexpr double kMaxCoordinate_mm = 1e6;
// Skipped frame numbers are filled with gaps; these caps keep a corrupt frame column
// ("1", then "2000000000") from allocating gigabytes.
constexpr std::int64_t kMaxMissingFrames = 100'000;
constexpr std::int64_t kMaxMissingSamples = 10'000'000;  // missing frames x markers

bool isDelimiter(char c) {
  return c == ',' || c == ';' || c == '\t';
}

/// Empty, or only delimiters and spaces: what ends a section.
bool isBlank(std::string_view line) {
  for (char c : line) {
    if (!isDelimiter(c) && c != ' ') return false;
  }
  return true;
}

/// The first cell of a line whatever the delimiter, for recognising section titles before
/// the delimiter is known.
std::string_view firstCell(std::string_view line) {
  std::size_t end = 0;
  while (end < line.size() && !isDelimiter(line[end])) ++end;
  return trimCell(line.substr(0, end));
}

/// Cell `column` (0-based) of a row, trimmed; empty when the row is shorter.
std::string_view cellAt(const std::vector<std::string_view>& fields, std::size_t column) {
  return column < fields.size() ? trimCell(fields[column]) : std::string_view();
}

/// Number of fields up to the last non-empty one (rows may be padded with delimiters).
std::size_t usedWidth(const std::vector<std::string_view>& fields) {
  std::size_t width = fields.size();
  while (width > 0 && trimCell(fields[width - 1]).empty()) --width;
  return width;
}

std::string columnName(std::size_t column) {
  return "column " + std::to_string(column + 1);
}

std::optional<double> unitsPerMetre(std::string_view unit) {
  if (unit == "mm") return 1000.0;
  if (unit == "cm") return 100.0;
  if (unit == "m") return 1.0;
  return std::nullopt;
}

/// Index of the "Trajectories" title line; throws ReadError listing the sections found.
std::size_t findSectionTitle(const std::vector<TextLine>& lines, const std::string& source) {
  std::string sectionsFound;
  bool atSectionStart = true;  // first non-blank line, or the first after a blank line
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view text = lines[i].text;
    if (firstCell(text) == kSectionTitle) return i;
    if (isBlank(text)) {
      atSectionStart = true;
      continue;
    }
    const std::string_view title = firstCell(text);
    if (atSectionStart && !title.empty() && parseCell(title).kind != CellKind::Number) {
      sectionsFound += (sectionsFound.empty() ? "" : ", ") + quoteCell(title);
    }
    atSectionStart = false;
  }
  throw ReadError::atLine(
      source, 0,
      std::string("no '") + kSectionTitle + "' section" +
          (sectionsFound.empty() ? std::string() : " (sections found: " + sectionsFound + ")"));
}

/// Reads one Trajectories section, title line at `lines[title]`. One object per read.
class TrajectoriesReader {
 public:
  TrajectoriesReader(const std::vector<TextLine>& lines, std::size_t title,
                     const std::string& source)
      : lines_(lines), title_(title), source_(source) {}

  MarkerRecording read() {
    recording_.provenance.file = source_;
    recording_.provenance.format = kFormatId;
    delimiter_ = chooseDelimiter();
    readRate(requireLine(1, "the rate line"));
    const TextLine& namesRow = requireLine(2, "the marker names row");
    // The header row below the names fixes the marker count the names row must match.
    readCoordinateHeader(requireLine(3, "the 'Frame,Sub Frame,X,Y,Z,...' header row"));
    readNames(namesRow);
    readUnits(requireLine(4, "the units row"));
    readFrames();
    return std::move(recording_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, std::string reason) const {
    throw ReadError::atLine(source_, line, std::move(reason));
  }

  /// Line number of `lines_[index]`, or the one after the last line when past the end.
  std::size_t lineNumber(std::size_t index) const {
    if (index < lines_.size()) return lines_[index].number;
    return lines_.empty() ? 1 : lines_.back().number + 1;
  }

  /// The line `offset` lines after the title; it must exist and not be blank (a blank line
  /// would end the section before the table starts).
  const TextLine& requireLine(std::size_t offset, const std::string& what) const {
    const std::size_t index = title_ + offset;
    if (index >= lines_.size() || isBlank(lines_[index].text)) {
      fail(lineNumber(index), what + " is missing after '" + kSectionTitle + "'");
    }
    return lines_[index];
  }

  /// Comma normally; the "Frame,Sub Frame,X,Y,Z" row (or else the rate line) tells when a
  /// file uses semicolons or tabs. The title line may be alone on its line, so it cannot.
  char chooseDelimiter() const {
    for (const std::size_t offset : {std::size_t{3}, std::size_t{1}}) {
      const std::size_t index = title_ + offset;
      if (index >= lines_.size()) continue;
      const char found = detectDelimiter(lines_[index].text);
      if (isDelimiter(found)) return found;
    }
    return ',';
  }

  std::vector<std::string_view> fieldsOf(const TextLine& line) const {
    return splitFields(line.text, delimiter_);
  }

  void readRate(const TextLine& line) {
    const std::string_view text = cellAt(fieldsOf(line), 0);
    const Cell rate = parseCell(text);
    if (rate.kind != CellKind::Number || !(rate.value > 0.0)) {
      fail(line.number, "the rate " + quoteCell(text) + " is not a positive number of Hz");
    }
    recording_.rate_hz = rate.value;
  }

  /// "Frame,Sub Frame,X,Y,Z,X,Y,Z,...": fixes the number of markers.
  void readCoordinateHeader(const TextLine& line) {
    const auto fields = fieldsOf(line);
    if (cellAt(fields, 0) != "Frame" || cellAt(fields, 1) != "Sub Frame") {
      fail(line.number,
           "expected the 'Frame,Sub Frame,X,Y,Z,...' header row, found " + quoteCell(line.text));
    }
    const std::size_t width = usedWidth(fields);
    static constexpr const char* kAxes[] = {"X", "Y", "Z"};
    for (std::size_t column = kLeadingColumns; column < width; ++column) {
      const char* axis = kAxes[(column - kLeadingColumns) % 3];
      if (cellAt(fields, column) != axis) {
        fail(line.number, columnName(column) + " of the header row is " +
                              quoteCell(cellAt(fields, column)) + ", expected '" + axis + "'");
      }
    }
    const std::size_t coordinateColumns = width > kLeadingColumns ? width - kLeadingColumns : 0;
    if (coordinateColumns == 0 || coordinateColumns % 3 != 0) {
      fail(line.number, "the header row has " + std::to_string(coordinateColumns) +
                            " coordinate columns; expected X,Y,Z for each marker");
    }
    markerCount_ = coordinateColumns / 3;
    tableWidth_ = kLeadingColumns + 3 * markerCount_;
  }

  /// ",,Subject:Marker,,,Subject:Other,,": one name over the first of each X,Y,Z triple.
  void readNames(const TextLine& line) {
    const auto fields = fieldsOf(line);
    const std::size_t width = usedWidth(fields);
    auto startsTriple = [](std::size_t column) { return (column - kLeadingColumns) % 3 == 0; };
    for (std::size_t column = kLeadingColumns; column < width; ++column) {
      const std::string_view cell = cellAt(fields, column);
      if (!startsTriple(column) && !cell.empty()) {
        fail(line.number, "marker name " + quoteCell(cell) + " in " + columnName(column) +
                              " is not over an X column");
      }
    }
    const std::size_t namedMarkers =
        width > kLeadingColumns ? (width - kLeadingColumns + 2) / 3 : 0;
    if (namedMarkers != markerCount_) {
      fail(line.number, "the names row names " + std::to_string(namedMarkers) +
                            " marker(s), the header row below it has " +
                            std::to_string(markerCount_));
    }
    for (std::size_t column = kLeadingColumns; column < width; column += 3) {
      const std::string_view name = cellAt(fields, column);
      if (name.empty()) fail(line.number, "no marker name over " + columnName(column));
      recording_.names.emplace_back(name);
    }
    makeNamesUnique(line.number);
  }

  /// Two markers with one name would make lookups by name ambiguous: the later ones get a
  /// suffix ("_2", "_3", ...) and a warning.
  void makeNamesUnique(std::size_t lineNumber) {
    std::set<std::string> used(recording_.names.begin(), recording_.names.end());
    if (used.size() == recording_.names.size()) return;
    std::set<std::string> seen;
    std::map<std::string, int> nextSuffix;
    for (std::string& name : recording_.names) {
      if (seen.insert(name).second) continue;
      int& suffix = nextSuffix.try_emplace(name, 2).first->second;
      std::string unique;
      do {
        unique = name + "_" + std::to_string(suffix++);
      } while (used.count(unique) > 0);
      recording_.provenance.warn(
          "duplicate marker name " + quoteCell(name) + " renamed " + quoteCell(unique), lineNumber);
      used.insert(unique);
      seen.insert(unique);
      name = std::move(unique);
    }
  }

  /// ",,mm,mm,mm,...": one unit for the whole table (Nexus writes "mm").
  void readUnits(const TextLine& line) {
    const auto fields = fieldsOf(line);
    if (parseCell(cellAt(fields, 0)).kind == CellKind::Number) {
      fail(line.number, "the units row (',,mm,mm,mm,...') is missing: found a data row");
    }
    std::string_view unit;
    for (std::size_t column = kLeadingColumns; column < tableWidth_; ++column) {
      const std::string_view cell = cellAt(fields, column);
      if (!unitsPerMetre(cell)) {
        fail(line.number, "the unit " + quoteCell(cell) + " in " + columnName(column) +
                              " is not one of mm, cm, m");
      }
      if (column > kLeadingColumns && cell != unit) {
        fail(line.number, "mixed units: " + quoteCell(unit) + " and " + quoteCell(cell) + " in " +
                              columnName(column));
      }
      unit = cell;
    }
    recording_.sourceUnits = std::string(unit);
    unitsPerMetre_ = *unitsPerMetre(unit);
  }

  /// Data rows until a blank line or the end of the file.
  void readFrames() {
    const std::size_t firstRow = title_ + 5;
    std::size_t endRow = firstRow;
    while (endRow < lines_.size() && !isBlank(lines_[endRow].text)) ++endRow;
    if (endRow == firstRow) fail(lineNumber(firstRow), "no frames after the units row");

    const std::size_t columns = 3 * markerCount_;
    // Row-major while reading: filling skipped frames appends rows cheaply. The reservation
    // is capped by the bytes of the rows (a value takes at least its delimiter), so short,
    // truncated rows under a very wide header cannot make it huge.
    std::size_t rowBytes = 0;
    for (std::size_t row = firstRow; row < endRow; ++row) rowBytes += lines_[row].text.size() + 1;
    values_.reserve(std::min((endRow - firstRow) * columns, rowBytes));
    for (std::size_t row = firstRow; row < endRow; ++row) readRow(lines_[row]);
    reportPartialSamples();

    const auto frames = static_cast<Eigen::Index>(values_.size() / columns);
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    recording_.positions_m =
        Eigen::Map<const RowMajor>(values_.data(), frames, static_cast<Eigen::Index>(columns));
  }

  void readRow(const TextLine& line) {
    const auto fields = fieldsOf(line);
    if (fields.size() < tableWidth_) {
      fail(line.number, "truncated row: " + std::to_string(fields.size()) + " fields, " +
                            std::to_string(tableWidth_) + " expected");
    }
    for (std::size_t column = tableWidth_; column < fields.size(); ++column) {
      if (!trimCell(fields[column]).empty()) {
        fail(line.number, "unexpected value " + quoteCell(trimCell(fields[column])) + " in " +
                              columnName(column) + ", after the last marker");
      }
    }
    advanceFrame(line, cellAt(fields, 0));

    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t marker = 0; marker < markerCount_; ++marker) {
      double coordinates[3];
      int present = 0;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const std::size_t column = kLeadingColumns + 3 * marker + axis;
        coordinates[axis] = readCoordinate(line, column, cellAt(fields, column));
        present += std::isnan(coordinates[axis]) ? 0 : 1;
      }
      if (present > 0 && present < 3) notePartialSample(line.number, marker);
      for (double coordinate : coordinates) values_.push_back(present == 3 ? coordinate : nan);
    }
  }

  /// Checks the frame number against the previous one; skipped frames become gap rows.
  void advanceFrame(const TextLine& line, std::string_view cell) {
    const Cell number = parseCell(cell);
    const bool isInteger = number.kind == CellKind::Number &&
                           std::floor(number.value) == number.value &&
                           std::fabs(number.value) <= std::numeric_limits<int>::max();
    if (!isInteger) {
      fail(line.number, "the frame number " + quoteCell(cell) + " is not an integer");
    }
    const auto frame = static_cast<std::int64_t>(number.value);
    if (!previousFrame_) {
      recording_.firstFrame = static_cast<int>(frame);
      previousFrame_ = frame;
      return;
    }
    if (frame <= *previousFrame_) {
      fail(line.number, "frame " + std::to_string(frame) + " after frame " +
                            std::to_string(*previousFrame_) + ": frame numbers must increase");
    }
    const std::int64_t missing = frame - *previousFrame_ - 1;
    if (missing > 0) fillMissingFrames(line.number, frame, missing);
    previousFrame_ = frame;
  }

  void fillMissingFrames(std::size_t lineNumber, std::int64_t frame, std::int64_t missing) {
    missingFrames_ += missing;
    const auto markers = static_cast<std::int64_t>(markerCount_);
    if (missingFrames_ > kMaxMissingFrames || missingFrames_ * markers > kMaxMissingSamples) {
      fail(lineNumber, "frame numbers jump from " + std::to_string(*previousFrame_) + " to " +
                           std::to_string(frame) + ": too many missing frames to fill with gaps");
    }
    values_.resize(values_.size() + static_cast<std::size_t>(missing) * 3 * markerCount_,
                   std::numeric_limits<double>::quiet_NaN());
    recording_.provenance.warn(std::to_string(missing) + " frame(s) missing before frame " +
                                   std::to_string(frame) + ", filled with gaps",
                               lineNumber);
  }

  /// The coordinate in metres, NaN for an empty cell; throws for anything else.
  double readCoordinate(const TextLine& line, std::size_t column, std::string_view cell) const {
    const Cell value = parseCell(cell);
    if (value.kind == CellKind::Missing) return value.value;
    if (value.kind == CellKind::Invalid) {
      const bool decimalComma = delimiter_ != ',' && cell.find(',') != std::string_view::npos;
      fail(line.number, quoteCell(cell) + " is not a number (" + columnName(column) + ")" +
                            (decimalComma ? "; the decimal separator must be '.'" : ""));
    }
    const double metres = value.value / unitsPerMetre_;
    if (!(std::fabs(metres * 1000.0) <= kMaxCoordinate_mm)) {
      fail(line.number, "implausible coordinate " + quoteCell(cell) + " in " + columnName(column) +
                            ": more than 1 km from the origin");
    }
    return metres;
  }

  void notePartialSample(std::size_t lineNumber, std::size_t marker) {
    if (partialSamples_++ == 0) {
      firstPartialLine_ = lineNumber;
      firstPartialMarker_ = marker;
    }
  }

  /// One warning for all samples with only some of X, Y, Z: there can be thousands.
  void reportPartialSamples() {
    if (partialSamples_ == 0) return;
    recording_.provenance.warn(
        std::to_string(partialSamples_) +
            " sample(s) with only one or two of X, Y, Z read as gaps (the first: marker " +
            quoteCell(recording_.names[firstPartialMarker_]) + ")",
        firstPartialLine_);
  }

  const std::vector<TextLine>& lines_;
  const std::size_t title_;
  const std::string& source_;
  char delimiter_ = ',';
  std::size_t markerCount_ = 0;
  std::size_t tableWidth_ = 0;
  double unitsPerMetre_ = 1.0;
  std::optional<std::int64_t> previousFrame_;
  std::int64_t missingFrames_ = 0;
  std::size_t partialSamples_ = 0;
  std::size_t firstPartialLine_ = 0;
  std::size_t firstPartialMarker_ = 0;
  std::vector<double> values_;  // frames x (3 * markers), row-major, metres
  MarkerRecording recording_;
};

}  // namespace

MarkerRecording readViconCsv(std::string_view content, const std::string& source) {
  const std::vector<TextLine> lines = splitLines(content);
  const std::size_t title = findSectionTitle(lines, source);
  return TrajectoriesReader(lines, title, source).read();
}

}  // namespace puttkin::io
