#include "core/estimation/madgwick.h"

#include <cmath>
#include <string>

namespace puttkin::estimation {

Eigen::Quaterniond tiltFromStaticWindow(const Eigen::MatrixX3d& acc_m_s2, std::size_t firstSample,
                                        std::size_t sampleCount) {
  const auto rows = static_cast<std::size_t>(acc_m_s2.rows());
  if (sampleCount == 0 || firstSample >= rows || sampleCount > rows - firstSample) {
    throw std::invalid_argument("static window [" + std::to_string(firstSample) + ", " +
                                std::to_string(firstSample + sampleCount) +
                                ") is empty or extends past the " + std::to_string(rows) +
                                " accelerometer rows");
  }
  const auto window = acc_m_s2.middleRows(static_cast<Eigen::Index>(firstSample),
                                          static_cast<Eigen::Index>(sampleCount));
  if (!window.allFinite()) {
    throw std::invalid_argument("static window holds a non-finite accelerometer value");
  }
  const Eigen::Vector3d mean_m_s2 = window.colwise().mean().transpose();
  if (mean_m_s2.isZero(0.0)) {
    throw std::invalid_argument("static window: the mean specific force is zero");
  }
  return tiltFromSpecificForce<double>(mean_m_s2);
}

}  // namespace puttkin::estimation
