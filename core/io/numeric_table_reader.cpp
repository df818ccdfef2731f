// Plain numeric IMU tables, in two layouts:
// - no header: N x 7 numbers per row (time s, acc xyz m/s^2, gyro xyz rad/s), separated by
//   spaces/tabs (runs of them), commas or semicolons: the thesis' own layout;
// - a header row naming the columns, case-insensitive: time / t / time_s / timestamp,
//   acc_x / accel_x / accelerometer_x ..., gyr_x / gyro_x / gyroscope_x ...; spaces and
//   dashes count as underscores ("Gyroscope X"). A unit in brackets or parentheses is
//   honoured: `gyr_x[deg/s]`, `Accelerometer X (g)`, `time[ms]`, `time (us)`; without one
//   the column is taken as SI. Other columns (magnetometer, ...) are ignored.
// Blank lines and lines starting with '#' or '%' before the table are skipped. The rate
// comes from the time column (median step); time is made 0-based and must increase. Rows
// are parsed by parseTableRows (imu_timebase.h), whose row-length policy applies: a cut-off
// last line of a file without final newline is dropped with a warning, any other short or
// long row is an error.

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/imu_readers.h"
#include "core/io/imu_timebase.h"
#include "core/io/read_error.h"
#include "core/io/text.h"

namespace puttkin::io {
namespace {

constexpr double kStandardGravity_m_s2 = 9.80665;
constexpr std::size_t kHeaderlessColumns = 7;
constexpr ImuColumn kHeaderlessLayout[kHeaderlessColumns] = {
    ImuColumn::Time, ImuColumn::AccX, ImuColumn::AccY, ImuColumn::AccZ,
    ImuColumn::GyrX, ImuColumn::GyrY, ImuColumn::GyrZ};
/// Names of those columns in messages ("column gyr_y missing").
constexpr const char* kCanonicalNames[kHeaderlessColumns] = {"time",  "acc_x", "acc_y", "acc_z",
                                                             "gyr_x", "gyr_y", "gyr_z"};

bool isSkippedLine(std::string_view text) {
  const std::string_view trimmed = trimCell(text);
  return trimmed.empty() || trimmed.front() == '#' || trimmed.front() == '%';
}

std::string lowerAscii(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return lower;
}

void replaceAll(std::string& text, std::string_view from, std::string_view to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

/// "Gyroscope X (deg/s)" -> name "gyroscope_x", unit "deg/s"; "gyr_x[deg/s]" alike.
struct NameAndUnit {
  std::string name;
  std::string unit;  ///< lower case, no spaces, UTF-8 symbols spelled out; empty if none
};
NameAndUnit splitNameAndUnit(std::string_view header) {
  std::string text = lowerAscii(trimCell(header));
  NameAndUnit result;
  const char close = text.empty() ? '\0' : text.back();
  const std::size_t open = close == ']'   ? text.rfind('[')
                           : close == ')' ? text.rfind('(')
                                          : std::string::npos;
  if (open != std::string::npos) {
    result.unit = text.substr(open + 1, text.size() - open - 2);
    text.resize(open);
  }
  replaceAll(result.unit, " ", "");
  replaceAll(result.unit, "\xC2\xB2", "^2");   // superscript two
  replaceAll(result.unit, "\xC2\xB0", "deg");  // degree sign
  replaceAll(result.unit, "\xC2\xB5", "u");    // micro sign
  replaceAll(result.unit, "\xCE\xBC", "u");    // Greek mu
  for (char c : text) {
    const char mapped = (c == ' ' || c == '-' || c == '\t') ? '_' : c;
    if (mapped == '_' && (result.name.empty() || result.name.back() == '_')) continue;
    result.name += mapped;
  }
  if (!result.name.empty() && result.name.back() == '_') result.name.pop_back();
  return result;
}

/// The axis column of `name` when it is one of `prefixes` + optional '_' + x/y/z.
std::optional<ImuColumn> axisColumn(std::string_view name,
                                    std::initializer_list<std::string_view> prefixes,
                                    ImuColumn first) {
  for (std::string_view prefix : prefixes) {
    if (name.substr(0, prefix.size()) != prefix) continue;
    std::string_view rest = name.substr(prefix.size());
    if (!rest.empty() && rest.front() == '_') rest.remove_prefix(1);
    if (rest.size() != 1 || rest[0] < 'x' || rest[0] > 'z') continue;
    return static_cast<ImuColumn>(columnIndex(first) + static_cast<std::size_t>(rest[0] - 'x'));
  }
  return std::nullopt;
}

/// The quantity a header name holds, and the unit its name implies ("time_ms").
struct KnownColumn {
  ImuColumn column;
  std::string impliedUnit;
};
std::optional<KnownColumn> knownColumn(const std::string& name) {
  if (name == "time" || name == "t" || name == "timestamp") return KnownColumn{ImuColumn::Time, ""};
  for (std::string_view unit : {"s", "ms", "us"}) {
    if (name == "time_" + std::string(unit)) return KnownColumn{ImuColumn::Time, std::string(unit)};
  }
  // Longer prefixes first, so that "accelerometer_x" is not read as "acc" + "elerometer_x".
  if (auto acc =
          axisColumn(name, {"accelerometer", "acceleration", "accel", "acc"}, ImuColumn::AccX)) {
    return KnownColumn{*acc, ""};
  }
  if (auto gyro = axisColumn(name, {"gyroscope", "gyro", "gyr"}, ImuColumn::GyrX)) {
    return KnownColumn{*gyro, ""};
  }
  return std::nullopt;
}

/// Factor from `unit` to SI for `column`; nullopt when the unit is not one we know.
std::optional<double> unitToSi(ImuColumn column, const std::string& unit) {
  auto isAny = [&unit](std::initializer_list<std::string_view> names) {
    for (std::string_view name : names) {
      if (unit == name) return true;
    }
    return false;
  };
  if (unit.empty()) return 1.0;
  if (column == ImuColumn::Time) {
    if (isAny({"s", "sec", "second", "seconds"})) return 1.0;
    if (isAny({"ms", "msec"})) return 1e-3;
    if (isAny({"us", "usec"})) return 1e-6;
    if (unit == "ns") return 1e-9;
    return std::nullopt;
  }
  if (columnIndex(column) < columnIndex(ImuColumn::GyrX)) {
    if (isAny({"m/s^2", "m/s2", "m/s/s", "ms^-2", "m*s^-2", "m.s^-2"})) return 1.0;
    if (unit == "g") return kStandardGravity_m_s2;
    if (unit == "mg") return kStandardGravity_m_s2 * 1e-3;
    return std::nullopt;
  }
  if (isAny({"rad/s", "rads^-1", "rad*s^-1", "rad.s^-1"})) return 1.0;
  if (isAny({"deg/s", "dps", "degree/s", "degrees/s", "degs^-1"})) return kDegToRad;
  return std::nullopt;
}

const char* expectedUnits(ImuColumn column) {
  if (column == ImuColumn::Time) return "s, ms, us or ns";
  if (columnIndex(column) < columnIndex(ImuColumn::GyrX)) return "m/s^2, g or mg";
  return "rad/s or deg/s";
}

bool isNumericRow(const std::vector<std::string_view>& fields) {
  bool sawNumber = false;
  for (std::string_view field : fields) {
    const CellKind kind = parseCell(field).kind;
    if (kind == CellKind::Invalid) return false;
    sawNumber = sawNumber || kind == CellKind::Number;
  }
  return sawNumber;
}

void mapHeaderRow(ImuTableHeader& header, const std::vector<std::string_view>& fields,
                  const std::string& file) {
  header.fieldCount = headerFieldCount(fields);
  for (std::size_t j = 0; j < header.fieldCount; ++j) {
    const std::string_view text = trimCell(fields[j]);
    const NameAndUnit parts = splitNameAndUnit(text);
    const std::optional<KnownColumn> known = knownColumn(parts.name);
    if (!known) continue;
    const std::string& unit = parts.unit.empty() ? known->impliedUnit : parts.unit;
    const std::optional<double> toSi = unitToSi(known->column, unit);
    if (!toSi) {
      throw ReadError::atLine(file, header.line,
                              "unit " + quoteCell(unit) + " of column " + std::string(text) +
                                  " is not known (expected " + expectedUnits(known->column) + ")");
    }
    assignColumn(header, known->column, j, text, file);
    header.toSi[columnIndex(known->column)] = *toSi;
  }
}

}  // namespace

ImuRecording readNumericImuTable(std::string_view content, const std::string& source,
                                 const ImuReadOptions& options) {
  const std::vector<TextLine> lines = splitLines(content);
  ImuRecording recording;
  recording.provenance.file = source;
  recording.provenance.format = "numeric-table";

  std::size_t first = 0;
  while (first < lines.size() && isSkippedLine(lines[first].text)) ++first;
  if (first == lines.size()) throw ReadError::atLine(source, 0, "empty file");

  const TextLine& firstLine = lines[first];
  ImuTableHeader header;
  header.line = firstLine.number;
  header.delimiter = detectDelimiter(firstLine.text);
  // Aligned numbers are separated by runs of blanks. A headed tab-separated table may have
  // empty cells, so there only a space delimiter is split at runs (see below).
  header.collapseWhitespace = header.delimiter == ' ' || header.delimiter == '\t';
  std::vector<std::string_view> fields = splitRow(firstLine.text, header);
  std::size_t firstRow = first;
  if (isNumericRow(fields)) {
    if (fields.size() != kHeaderlessColumns) {
      throw ReadError::atLine(source, firstLine.number,
                              "a table without header row needs 7 columns (time, acc x y z, "
                              "gyro x y z); this row has " +
                                  std::to_string(fields.size()));
    }
    header.fieldCount = kHeaderlessColumns;
    for (std::size_t j = 0; j < kHeaderlessColumns; ++j) {
      assignColumn(header, kHeaderlessLayout[j], j, kCanonicalNames[j], source);
    }
  } else {
    header.collapseWhitespace = header.delimiter == ' ';
    fields = splitRow(firstLine.text, header);
    mapHeaderRow(header, fields, source);
    firstRow = first + 1;
  }
  for (std::size_t j = 0; j < kHeaderlessColumns; ++j) {
    std::string& name = header.names[columnIndex(kHeaderlessLayout[j])];
    if (name.empty()) name = kCanonicalNames[j];
  }
  requireCompleteGroups(header, source);

  const ImuTableRows rows = parseTableRows(lines, firstRow, header, endsWithLineTerminator(content),
                                           recording.provenance);
  assembleImuData(header, rows, false, recording);
  applyTimeColumn(recording, rows.values[columnIndex(ImuColumn::Time)], rows.lines, options);
  return recording;
}

}  // namespace puttkin::io
