#include <cmath>
#include <cstdint>

#include "core/io/atomic_file.h"
#include "core/io/csv_table_writer.h"
#include "core/io/marker_writers.h"
#include "core/io/text.h"

namespace puttkin::io {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;
// The rate is written exactly (17 digits always round-trip; 100 is still "100").
constexpr int kExactDigits = 17;

void checkWritable(const MarkerRecording& markers) {
  if (!(markers.rate_hz > 0.0) || !std::isfinite(markers.rate_hz)) {
    throw WriteError({}, "the rate is not a positive finite number of Hz");
  }
  if (static_cast<std::size_t>(markers.positions_m.cols()) != 3 * markers.markerCount()) {
    throw WriteError({}, "positions have " + std::to_string(markers.positions_m.cols()) +
                             " columns for " + std::to_string(markers.markerCount()) +
                             " markers (3 per marker expected)");
  }
  for (const std::string& name : markers.names) {
    const bool representable =
        !name.empty() && name.find_first_of(",\r\n") == std::string::npos && trimCell(name) == name;
    if (!representable) {
      throw WriteError({},
                       "marker name " + quoteCell(name) + " cannot be written to a Vicon CSV file");
    }
  }
  if (markers.positions_m.array().isInf().any()) {
    throw WriteError({}, "an infinite coordinate cannot be written to a Vicon CSV file");
  }
}

/// "prefix" then `suffix` once per marker, e.g. ",,mm,mm,mm..." or "Frame,Sub Frame,X,Y,Z...".
void appendPerMarker(std::string& out, const char* prefix, const char* suffix,
                     std::size_t markerCount) {
  out += prefix;
  for (std::size_t m = 0; m < markerCount; ++m) out += suffix;
  out += '\n';
}

}  // namespace

std::string writeViconCsv(const MarkerRecording& markers, int significantDigits) {
  if (significantDigits < 1 || significantDigits > 17) {
    throw WriteError("", "significant digits must be 1 to 17");
  }
  checkWritable(markers);
  const std::size_t markerCount = markers.markerCount();
  std::string out;
  // About 10 characters per coordinate: one allocation for typical recordings.
  out.reserve(64 + 30 * markerCount * (markers.frameCount() + 4));

  out += "Trajectories\n";
  out += formatNumber(markers.rate_hz, kExactDigits) + '\n';
  out += ",";
  for (const std::string& name : markers.names) out += "," + name + ",,";
  out += '\n';
  appendPerMarker(out, "Frame,Sub Frame", ",X,Y,Z", markerCount);
  appendPerMarker(out, ",", ",mm,mm,mm", markerCount);

  for (std::size_t frame = 0; frame < markers.frameCount(); ++frame) {
    out += std::to_string(std::int64_t{markers.firstFrame} + static_cast<std::int64_t>(frame));
    out += ",0";
    for (std::size_t marker = 0; marker < markerCount; ++marker) {
      const Eigen::Vector3d position = markers.position(frame, marker);
      const bool gap = position.array().isNaN().any();
      for (int axis = 0; axis < 3; ++axis) {
        out += ',';
        if (!gap) out += formatNumber(position[axis] * kMillimetresPerMetre, significantDigits);
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace puttkin::io
