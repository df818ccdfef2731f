#include <algorithm>
#include <cmath>

#include "core/data/imu_recording.h"
#include "core/data/marker_recording.h"

namespace puttkin {

const char* toString(RateSource source) {
  switch (source) {
    case RateSource::SampleTimeFine: return "SampleTimeFine";
    case RateSource::TimeColumn: return "time column";
    case RateSource::FileHeader: return "file header";
    case RateSource::User: return "user";
  }
  return "unknown";
}

std::size_t ImuRecording::interpolatedCount() const {
  return static_cast<std::size_t>(std::count(interpolated.begin(), interpolated.end(), true));
}

bool MarkerRecording::isGap(std::size_t frame, std::size_t marker) const {
  return std::isnan(
      positions_m(static_cast<Eigen::Index>(frame), static_cast<Eigen::Index>(3 * marker)));
}

std::size_t MarkerRecording::gapCount() const {
  std::size_t gaps = 0;
  for (std::size_t f = 0; f < frameCount(); ++f)
    for (std::size_t m = 0; m < markerCount(); ++m) gaps += isGap(f, m) ? 1 : 0;
  return gaps;
}

std::optional<std::size_t> MarkerRecording::indexOf(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names.begin());
}

}  // namespace puttkin
