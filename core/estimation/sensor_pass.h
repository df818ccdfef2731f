#pragma once
// One IMU's estimate for given parameters: the Madgwick filter over the recording from the
// first static window on, then strapdown navigation (docs/PIPELINES.md, "Common steps").
// Every pipeline is this pass with different parameters; the optimisers run it with
// T = ceres::Jet to get exact derivatives with respect to the parameters.
//
// The filter starts at the first sample of the static window before the swing, from the tilt
// of the window's mean bias-corrected specific force (yaw 0); samples before it (a recording
// rarely has any: the window starts where stillness starts) keep that orientation. The
// accelerometer bias is subtracted before the filter and before the integration. Velocity and
// position are zero at the window's first sample.
//
// Generic math as madgwick.h; this header names no Ceres type. Pure functions.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

#include "core/data/imu_recording.h"
#include "core/estimation/madgwick.h"
#include "core/estimation/phase_segmentation.h"
#include "core/estimation/strapdown.h"

namespace puttkin::estimation {

/// The parameters of one IMU (docs/PIPELINES.md, "The pipelines"): the filter gain and the two
/// biases, sensor frame.
template <typename T>
struct SensorParameters {
  T beta_rad_s = T(0.1);
  Eigen::Matrix<T, 3, 1> gyroBias_rad_s = Eigen::Matrix<T, 3, 1>::Zero();
  Eigen::Matrix<T, 3, 1> accBias_m_s2 = Eigen::Matrix<T, 3, 1>::Zero();
};

/// The pass's output, one row per sample of the recording. Orientations are sensor-to-nav in
/// this sensor's own navigation frame (yaw 0 at the start: not yet tied to the other IMUs).
template <typename T>
struct SensorPass {
  std::vector<Eigen::Quaternion<T>> orientation;
  NavigationSolution<T> navigation;
};

/// Runs the pass into `pass`, reusing its storage. `imu` needs gyroscope and accelerometer data
/// (finite) and a rate > 0; `staticBefore` must lie in it. Throws std::invalid_argument otherwise
/// (from the filter and the integration).
template <typename T>
void runSensorPass(const ImuRecording& imu, const SensorParameters<T>& parameters,
                   const SampleRange& staticBefore, GyroIntegration gyroIntegration,
                   SensorPass<T>& pass);

/// The same into a new pass.
template <typename T>
SensorPass<T> runSensorPass(const ImuRecording& imu, const SensorParameters<T>& parameters,
                            const SampleRange& staticBefore, GyroIntegration gyroIntegration) {
  SensorPass<T> pass;
  runSensorPass(imu, parameters, staticBefore, gyroIntegration, pass);
  return pass;
}

template <typename T>
void runSensorPass(const ImuRecording& imu, const SensorParameters<T>& parameters,
                   const SampleRange& staticBefore, GyroIntegration gyroIntegration,
                   SensorPass<T>& pass) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  const double samplePeriod_s = 1.0 / imu.rate_hz;
  const auto rows = static_cast<std::size_t>(imu.acc_m_s2.rows());
  if (!imu.hasGyro || !imu.hasAcc || !(imu.rate_hz > 0.0) ||
      static_cast<std::size_t>(imu.gyro_rad_s.rows()) != rows || staticBefore.size() == 0 ||
      staticBefore.end > rows) {
    throw std::invalid_argument(
        "sensor pass: the recording lacks gyroscope, accelerometer or rate, or the static "
        "window is empty or past its end");
  }
  MadgwickParams<T> filterParameters;
  filterParameters.beta_rad_s = parameters.beta_rad_s;
  filterParameters.samplePeriod_s = samplePeriod_s;
  filterParameters.gyroBias_rad_s = parameters.gyroBias_rad_s;
  filterParameters.gyroIntegration = gyroIntegration;
  MadgwickImuFilter<T> filter(filterParameters);

  const Eigen::Vector3d meanForce_m_s2 =
      imu.acc_m_s2
          .middleRows(static_cast<Eigen::Index>(staticBefore.begin),
                      static_cast<Eigen::Index>(staticBefore.size()))
          .colwise()
          .mean()
          .transpose();
  const Vector3 atRest_m_s2 = meanForce_m_s2.cast<T>() - parameters.accBias_m_s2;
  MadgwickState<T> initial;
  initial.sensorToWorld = tiltFromSpecificForce<T>(atRest_m_s2);
  filter.setState(initial);

  pass.orientation.assign(staticBefore.begin, filter.state().sensorToWorld);
  pass.orientation.reserve(rows);
  for (std::size_t k = staticBefore.begin; k < rows; ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    const Vector3 gyro_rad_s = imu.gyro_rad_s.row(row).transpose().cast<T>();
    const Vector3 force_m_s2 =
        imu.acc_m_s2.row(row).transpose().cast<T>() - parameters.accBias_m_s2;
    filter.update(gyro_rad_s, force_m_s2);
    pass.orientation.push_back(filter.state().sensorToWorld);
  }
  integrateStrapdown<T>(pass.orientation, imu.acc_m_s2, parameters.accBias_m_s2, samplePeriod_s,
                        staticBefore.begin, pass.navigation);
}

}  // namespace puttkin::estimation
