#include "core/io/recording_summary.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace puttkin::io {
namespace {

std::vector<std::string> describeWarnings(const Provenance& provenance) {
  std::vector<std::string> lines;
  for (const ReadWarning& warning : provenance.warnings) {
    std::string where;
    if (warning.line > 0) where = "line " + std::to_string(warning.line) + ": ";
    if (warning.byteOffset != ReadWarning::kNoOffset) {
      where = "byte " + std::to_string(warning.byteOffset) + ": ";
    }
    lines.push_back(where + warning.message);
  }
  return lines;
}

std::size_t countNanRows(const Eigen::MatrixX3d& samples) {
  std::size_t count = 0;
  for (Eigen::Index row = 0; row < samples.rows(); ++row) {
    count += samples.row(row).array().isNaN().any() ? 1 : 0;
  }
  return count;
}

RecordingSummary summarizeImu(const ImuRecording& imu) {
  RecordingSummary summary;
  summary.kind = "imu";
  summary.rate_hz = imu.rate_hz;
  summary.rateSource = toString(imu.rateSource);
  summary.sampleCount = imu.size();
  summary.duration_s = imu.duration_s();
  const auto note = [&summary](bool present, const char* name) {
    (present ? summary.channels : summary.missing).emplace_back(name);
  };
  note(imu.hasAcc, "accelerometer");
  note(imu.hasGyro, "gyroscope");
  if (imu.hasOrientation) summary.channels.emplace_back("orientation");  // optional: not missing
  if (imu.hasAcc) summary.gapCount += countNanRows(imu.acc_m_s2);
  if (imu.hasGyro) summary.gapCount += countNanRows(imu.gyro_rad_s);
  for (const PacketGap& gap : imu.gaps) summary.droppedPackets += gap.missingCount;
  return summary;
}

RecordingSummary summarizeMarkers(const MarkerRecording& markers) {
  RecordingSummary summary;
  summary.kind = "markers";
  summary.rate_hz = markers.rate_hz;
  summary.sampleCount = markers.frameCount();
  summary.duration_s = markers.duration_s();
  summary.channels = markers.names;
  summary.gapCount = markers.gapCount();
  summary.units = markers.sourceUnits;
  return summary;
}

}  // namespace

RecordingSummary summarize(const Recording& recording) {
  if (const auto* imu = std::get_if<ImuRecording>(&recording)) {
    RecordingSummary summary = summarizeImu(*imu);
    summary.file = imu->provenance.file;
    summary.format = imu->provenance.format;
    summary.warnings = describeWarnings(imu->provenance);
    return summary;
  }
  const auto& markers = std::get<MarkerRecording>(recording);
  RecordingSummary summary = summarizeMarkers(markers);
  summary.file = markers.provenance.file;
  summary.format = markers.provenance.format;
  summary.warnings = describeWarnings(markers.provenance);
  return summary;
}

std::string toJson(const RecordingSummary& summary) {
  nlohmann::ordered_json json;
  json["schema"] = "puttkin-inspect/1";
  json["file"] = summary.file;
  json["format"] = summary.format;
  json["kind"] = summary.kind;
  json["rate_hz"] = summary.rate_hz;
  if (summary.kind == "imu") json["rate_source"] = summary.rateSource;
  json[summary.kind == "imu" ? "samples" : "frames"] = summary.sampleCount;
  json["duration_s"] = summary.duration_s;
  json[summary.kind == "imu" ? "channels" : "markers"] = summary.channels;
  if (summary.kind == "imu") {
    json["missing"] = summary.missing;
    json["nan_samples"] = summary.gapCount;
    json["dropped_packets"] = summary.droppedPackets;
  } else {
    json["gaps"] = summary.gapCount;
    json["units"] = summary.units;
  }
  json["warnings"] = summary.warnings;
  // Names and warnings come from the file and may be in any encoding: replace what is not
  // UTF-8 rather than fail on it.
  return json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string toText(const RecordingSummary& summary) {
  std::ostringstream text;
  text.imbue(std::locale::classic());
  const bool imu = summary.kind == "imu";
  text << "file:      " << summary.file << '\n'
       << "format:    " << summary.format << " (" << (imu ? "IMU" : "markers") << ")\n"
       << "rate:      " << summary.rate_hz << " Hz";
  if (imu) text << " (from " << summary.rateSource << ")";
  text << '\n'
       << (imu ? "samples:   " : "frames:    ") << summary.sampleCount << '\n'
       << "duration:  " << summary.duration_s << " s\n"
       << (imu ? "channels:  " : "markers:   ");
  for (std::size_t i = 0; i < summary.channels.size(); ++i) {
    text << (i ? ", " : "") << summary.channels[i];
  }
  text << '\n';
  if (imu) {
    if (!summary.missing.empty()) {
      text << "missing:   ";
      for (std::size_t i = 0; i < summary.missing.size(); ++i) {
        text << (i ? ", " : "") << summary.missing[i];
      }
      text << '\n';
    }
    text << "NaN rows:  " << summary.gapCount << '\n'
         << "dropped:   " << summary.droppedPackets << " packets\n";
  } else {
    text << "gaps:      " << summary.gapCount << " marker-frames\n"
         << "units:     " << summary.units << " (converted to m)\n";
  }
  text << "warnings:  " << summary.warnings.size() << '\n';
  for (const std::string& warning : summary.warnings) text << "  - " << warning << '\n';
  return text.str();
}

}  // namespace puttkin::io
