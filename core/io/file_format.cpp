#include "core/io/file_format.h"

#include <algorithm>
#include <cctype>

#include "core/io/marker_readers.h"
#include "core/io/read_error.h"
#include "core/io/text.h"

namespace puttkin::io {
namespace {

// Detection looks at the head of the file only, so that a 1-GB file is classified at once.
constexpr std::size_t kDetectionBytes = 16 * 1024;
constexpr std::size_t kDetectionLines = 40;

std::string lowerCase(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

bool contains(std::string_view text, std::string_view word) {
  return text.find(word) != std::string_view::npos;
}

// "Trajectories,,,," and "Trajectories" both name a Nexus section.
bool isNexusSectionTitle(std::string_view line) {
  while (!line.empty() && (line.back() == ',' || line.back() == ' ')) line.remove_suffix(1);
  return line == "Trajectories" || line == "Devices" || line == "Joints" ||
         line == "Model Outputs" || line == "Segments";
}

// "DOT identifier:,D4:22:CD:00:03:20": a DOT metadata line.
bool isKeyValueLine(std::string_view line) {
  const std::size_t colonComma = line.find(":,");
  return colonComma != std::string_view::npos && colonComma > 0 && line.find(',') == colonComma + 1;
}

bool isNumericRow(std::string_view line) {
  const auto fields = splitWhitespace(line);
  const std::string_view firstField =
      fields.empty() ? std::string_view() : splitFields(fields.front(), ',').front();
  return !fields.empty() &&
         parseCell(splitFields(firstField, ';').front()).kind == CellKind::Number;
}

bool looksLikeC3d(std::string_view content) {
  // Byte 2 of every C3D file is the key 0x50; byte 1 points at the parameter block, a
  // small block number, which no text format starts with.
  if (content.size() < 2) return false;
  const auto parameterBlock = static_cast<unsigned char>(content[0]);
  return static_cast<unsigned char>(content[1]) == 0x50 && parameterBlock >= 1 &&
         parameterBlock < 0x20;
}

}  // namespace

const char* formatId(FileFormat format) {
  switch (format) {
    case FileFormat::XsensMtManager: return "xsens-mt-manager";
    case FileFormat::XsensDot: return "xsens-dot-csv";
    case FileFormat::NumericTable: return "numeric-table";
    case FileFormat::ViconNexusCsv: return "vicon-nexus-csv";
    case FileFormat::C3d: return "c3d";
    case FileFormat::Unknown: break;
  }
  return "unknown";
}

bool isImuFormat(FileFormat format) {
  return format == FileFormat::XsensMtManager || format == FileFormat::XsensDot ||
         format == FileFormat::NumericTable;
}

bool isMarkerFormat(FileFormat format) {
  return format == FileFormat::ViconNexusCsv || format == FileFormat::C3d;
}

FileFormat detectFormat(std::string_view content) {
  if (looksLikeC3d(content)) return FileFormat::C3d;
  const auto lines = splitLines(content.substr(0, kDetectionBytes));
  bool sawKeyValue = false;
  std::size_t examined = 0;
  for (const TextLine& line : lines) {
    const std::string_view text = trimCell(line.text);
    if (text.empty()) continue;
    if (++examined > kDetectionLines) break;
    if (text.substr(0, 2) == "//") return FileFormat::XsensMtManager;
    if (isNexusSectionTitle(text)) return FileFormat::ViconNexusCsv;
    if (text == "sep=," || text == "sep=;") {
      sawKeyValue = true;
      continue;
    }
    if (isKeyValueLine(text)) {
      sawKeyValue = true;
      continue;
    }
    const std::string lower = lowerCase(text);
    if (contains(lower, "packetcounter") || contains(lower, "sampletimefine")) {
      return sawKeyValue ? FileFormat::XsensDot : FileFormat::XsensMtManager;
    }
    if (isNumericRow(text)) return FileFormat::NumericTable;
    if ((contains(lower, "acc") || contains(lower, "gyr")) && contains(lower, "time")) {
      return FileFormat::NumericTable;
    }
    return FileFormat::Unknown;
  }
  return FileFormat::Unknown;
}

Recording readRecording(std::string_view content, const std::string& source,
                        const ImuReadOptions& options) {
  switch (detectFormat(content)) {
    case FileFormat::XsensMtManager: return readXsensMtManager(content, source, options);
    case FileFormat::XsensDot: return readXsensDot(content, source, options);
    case FileFormat::NumericTable: return readNumericImuTable(content, source, options);
    case FileFormat::ViconNexusCsv: return readViconCsv(content, source);
    case FileFormat::C3d: return readC3d(content, source);
    case FileFormat::Unknown: break;
  }
  if (content.empty()) throw ReadError::atLine(source, 0, "the file is empty");
  throw ReadError::atLine(source, 0,
                          "unrecognised format (not an Xsens MT Manager or DOT export, a "
                          "numeric IMU table, a Vicon Nexus CSV or a C3D file)");
}

Recording readRecordingFile(const std::string& path, const ImuReadOptions& options) {
  return readRecording(readFileBytes(path), path, options);
}

ImuRecording readImuFile(const std::string& path, const ImuReadOptions& options) {
  Recording recording = readRecordingFile(path, options);
  if (auto* imu = std::get_if<ImuRecording>(&recording)) return std::move(*imu);
  throw ReadError::atLine(path, 0, "this is a marker recording, not an IMU recording");
}

MarkerRecording readMarkerFile(const std::string& path) {
  Recording recording = readRecordingFile(path);
  if (auto* markers = std::get_if<MarkerRecording>(&recording)) return std::move(*markers);
  throw ReadError::atLine(path, 0, "this is an IMU recording, not a marker recording");
}

}  // namespace puttkin::io
