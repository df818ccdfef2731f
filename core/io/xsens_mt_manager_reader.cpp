// Xsens MT Manager text export. Layout: a header of `//` comment lines (4.x: about 5 lines,
// one of them `// Update Rate: 100.0Hz`; 2019.2 and later: about 12 lines with the
// version, DeviceId and `// Coordinate system: ENU`, but no rate), then one row of column
// names, then data rows. The delimiter is whatever the header row uses (tab, comma,
// semicolon or a single space; empty fields are kept). Every `// Key: value` line is kept
// in metadata. The table itself is read by readXsensTable (imu_timebase.h), shared with the
// DOT reader; SampleTimeFine counts 0.1 ms ticks and gyroscope columns are in rad/s.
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

constexpr XsensFlavor kMtManagerFlavor{"xsens-mt-manager", 1.0, kMtManagerTickRate_hz,
                                       "Update Rate"};

bool isCommentLine(std::string_view text) {
  return trimCell(text).substr(0, 2) == "//";
}

/// Keeps `// Key: value` in metadata (section titles such as "// Device information:"
/// have no value and are skipped); returns the rate when the key is "Update Rate".
std::optional<double> takeCommentLine(const TextLine& line, ImuRecording& recording) {
  std::string_view text = trimCell(line.text).substr(2);
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const std::string key(trimCell(text.substr(0, colon)));
  const std::string_view value = trimCell(text.substr(colon + 1));
  if (key.empty() || value.empty()) return std::nullopt;
  recording.metadata[key] = std::string(value);
  if (key != "Update Rate") return std::nullopt;
  const std::optional<double> rate = parseRateText(value);
  if (!rate) {
    recording.provenance.warn("Update Rate " + quoteCell(value) + " is not a rate: ignored",
                              line.number);
  }
  return rate;
}

}  // namespace

ImuRecording readXsensMtManager(std::string_view content, const std::string& source,
                                const ImuReadOptions& options) {
  const std::vector<TextLine> lines = splitLines(content);
  ImuRecording recording;
  recording.provenance.file = source;
  recording.provenance.format = kMtManagerFlavor.formatId;

  std::optional<double> headerRate_hz;
  bool sawComment = false;
  std::size_t headerIndex = 0;
  while (headerIndex < lines.size() &&
         (isBlankLine(lines[headerIndex].text) || isCommentLine(lines[headerIndex].text))) {
    const TextLine& line = lines[headerIndex++];
    if (isBlankLine(line.text)) continue;
    sawComment = true;
    if (const std::optional<double> rate = takeCommentLine(line, recording)) {
      headerRate_hz = rate;
    }
  }
  if (headerIndex == lines.size()) {
    throw ReadError::atLine(
        source, sawComment ? lines.back().number : 0,
        sawComment ? "no header row of column names after the // lines" : "empty file");
  }
  const TextLine& header = lines[headerIndex];
  return readXsensTable(lines, headerIndex, detectDelimiter(header.text),
                        endsWithLineTerminator(content), kMtManagerFlavor, std::move(recording),
                        headerRate_hz, options);
}

}  // namespace puttkin::io
