// Xsens/Movella DOT CSV export. Layout: an optional `sep=,` line (the delimiter), lines of
// `Key:,value` metadata (DeviceTag, FirmwareVersion, OutputRate, FilterProfile, ...) mixed
// with a copyright line and blank lines, then the header row (the first row naming
// PacketCounter or SampleTimeFine), then data rows. The columns depend on the measurement
// mode: Acc_* (m/s^2), Gyr_* (deg/s, converted to rad/s), Quat_W..Z, Euler_X..Z (deg),
// FreeAcc_* (not used: gravity removed, global frame). SampleTimeFine counts microseconds.
// The table is read by readXsensTable (imu_timebase.h), shared with the MT Manager reader.
// Its row-length policy applies: a cut-off last line of a file without final newline is
// dropped with a warning, any other short or long row is an error.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/io/imu_readers.h"
#include "core/io/imu_timebase.h"
#include "core/io/read_error.h"
#include "core/io/text.h"

namespace puttkin::io {
namespace {

constexpr XsensFlavor kDotFlavor{"xsens-dot-csv", kDegToRad, kDotTickRate_hz, "OutputRate"};

bool namesAClockColumn(const std::vector<std::string_view>& fields) {
  for (std::string_view field : fields) {
    const std::string_view name = trimCell(field);
    if (name == "PacketCounter" || name == "SampleTimeFine") return true;
  }
  return false;
}

std::string withoutSpaces(std::string_view text) {
  std::string result;
  for (char c : text) {
    if (c != ' ') result += c;
  }
  return result;
}

/// Keeps a `Key:,value` line in metadata; returns the rate when the key is OutputRate.
/// Other preamble lines (copyright, blank) carry nothing to keep.
std::optional<double> takeMetadataLine(const TextLine& line,
                                       const std::vector<std::string_view>& fields,
                                       ImuRecording& recording) {
  const std::string_view first = trimCell(fields.front());
  if (first.size() < 2 || first.back() != ':') return std::nullopt;
  const std::string key(trimCell(first.substr(0, first.size() - 1)));
  const std::string_view value = fields.size() > 1 ? trimCell(fields[1]) : std::string_view();
  recording.metadata[key] = std::string(value);
  if (withoutSpaces(key) != "OutputRate") return std::nullopt;
  const std::optional<double> rate = parseRateText(value);
  if (!rate) {
    recording.provenance.warn("OutputRate " + quoteCell(value) + " is not a rate: ignored",
                              line.number);
  }
  return rate;
}

}  // namespace

ImuRecording readXsensDot(std::string_view content, const std::string& source,
                          const ImuReadOptions& options) {
  const std::vector<TextLine> lines = splitLines(content);
  ImuRecording recording;
  recording.provenance.file = source;
  recording.provenance.format = kDotFlavor.formatId;

  char statedDelimiter = '\0';
  std::optional<double> headerRate_hz;
  bool sawContent = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view text = trimCell(lines[i].text);
    if (text.empty()) continue;
    sawContent = true;
    if (text.size() == 5 && text.substr(0, 4) == "sep=") {
      statedDelimiter = text[4];
      continue;
    }
    const char delimiter = statedDelimiter != '\0' ? statedDelimiter : detectDelimiter(text);
    const std::vector<std::string_view> fields = splitFields(lines[i].text, delimiter);
    if (namesAClockColumn(fields)) {
      return readXsensTable(lines, i, delimiter, endsWithLineTerminator(content), kDotFlavor,
                            std::move(recording), headerRate_hz, options);
    }
    if (const std::optional<double> rate = takeMetadataLine(lines[i], fields, recording)) {
      headerRate_hz = rate;
    }
  }
  throw ReadError::atLine(
      source, 0,
      sawContent ? "no header row naming PacketCounter or SampleTimeFine" : "empty file");
}

}  // namespace puttkin::io
