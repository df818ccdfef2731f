#include "core/validation/time_sync.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Catmull-Rom cubic through uniformly spaced samples: local (a NaN sample spoils only the
// four intervals around it), C1, exact for quadratics. The end intervals repeat the end sample
// as the missing neighbour.
class CubicInterpolant {
 public:
  CubicInterpolant(const std::vector<double>& values, double rate_hz)
      : values_(values), rate_hz_(rate_hz) {}

  /// NaN outside [first sample, last sample] and next to a NaN sample.
  double at(double t_s) const {
    if (values_.size() < 2) return kNaN;
    const double position = t_s * rate_hz_;
    const auto last = static_cast<double>(values_.size() - 1);
    if (!(position >= 0.0 && position <= last)) return kNaN;
    const auto k = std::min(static_cast<std::ptrdiff_t>(position),
                            static_cast<std::ptrdiff_t>(values_.size()) - 2);
    const double u = position - static_cast<double>(k);
    const auto sample = [this](std::ptrdiff_t i) {
      return values_[static_cast<std::size_t>(
          std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(values_.size()) - 1))];
    };
    const double p0 = sample(k - 1), p1 = sample(k), p2 = sample(k + 1), p3 = sample(k + 2);
    return p1 + 0.5 * u *
                    (p2 - p0 +
                     u * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + u * (3.0 * (p1 - p2) + p3 - p0)));
  }

 private:
  const std::vector<double>& values_;
  double rate_hz_;
};

struct FiniteStatistics {
  std::size_t count = 0;
  double std = kNaN;
};

FiniteStatistics finiteStatistics(const std::vector<double>& values) {
  FiniteStatistics statistics;
  double sum = 0.0;
  for (const double value : values) {
    if (!std::isfinite(value)) continue;
    ++statistics.count;
    sum += value;
  }
  if (statistics.count == 0) return statistics;
  const double mean = sum / static_cast<double>(statistics.count);
  double squares = 0.0;
  for (const double value : values)
    if (std::isfinite(value)) squares += (value - mean) * (value - mean);
  statistics.std = std::sqrt(squares / static_cast<double>(statistics.count));
  return statistics;
}

// The correlation at one offset. `correlation` is NaN unless the overlap was enough and both
// sides varied.
struct Score {
  double correlation = kNaN;
  std::size_t pairs = 0;
  bool enoughOverlap = false;

  bool evaluated() const { return std::isfinite(correlation); }
};

class CorrelationFunction {
 public:
  CorrelationFunction(const CubicInterpolant& imuSpeed, const std::vector<double>& spSpeed_rad_s,
                      double spRate_hz, std::size_t minPairs)
      : imuSpeed_(imuSpeed),
        spSpeed_rad_s_(spSpeed_rad_s),
        spRate_hz_(spRate_hz),
        minPairs_(minPairs) {}

  Score at(double offset_s) const {
    pairs_.clear();
    for (std::size_t frame = 0; frame < spSpeed_rad_s_.size(); ++frame) {
      const double sp = spSpeed_rad_s_[frame];
      if (!std::isfinite(sp)) continue;
      const double imu = imuSpeed_.at(static_cast<double>(frame) / spRate_hz_ + offset_s);
      if (std::isfinite(imu)) pairs_.emplace_back(imu, sp);
    }
    Score score;
    score.pairs = pairs_.size();
    score.enoughOverlap = score.pairs >= minPairs_;
    if (!score.enoughOverlap) return score;

    // Two passes (means, then centred sums): a static overlap has a large mean and a tiny
    // variance, which one-pass sums would cancel away.
    const auto n = static_cast<double>(pairs_.size());
    double imuMean = 0.0, spMean = 0.0;
    for (const auto& [imu, sp] : pairs_) {
      imuMean += imu;
      spMean += sp;
    }
    imuMean /= n;
    spMean /= n;
    double imuSquares = 0.0, spSquares = 0.0, products = 0.0;
    for (const auto& [imu, sp] : pairs_) {
      imuSquares += (imu - imuMean) * (imu - imuMean);
      spSquares += (sp - spMean) * (sp - spMean);
      products += (imu - imuMean) * (sp - spMean);
    }
    // A side constant over this overlap has no correlation (the whole signals were checked
    // for flatness before).
    if (!(imuSquares > 0.0 && spSquares > 0.0)) return score;
    score.correlation = products / std::sqrt(imuSquares * spSquares);
    return score;
  }

  double correlationAt(double offset_s) const { return at(offset_s).correlation; }

 private:
  const CubicInterpolant& imuSpeed_;
  const std::vector<double>& spSpeed_rad_s_;
  double spRate_hz_;
  std::size_t minPairs_;
  mutable std::vector<std::pair<double, double>> pairs_;  // scratch, reused between offsets
};

