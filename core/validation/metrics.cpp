#include "core/validation/metrics.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/common/units.h"

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Two trajectories on one time base agree to rounding; a larger difference is a caller's
// mistake (the reference not resampled, another trial).
constexpr double kSameTime_s = 1e-6;

/// |a - b| of row `row`, NaN when either is not finite.
double distance(const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b, Eigen::Index row) {
  const Eigen::Vector3d difference = (a.row(row) - b.row(row)).transpose();
  return difference.allFinite() ? difference.norm() : kNaN;
}

struct Rms {
  double value = kNaN;
  std::size_t samples = 0;
};

/// RMS of the non-NaN values of [begin, end).
Rms rmsOf(const std::vector<double>& values, std::size_t begin, std::size_t end) {
  double sumOfSquares = 0.0;
  Rms result;
  for (std::size_t k = begin; k < end; ++k) {
    if (std::isnan(values[k])) continue;
    sumOfSquares += values[k] * values[k];
    ++result.samples;
  }
  if (result.samples > 0)
    result.value = std::sqrt(sumOfSquares / static_cast<double>(result.samples));
  return result;
}

}  // namespace

double RmsErrors::orientation_deg() const {
  return orientation_rad * kRadToDeg;
}

ErrorSeries errorSeries(const Trajectory& reference, const Trajectory& estimate) {
  requireConsistentShape(reference, "metrics: the reference");
  requireConsistentShape(estimate, "metrics: the estimate");
  if (reference.size() != estimate.size()) {
    throw std::invalid_argument("metrics: " + std::to_string(reference.size()) +
                                " reference samples but " + std::to_string(estimate.size()) +
                                " estimated samples");
  }
  ErrorSeries series;
  series.orientation_rad.assign(reference.size(), kNaN);
  series.position_m.assign(reference.size(), kNaN);
  series.velocity_m_s.assign(reference.size(), kNaN);
  for (std::size_t k = 0; k < reference.size(); ++k) {
    if (std::abs(reference.time_s[k] - estimate.time_s[k]) > kSameTime_s) {
      throw std::invalid_argument("metrics: the times differ at sample " + std::to_string(k) +
                                  ": not one time base");
    }
    if (!reference.isValid(k) || !estimate.isValid(k)) continue;
    const auto row = static_cast<Eigen::Index>(k);
    // angularDistance is the angle of q_ref^-1 q_est, the rotation R_ref^T R_est, either sign.
    series.orientation_rad[k] = reference.orientation[k].angularDistance(estimate.orientation[k]);
    series.position_m[k] = distance(reference.position_m, estimate.position_m, row);
    series.velocity_m_s[k] = distance(reference.velocity_m_s, estimate.velocity_m_s, row);
  }
  return series;
}

RmsErrors rmsErrors(const ErrorSeries& series, std::size_t begin, std::size_t end) {
  if (begin > end || end > series.size()) {
    throw std::invalid_argument("metrics: window [" + std::to_string(begin) + ", " +
                                std::to_string(end) + ") is not within the " +
                                std::to_string(series.size()) + " samples");
  }
  const Rms orientation = rmsOf(series.orientation_rad, begin, end);
  const Rms position = rmsOf(series.position_m, begin, end);
  const Rms velocity = rmsOf(series.velocity_m_s, begin, end);
  RmsErrors errors;
  errors.orientation_rad = orientation.value;
  errors.orientationSamples = orientation.samples;
  errors.position_m = position.value;
  errors.positionSamples = position.samples;
  errors.velocity_m_s = velocity.value;
  errors.velocitySamples = velocity.samples;
  return errors;
}

ValidationMetrics validationMetrics(const Trajectory& reference, const Trajectory& estimate,
                                    std::size_t windowBegin, std::size_t windowEnd) {
  ValidationMetrics metrics;
  metrics.series = errorSeries(reference, estimate);
  metrics.window = rmsErrors(metrics.series, windowBegin, windowEnd);
  metrics.wholeTrial = rmsErrors(metrics.series, 0, metrics.series.size());
  return metrics;
}

}  // namespace puttkin::validation
