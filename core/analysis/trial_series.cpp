#include "core/analysis/trial_series.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace puttkin::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

std::vector<double> speed_m_s(const Trajectory& trajectory) {
  requireConsistentShape(trajectory, "trial series: the trajectory", kVelocityPart);
  std::vector<double> speeds(trajectory.size(), kNaN);
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const Eigen::Vector3d velocity =
        trajectory.velocity_m_s.row(static_cast<Eigen::Index>(k)).transpose();
    if (trajectory.isValid(k) && velocity.allFinite()) speeds[k] = velocity.norm();
  }
  return speeds;
}

double addressHeight_m(const Trajectory& trajectory, const estimation::SampleRange& address) {
  requireConsistentShape(trajectory, "trial series: the trajectory", kPositionPart);
  if (address.begin > address.end || address.end > trajectory.size()) {
    throw std::invalid_argument("trial series: address samples [" + std::to_string(address.begin) +
                                ", " + std::to_string(address.end) + ") are not within the " +
                                std::to_string(trajectory.size()) + " samples of the trajectory");
  }
  double sum_m = 0.0;
  std::size_t count = 0;
  for (std::size_t k = address.begin; k < address.end; ++k) {
    const double z_m = trajectory.position_m(static_cast<Eigen::Index>(k), 2);
    if (trajectory.isValid(k) && std::isfinite(z_m)) {
      sum_m += z_m;
      ++count;
    }
  }
  return count == 0 ? kNaN : sum_m / static_cast<double>(count);
}

std::vector<double> heightAboveAddress_m(const Trajectory& trajectory,
                                         const estimation::SampleRange& address) {
  const double address_m = addressHeight_m(trajectory, address);
  std::vector<double> heights(trajectory.size(), kNaN);
  if (!std::isfinite(address_m)) return heights;
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const double z_m = trajectory.position_m(static_cast<Eigen::Index>(k), 2);
    if (trajectory.isValid(k) && std::isfinite(z_m)) heights[k] = z_m - address_m;
  }
  return heights;
}

}  // namespace puttkin::analysis