// Golden-section search for the maximum of `correlation` in [low_s, high_s]; an offset that
// cannot be evaluated (NaN) counts as worst.
template <typename Function>
double goldenSectionMaximum(const Function& correlation, double low_s, double high_s,
                            double tolerance_s) {
  const double inverseGolden = (std::sqrt(5.0) - 1.0) / 2.0;
  const auto value = [&correlation](double offset_s) {
    const double r = correlation(offset_s);
    return std::isfinite(r) ? r : -std::numeric_limits<double>::infinity();
  };
  double a = low_s, b = high_s;
  double c = b - inverseGolden * (b - a), d = a + inverseGolden * (b - a);
  double valueC = value(c), valueD = value(d);
  while (b - a > tolerance_s) {
    if (valueC >= valueD) {
      b = d;
      d = c;
      valueD = valueC;
      c = b - inverseGolden * (b - a);
      valueC = value(c);
    } else {
      a = c;
      c = d;
      valueC = valueD;
      d = a + inverseGolden * (b - a);
      valueD = value(d);
    }
  }
  return 0.5 * (a + b);
}

void validate(double imuRate_hz, double spRate_hz, const TimeSyncSettings& settings) {
  if (!(imuRate_hz > 0.0) || !std::isfinite(imuRate_hz))
    throw std::invalid_argument("time sync: the IMU rate must be positive");
  if (!(spRate_hz > 0.0) || !std::isfinite(spRate_hz))
    throw std::invalid_argument("time sync: the SP rate must be positive");
  settings::requireValid(timeSyncSettingsSchema(), settings, "time sync");
}

TimeSyncResult failure(TimeSyncStatus status, std::string message) {
  TimeSyncResult result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

template <typename... Numbers>
std::string format(const char* pattern, Numbers... numbers) {
  char text[200];
  std::snprintf(text, sizeof text, pattern, numbers...);
  return text;
}

}  // namespace

const char* toString(TimeSyncStatus status) {
  switch (status) {
    case TimeSyncStatus::Ok: return "ok";
    case TimeSyncStatus::FlatSignal: return "flat signal";
    case TimeSyncStatus::TooLittleOverlap: return "too little overlap";
    case TimeSyncStatus::PeakAtSearchLimit: return "peak at search limit";
    case TimeSyncStatus::Ambiguous: return "ambiguous";
  }
  return "unknown";
}

