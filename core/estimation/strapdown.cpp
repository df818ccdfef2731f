#include "core/estimation/strapdown.h"

namespace puttkin::estimation {

Trajectory strapdownTrajectory(const ImuRecording& imu,
                               const std::vector<Eigen::Quaterniond>& sensorToNav,
                               const Eigen::Vector3d& accBias_m_s2, std::size_t startSample) {
  if (!imu.hasAcc) {
    throw std::invalid_argument("strapdown: the recording has no accelerometer data");
  }
  if (!(imu.rate_hz > 0.0 && std::isfinite(imu.rate_hz))) {
    throw std::invalid_argument("strapdown: the recording has no rate > 0");
  }
  const NavigationSolution<double> solution =
      integrateStrapdown(sensorToNav, imu.acc_m_s2, accBias_m_s2, 1.0 / imu.rate_hz, startSample);
  Trajectory trajectory;
  trajectory.time_s = imu.time_s;
  trajectory.orientation = sensorToNav;
  trajectory.position_m = solution.position_m;
  trajectory.velocity_m_s = solution.velocity_m_s;
  return trajectory;
}

}  // namespace puttkin::estimation
