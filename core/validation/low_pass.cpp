#include "core/validation/low_pass.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/units.h"

namespace puttkin::validation {
namespace {

// (sqrt(2) - 1)^(1/4): where one pass of a second-order Butterworth has |H|^2 = 1/sqrt(2), so
// that the double pass is -3 dB at the frequency asked for.
const double kDoublePassCorrection = std::pow(std::sqrt(2.0) - 1.0, 0.25);

/// A second-order section in transposed direct form II.
struct Biquad {
  double b0, b1, b2, a1, a2;

  /// Filters `x` in place, starting at rest on x[0] (unit gain at rest, so the state that
  /// outputs a constant input unchanged).
  void run(std::vector<double>& x) const {
    double z1 = x.front() * (1.0 - b0);
    double z2 = x.front() * (b2 - a2);
    for (double& value : x) {
      const double input = value;
      const double output = b0 * input + z1;
      z1 = b1 * input - a1 * output + z2;
      z2 = b2 * input - a2 * output;
      value = output;
    }
  }
};

/// The Butterworth low-pass whose double pass is -3 dB at cutoff_hz, by the bilinear
/// transform: a pass's |H|^2 = 1 / (1 + (tan(pi f / rate) / K)^4).
Biquad designLowPass(double cutoff_hz, double rate_hz) {
  const double k = std::tan(kPi * cutoff_hz / rate_hz) / kDoublePassCorrection;
  const double k2 = k * k;
  const double norm = 1.0 / (1.0 + M_SQRT2 * k + k2);
  const double b0 = k2 * norm;
  return {b0, 2.0 * b0, b0, 2.0 * (k2 - 1.0) * norm, (1.0 - M_SQRT2 * k + k2) * norm};
}

/// Filters run[first, last) of `series` (all finite, at least 2 samples) in place.
void filterRun(Eigen::VectorXd& series, Eigen::Index first, Eigen::Index last, const Biquad& filter,
               Eigen::Index reflection) {
  const Eigen::Index n = last - first;
  const Eigen::Index pad = std::min(n - 1, reflection);
  std::vector<double> extended;
  extended.reserve(static_cast<std::size_t>(n + 2 * pad));
  const double head = series[first], tail = series[last - 1];
  for (Eigen::Index i = pad; i >= 1; --i) extended.push_back(2.0 * head - series[first + i]);
  for (Eigen::Index i = first; i < last; ++i) extended.push_back(series[i]);
  for (Eigen::Index i = 1; i <= pad; ++i) extended.push_back(2.0 * tail - series[last - 1 - i]);

  filter.run(extended);
  std::reverse(extended.begin(), extended.end());
  filter.run(extended);
  std::reverse(extended.begin(), extended.end());
  for (Eigen::Index i = 0; i < n; ++i)
    series[first + i] = extended[static_cast<std::size_t>(pad + i)];
}

void validate(double cutoff_hz, double rate_hz) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0) {
    throw std::invalid_argument("low-pass: the sample rate must be positive, found " +
                                std::to_string(rate_hz) + " Hz");
  }
  if (!std::isfinite(cutoff_hz) || cutoff_hz <= 0.0 ||
      cutoff_hz >= kMaxLowPassCutoffPerRate * rate_hz) {
    throw std::invalid_argument("low-pass: the cutoff must be above 0 and below 0.4 x the " +
                                std::to_string(rate_hz) + " Hz rate, found " +
                                std::to_string(cutoff_hz) + " Hz");
  }
}

}  // namespace

Eigen::VectorXd lowPassZeroPhase(const Eigen::VectorXd& series, double cutoff_hz, double rate_hz) {
  validate(cutoff_hz, rate_hz);
  const Biquad filter = designLowPass(cutoff_hz, rate_hz);
  // Two periods of the cutoff: the filter's response to a run's first sample has died out
  // by then, so the reflection's shape no longer matters.
  const auto reflection = static_cast<Eigen::Index>(std::ceil(2.0 * rate_hz / cutoff_hz));
  Eigen::VectorXd filtered = series;
  const Eigen::Index size = series.size();
  Eigen::Index first = 0;
  while (first < size) {
    while (first < size && !std::isfinite(series[first])) ++first;
    Eigen::Index last = first;
    while (last < size && std::isfinite(series[last])) ++last;
    if (last - first >= 2) filterRun(filtered, first, last, filter, reflection);
    first = last;
  }
  return filtered;
}

}  // namespace puttkin::validation