TimeSyncResult findTimeOffset(const std::vector<double>& imuSpeed_rad_s, double imuRate_hz,
                              const std::vector<double>& spSpeed_rad_s, double spRate_hz,
                              const TimeSyncSettings& settings) {
  validate(imuRate_hz, spRate_hz, settings);
  const FiniteStatistics imu = finiteStatistics(imuSpeed_rad_s);
  const FiniteStatistics sp = finiteStatistics(spSpeed_rad_s);
  // The SE formula divides by n - 3; fewer pairs than that determine nothing.
  constexpr std::size_t kFewestPairs = 4;
  if (imuSpeed_rad_s.size() < 2 || sp.count < kFewestPairs)
    return failure(TimeSyncStatus::TooLittleOverlap, "a recording has too few samples");
  if (imu.std < settings.minSpeedStd_rad_s || sp.std < settings.minSpeedStd_rad_s)
    return failure(
        TimeSyncStatus::FlatSignal,
        format("flat signal: std of |w| %.3g rad/s (IMU), %.3g rad/s (SP)", imu.std, sp.std));

  const double imuDuration_s = static_cast<double>(imuSpeed_rad_s.size() - 1) / imuRate_hz;
  const double spDuration_s = static_cast<double>(sp.count) / spRate_hz;
  const double minOverlap_s = std::max(
      settings.minOverlap_s, settings.minOverlapFraction * std::min(imuDuration_s, spDuration_s));
  const auto minPairs =
      std::max(kFewestPairs, static_cast<std::size_t>(std::ceil(minOverlap_s * spRate_hz)));

  const CubicInterpolant imuInterpolant(imuSpeed_rad_s, imuRate_hz);
  const CorrelationFunction correlation(imuInterpolant, spSpeed_rad_s, spRate_hz, minPairs);

  // Coarse scan, one IMU period apart: the correlation's features are the stroke's (tenths of
  // a second), so the grid cannot step over the peak.
  const double step_s = 1.0 / imuRate_hz;
  // The tolerance keeps a range end that is a whole number of steps on the grid.
  const auto gridCount = static_cast<std::size_t>(std::floor(
                             (settings.maxOffset_s - settings.minOffset_s) / step_s + 1e-9)) +
                         1;
  const auto gridOffset = [&settings, step_s](std::size_t i) {
    return settings.minOffset_s + static_cast<double>(i) * step_s;
  };
  std::vector<Score> grid(gridCount);
  for (std::size_t i = 0; i < gridCount; ++i) grid[i] = correlation.at(gridOffset(i));

  const bool anyOverlap =
      std::any_of(grid.begin(), grid.end(), [](const Score& s) { return s.enoughOverlap; });
  if (!anyOverlap)
    return failure(TimeSyncStatus::TooLittleOverlap,
                   format("no offset in [%.3f, %.3f] s overlaps the recordings by %.3f s",
                          settings.minOffset_s, settings.maxOffset_s, minOverlap_s));
  const auto gridValue = [&grid](std::ptrdiff_t i) {
    const bool inside = i >= 0 && i < static_cast<std::ptrdiff_t>(grid.size());
    return inside && grid[static_cast<std::size_t>(i)].evaluated()
               ? grid[static_cast<std::size_t>(i)].correlation
               : -std::numeric_limits<double>::infinity();
  };
  std::ptrdiff_t best = -1;
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(gridCount); ++i)
    if (grid[static_cast<std::size_t>(i)].evaluated() &&
        (best < 0 || gridValue(i) > gridValue(best)))
      best = i;
  if (best < 0)
    return failure(TimeSyncStatus::FlatSignal,
                   "flat signal: the IMU speed does not vary over any overlap with the SP");

  TimeSyncResult result;
  const auto bestIndex = static_cast<std::size_t>(best);
  const bool atLimit = !std::isfinite(gridValue(best - 1)) || !std::isfinite(gridValue(best + 1));
  if (atLimit) {
    result.status = TimeSyncStatus::PeakAtSearchLimit;
    result.offset_s = gridOffset(bestIndex);
    result.peakCorrelation = grid[bestIndex].correlation;
    result.overlapFrames = grid[bestIndex].pairs;
    result.message = format(
        "the best offset %.4f s is at the end of the range that could be evaluated "
        "([%.3f, %.3f] s searched)",
        result.offset_s, settings.minOffset_s, settings.maxOffset_s);
    return result;
  }

  const auto correlationAt = [&correlation](double offset_s) {
    return correlation.correlationAt(offset_s);
  };
  result.offset_s = goldenSectionMaximum(correlationAt, gridOffset(bestIndex - 1),
                                         gridOffset(bestIndex + 1), 1e-6 * step_s);
  const Score peak = correlation.at(result.offset_s);
  result.peakCorrelation = peak.correlation;
  result.overlapFrames = peak.pairs;

  const double curvature = (correlationAt(result.offset_s + step_s) - 2.0 * peak.correlation +
                            correlationAt(result.offset_s - step_s)) /
                           (step_s * step_s);
  if (curvature < 0.0 && peak.correlation > 0.0 && peak.correlation < 1.0)
    result.offsetStandardError_s =
        std::sqrt((1.0 - peak.correlation * peak.correlation) /
                  (static_cast<double>(peak.pairs - 3) * peak.correlation * -curvature));

  // Competing peaks: grid local maxima far enough from the best (an end of the evaluable range
  // counts, as the correlation may rise beyond it).
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(gridCount); ++i) {
    const double value = gridValue(i);
    const bool separated =
        std::abs(static_cast<double>(i - best)) * step_s >= settings.minPeakSeparation_s;
    const bool localMaximum =
        std::isfinite(value) && value > gridValue(i - 1) && value >= gridValue(i + 1);
    if (separated && localMaximum &&
        (std::isnan(result.secondPeakCorrelation) || value > result.secondPeakCorrelation))
      result.secondPeakCorrelation = value;
  }

  const bool ambiguous =
      result.secondPeakCorrelation > result.peakCorrelation - settings.minPeakMargin;
  result.status = ambiguous ? TimeSyncStatus::Ambiguous : TimeSyncStatus::Ok;
  result.message = format("offset %.5f s, correlation %.4f, second peak %.4f", result.offset_s,
                          result.peakCorrelation, result.secondPeakCorrelation);
  if (ambiguous) result.message = "ambiguous: " + result.message;
  return result;
}

std::vector<double> gyroSpeed_rad_s(const Eigen::MatrixX3d& gyro_rad_s) {
  std::vector<double> speed(static_cast<std::size_t>(gyro_rad_s.rows()));
  for (Eigen::Index k = 0; k < gyro_rad_s.rows(); ++k)
    speed[static_cast<std::size_t>(k)] = gyro_rad_s.row(k).norm();
  return speed;
}

}  // namespace puttkin::validation
