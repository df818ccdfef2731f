#include "core/estimation/phase_segmentation.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

namespace puttkin::estimation {
namespace {

/// Two decimals at most, one at least: "1.0", "0.4", "0.25".
std::string formatShort(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  std::string formatted(text);
  if (formatted.back() == '0') formatted.pop_back();
  return formatted;
}

void requireAlignedRecordings(const ImuRecording& shaft, const ImuRecording& head) {
  if (!shaft.hasGyro || !head.hasGyro || !head.hasAcc) {
    throw std::invalid_argument(
        "phase segmentation: needs the gyroscope of both IMUs and the head's accelerometer");
  }
  if (shaft.size() < 2 || shaft.size() != head.size() ||
      static_cast<std::size_t>(shaft.gyro_rad_s.rows()) != shaft.size() ||
      static_cast<std::size_t>(head.gyro_rad_s.rows()) != head.size() ||
      static_cast<std::size_t>(head.acc_m_s2.rows()) != head.size()) {
    throw std::invalid_argument(
        "phase segmentation: the recordings must hold the same number "
        "(>= 2) of samples; shaft " +
        std::to_string(shaft.size()) + ", head " + std::to_string(head.size()));
  }
  if (!(std::isfinite(shaft.rate_hz) && shaft.rate_hz > 0.0 &&
        std::abs(head.rate_hz / shaft.rate_hz - 1.0) <= 1e-6)) {
    throw std::invalid_argument("phase segmentation: the recordings must share one rate > 0");
  }
  if (!shaft.gyro_rad_s.allFinite() || !head.gyro_rad_s.allFinite() || !head.acc_m_s2.allFinite()) {
    throw std::invalid_argument("phase segmentation: a recording holds a non-finite value");
  }
}

/// Centred moving mean of |w| over 2 * halfWidth + 1 samples, the window shrunk at the ends.
std::vector<double> movingMeanRate(const Eigen::MatrixX3d& gyro_rad_s, std::size_t halfWidth) {
  const auto count = static_cast<std::size_t>(gyro_rad_s.rows());
  std::vector<double> cumulative(count + 1, 0.0);
  for (std::size_t k = 0; k < count; ++k) {
    cumulative[k + 1] = cumulative[k] + gyro_rad_s.row(static_cast<Eigen::Index>(k)).norm();
  }
  std::vector<double> mean(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t first = k > halfWidth ? k - halfWidth : 0;
    const std::size_t last = std::min(count, k + halfWidth + 1);
    mean[k] = (cumulative[last] - cumulative[first]) / static_cast<double>(last - first);
  }
  return mean;
}

struct Run {
  std::size_t begin = 0, end = 0;
};

std::vector<Run> runsOf(const std::vector<bool>& flags) {
  std::vector<Run> runs;
  for (std::size_t k = 0; k < flags.size(); ++k) {
    if (!flags[k]) continue;
    if (runs.empty() || runs.back().end != k) runs.push_back({k, k});
    runs.back().end = k + 1;
  }
  return runs;
}

class Clock {
 public:
  explicit Clock(const ImuRecording& recording) : recording_(recording) {}
  /// Time of sample k; past the last sample, extrapolated at the rate.
  double at(std::size_t k) const {
    const std::size_t last = recording_.size() - 1;
    if (k <= last) return recording_.time_s[k];
    return recording_.time_s[last] + static_cast<double>(k - last) / recording_.rate_hz;
  }
  std::size_t samples(double duration_s) const {
    return static_cast<std::size_t>(std::lround(duration_s * recording_.rate_hz));
  }
  SampleRange range(std::size_t begin, std::size_t end) const {
    return {begin, end, at(begin), at(end)};
  }

 private:
  const ImuRecording& recording_;
};

enum class Side { BeforeSwing, AfterSwing };

/// The static window next to the swing on `side` of `fastestSample`: the nearest run whose
/// trimmed length reaches the minimum. Throws PhaseError naming the longest one otherwise.
SampleRange staticWindow(const std::vector<Run>& runs, std::size_t fastestSample, Side side,
                         const Clock& clock, const PhaseSegmentationSettings& settings) {
  const std::size_t margin = clock.samples(settings.staticMargin_s);
  std::optional<SampleRange> chosen;
  double longest_s = 0.0;
  const auto consider = [&](const Run& run) {
    const std::size_t length = run.end - run.begin;
    const std::size_t trimmed = length > margin ? length - margin : 0;
    const SampleRange window = side == Side::BeforeSwing
                                   ? clock.range(run.begin, run.begin + trimmed)
                                   : clock.range(run.end - trimmed, run.end);
    longest_s = std::max(longest_s, window.duration_s());
    // The tolerance keeps a window of exactly the minimum in spite of rounding in time_s.
    if (window.duration_s() >= settings.minimumStaticDuration_s - 1e-9) chosen = window;
    return chosen.has_value();
  };
  if (side == Side::BeforeSwing) {
    for (auto run = runs.rbegin(); run != runs.rend(); ++run) {
      if (run->end <= fastestSample && consider(*run)) break;
    }
  } else {
    for (const Run& run : runs) {
      if (run.begin > fastestSample && consider(run)) break;
    }
  }
  if (!chosen) {
    throw PhaseError("no static phase of at least " +
                     formatShort(settings.minimumStaticDuration_s) + " s " +
                     (side == Side::BeforeSwing ? "before" : "after") +
                     " the swing (longest: " + formatShort(longest_s) + " s after trimming " +
                     formatShort(settings.staticMargin_s) + " s next to the swing)");
  }
  return *chosen;
}

std::size_t argMax(const std::vector<double>& values, std::size_t begin, std::size_t end) {
  return static_cast<std::size_t>(
      std::max_element(values.begin() + static_cast<std::ptrdiff_t>(begin),
                       values.begin() + static_cast<std::ptrdiff_t>(end)) -
      values.begin());
}

}  // namespace

PhaseSegmentation segmentPhases(const ImuRecording& shaft, const ImuRecording& head,
                                const PhaseSegmentationSettings& settings) {
  settings::requireValid(phaseSegmentationSettingsSchema(), settings, "phase segmentation");
  requireAlignedRecordings(shaft, head);
  const Clock clock(shaft);
  const std::size_t count = shaft.size();

  const std::size_t halfWidth = clock.samples(0.5 * settings.rateSmoothingWindow_s);
  const std::vector<double> shaftRate = movingMeanRate(shaft.gyro_rad_s, halfWidth);
  const std::vector<double> headRate = movingMeanRate(head.gyro_rad_s, halfWidth);
  const std::size_t fastestSample = argMax(shaftRate, 0, count);
  if (!(shaftRate[fastestSample] > settings.minimumSwingRate_rad_s)) {
    throw PhaseError("no swing: the fastest shaft rate (moving mean over " +
                     formatShort(settings.rateSmoothingWindow_s) + " s) is " +
                     formatShort(shaftRate[fastestSample]) + " rad/s, a swing needs " +
                     formatShort(settings.minimumSwingRate_rad_s) + " rad/s");
  }

  std::vector<bool> isStatic(count);
  for (std::size_t k = 0; k < count; ++k) {
    isStatic[k] = shaftRate[k] < settings.staticRateThreshold_rad_s &&
                  headRate[k] < settings.staticRateThreshold_rad_s;
  }
  const std::vector<Run> runs = runsOf(isStatic);
  PhaseSegmentation result;
  result.staticBefore = staticWindow(runs, fastestSample, Side::BeforeSwing, clock, settings);
  result.staticAfter = staticWindow(runs, fastestSample, Side::AfterSwing, clock, settings);
  result.swing = clock.range(result.staticBefore.end, result.staticAfter.begin);

  // The swing-plane rate. Removing the mean static rate (the gyro offset) keeps the zero
  // crossing at the top from shifting by offset / angular acceleration.
  const Eigen::RowVector3d gyroOffset_rad_s =
      shaft.gyro_rad_s
          .middleRows(static_cast<Eigen::Index>(result.staticBefore.begin),
                      static_cast<Eigen::Index>(result.staticBefore.size()))
          .colwise()
          .mean();
  const Eigen::MatrixX3d swingRate_rad_s =
      shaft.gyro_rad_s
          .middleRows(static_cast<Eigen::Index>(result.swing.begin),
                      static_cast<Eigen::Index>(result.swing.size()))
          .rowwise() -
      gyroOffset_rad_s;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principalAxes(swingRate_rad_s.transpose() *
                                                                     swingRate_rad_s);
  Eigen::Vector3d swingAxis = principalAxes.eigenvectors().col(2);  // largest eigenvalue
  const Eigen::VectorXd projected = swingRate_rad_s * swingAxis;
  if (projected.maxCoeff() < -projected.minCoeff()) swingAxis = -swingAxis;
  result.swingAxis_shaft = swingAxis;
  std::vector<double> forwardRate_rad_s(count, 0.0);
  for (std::size_t k = result.swing.begin; k < result.swing.end; ++k) {
    forwardRate_rad_s[k] =
        (shaft.gyro_rad_s.row(static_cast<Eigen::Index>(k)) - gyroOffset_rad_s).dot(swingAxis);
  }
  const std::size_t fastestForward =
      argMax(forwardRate_rad_s, result.swing.begin, result.swing.end);

  // Top: the last turn from back (<= 0) to forward (> 0) before the fastest forward rate.
  std::optional<std::size_t> lastBack;
  for (std::size_t k = fastestForward; k-- > result.swing.begin;) {
    if (forwardRate_rad_s[k] <= 0.0) {
      lastBack = k;
      break;
    }
  }
  if (!lastBack) {
    throw PhaseError(
        "no top of the backswing: the swing-plane rate does not turn from back "
        "to forward before the fastest forward rate (at " +
        formatShort(clock.at(fastestForward)) + " s)");
  }
  const double back = forwardRate_rad_s[*lastBack], forward = forwardRate_rad_s[*lastBack + 1];
  const double crossingFraction = -back / (forward - back);
  result.top.sample = crossingFraction < 0.5 ? *lastBack : *lastBack + 1;
  result.top.time_s =
      clock.at(*lastBack) + crossingFraction * (clock.at(*lastBack + 1) - clock.at(*lastBack));

  // Impact: onset of the largest jerk of the head near the fastest forward rate.
  const std::size_t searchHalfWidth = clock.samples(settings.impactSearchHalfWidth_s);
  const std::size_t searchBegin =
      std::max(result.top.sample + 1, fastestForward - std::min(fastestForward, searchHalfWidth));
  const std::size_t searchEnd = std::min(result.swing.end, fastestForward + searchHalfWidth + 1);
  std::vector<double> jerk_m_s3(count, 0.0);
  for (std::size_t k = searchBegin; k < searchEnd; ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    jerk_m_s3[k] = (head.acc_m_s2.row(row) - head.acc_m_s2.row(row - 1)).norm() * shaft.rate_hz;
  }
  // The earliest sample within the look-back, not a contiguous run back from the peak: at
  // 100 Hz the ring after the contact aliases into alternating large and small jumps.
  const std::size_t largestJerk = argMax(jerk_m_s3, searchBegin, searchEnd);
  const double onsetJerk_m_s3 = settings.impactOnsetFraction * jerk_m_s3[largestJerk];
  std::size_t impact =
      std::max(searchBegin,
               largestJerk - std::min(largestJerk, clock.samples(settings.impactOnsetLookback_s)));
  while (jerk_m_s3[impact] < onsetJerk_m_s3) ++impact;
  result.impact = {impact, clock.at(impact)};
  return result;
}

bool PhaseOverride::empty() const {
  return std::isnan(addressBegin_s) && std::isnan(swingBegin_s) && std::isnan(top_s) &&
         std::isnan(impact_s) && std::isnan(swingEnd_s) && std::isnan(finishEnd_s);
}

const char* toString(PhaseBoundary boundary) {
  switch (boundary) {
    case PhaseBoundary::AddressBegin: return "address begin";
    case PhaseBoundary::SwingBegin: return "swing begin";
    case PhaseBoundary::Top: return "top";
    case PhaseBoundary::Impact: return "impact";
    case PhaseBoundary::SwingEnd: return "swing end";
    case PhaseBoundary::FinishEnd: return "finish end";
  }
  return "?";
}

namespace {
/// The field of `phaseOverride` (const or not) that holds `boundary`.
template <typename Override>
auto& overrideField(Override& phaseOverride, PhaseBoundary boundary) {
  switch (boundary) {
    case PhaseBoundary::AddressBegin: return phaseOverride.addressBegin_s;
    case PhaseBoundary::SwingBegin: return phaseOverride.swingBegin_s;
    case PhaseBoundary::Top: return phaseOverride.top_s;
    case PhaseBoundary::Impact: return phaseOverride.impact_s;
    case PhaseBoundary::SwingEnd: return phaseOverride.swingEnd_s;
    case PhaseBoundary::FinishEnd: break;
  }
  return phaseOverride.finishEnd_s;
}
}  // namespace

double& boundaryTime(PhaseOverride& phaseOverride, PhaseBoundary boundary) {
  return overrideField(phaseOverride, boundary);
}

double boundaryTime(const PhaseOverride& phaseOverride, PhaseBoundary boundary) {
  return overrideField(phaseOverride, boundary);
}

double boundaryTime(const PhaseSegmentation& phases, PhaseBoundary boundary) {
  switch (boundary) {
    case PhaseBoundary::AddressBegin: return phases.staticBefore.begin_s;
    case PhaseBoundary::SwingBegin: return phases.swing.begin_s;
    case PhaseBoundary::Top: return phases.top.time_s;
    case PhaseBoundary::Impact: return phases.impact.time_s;
    case PhaseBoundary::SwingEnd: return phases.swing.end_s;
    case PhaseBoundary::FinishEnd: break;
  }
  return phases.staticAfter.end_s;
}

PhaseSegmentation applyPhaseOverride(const PhaseSegmentation& detected,
                                     const PhaseOverride& phaseOverride,
                                     const ImuRecording& clock) {
  if (phaseOverride.empty()) return detected;
  const std::size_t count = clock.size();
  if (count < 2 || clock.time_s.size() != count || !(clock.rate_hz > 0.0)) {
    throw std::invalid_argument("phase override: the recording has no usable clock");
  }
  const Clock times(clock);
  const double period_s = 1.0 / clock.rate_hz;
  // The sample nearest to time_s; a range edge may also lie one past the last sample.
  const auto nearestSample = [&](PhaseBoundary boundary, std::size_t last) {
    const double time_s = boundaryTime(phaseOverride, boundary);
    if (!std::isfinite(time_s) || time_s < times.at(0) - 0.5 * period_s ||
        time_s > times.at(last) + 0.5 * period_s) {
      throw std::invalid_argument("phase override: " + std::string(toString(boundary)) + " at " +
                                  formatShort(time_s) + " s lies outside the recording (" +
                                  formatShort(times.at(0)) + " to " + formatShort(times.at(last)) +
                                  " s)");
    }
    const auto after = std::lower_bound(clock.time_s.begin(), clock.time_s.end(), time_s);
    std::size_t k = static_cast<std::size_t>(after - clock.time_s.begin());
    if (k > 0 && (k == count || time_s - clock.time_s[k - 1] < clock.time_s[k] - time_s)) --k;
    if (k == count - 1 && last == count && time_s - clock.time_s[k] > 0.5 * period_s) k = count;
    return k;
  };
  const auto isSet = [&](PhaseBoundary boundary) {
    return !std::isnan(boundaryTime(phaseOverride, boundary));
  };

  PhaseSegmentation phases = detected;
  std::size_t addressBegin = detected.staticBefore.begin;
  std::size_t swingBegin = detected.swing.begin;
  std::size_t swingEnd = detected.swing.end;
  std::size_t finishEnd = detected.staticAfter.end;
  if (isSet(PhaseBoundary::AddressBegin)) {
    addressBegin = nearestSample(PhaseBoundary::AddressBegin, count - 1);
  }
  if (isSet(PhaseBoundary::SwingBegin))
    swingBegin = nearestSample(PhaseBoundary::SwingBegin, count);
  if (isSet(PhaseBoundary::SwingEnd)) swingEnd = nearestSample(PhaseBoundary::SwingEnd, count);
  if (isSet(PhaseBoundary::FinishEnd)) finishEnd = nearestSample(PhaseBoundary::FinishEnd, count);
  if (isSet(PhaseBoundary::Top)) {
    phases.top = {nearestSample(PhaseBoundary::Top, count - 1), phaseOverride.top_s};
  }
  if (isSet(PhaseBoundary::Impact)) {
    const std::size_t impact = nearestSample(PhaseBoundary::Impact, count - 1);
    phases.impact = {impact, times.at(impact)};
  }
  if (swingBegin < addressBegin + 2) {
    throw std::invalid_argument(
        "phase override: the address window must keep two samples or more (swing begin at " +
        formatShort(times.at(swingBegin)) + " s, address begin at " +
        formatShort(times.at(addressBegin)) + " s)");
  }
  if (finishEnd < swingEnd + 2) {
    throw std::invalid_argument(
        "phase override: the finish window must keep two samples or more (swing end at " +
        formatShort(times.at(swingEnd)) + " s, finish end at " + formatShort(times.at(finishEnd)) +
        " s)");
  }
  if (!(times.at(swingBegin) < phases.top.time_s && phases.top.time_s < phases.impact.time_s &&
        phases.impact.sample < swingEnd)) {
    throw std::invalid_argument(
        "phase override: the boundaries must come in the order swing begin < top < impact < "
        "swing end (here " +
        formatShort(times.at(swingBegin)) + ", " + formatShort(phases.top.time_s) + ", " +
        formatShort(phases.impact.time_s) + ", " + formatShort(times.at(swingEnd)) + " s)");
  }
  phases.staticBefore = times.range(addressBegin, swingBegin);
  phases.swing = times.range(swingBegin, swingEnd);
  phases.staticAfter = times.range(swingEnd, finishEnd);
  return phases;
}

}  // namespace puttkin::estimation
