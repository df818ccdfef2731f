#pragma once
// Strapdown navigation (docs/PIPELINES.md, "Common steps"): the accelerometer's specific force
// rotated into the navigation frame by the estimated orientations, gravity removed, integrated
// twice with the trapezoid rule from rest at one sample. And the heading tie (docs/PIPELINES.md)
// that puts the head IMU in the shaft IMU's navigation frame.
//
// Why templates: the optimiser differentiates the trajectory (its static-phase and
// head-height constraints) with respect to the accelerometer bias, and through the
// orientations with respect to each filter's beta and gyro bias, by running these with
// T = ceres::Jet. There are no branches on T values in the integration. Generic math as in
// madgwick.h (std:: for double, ceres:: for Jet by argument-dependent lookup); this header
// names no Ceres type, but include <ceres/jet.h> before using it with Jets.
//
// Frames: orientations are sensor-to-navigation (Hamilton, w-x-y-z), navigation z up.
// Specific force as measured: at rest R f = +9.81 m/s^2 along z.
//
// Threads: pure functions; call them from any thread.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/data/imu_recording.h"
#include "core/data/trajectory.h"

namespace puttkin::estimation {

/// Gravity of the navigation frame, m/s^2, along -z: g_w = (0, 0, -9.81).
inline constexpr double kNavigationGravity_m_s2 = 9.81;

/// The navigation-frame motion of one sensor's origin, one row per sample.
template <typename T>
struct NavigationSolution {
  using Rows = Eigen::Matrix<T, Eigen::Dynamic, 3>;
  Rows acceleration_m_s2;  ///< gravity-free: R (f - b_a) + g
  Rows velocity_m_s;       ///< zero at the start sample
  Rows position_m;         ///< zero at the start sample
};

/// Integrates the specific force `specificForce_m_s2` (rows are samples, sensor frame)
/// less the accelerometer bias `accBias_m_s2` (sensor frame, m/s^2) rotated by
/// `sensorToNav` (one unit quaternion per sample), with gravity removed. Velocity and
/// position start at zero at sample `startSample`; the trapezoid rule runs forwards from
/// there and backwards to sample 0, so every sample gets a value. `samplePeriod_s` is the
/// time between samples. T is deduced from the orientations; the bias converts to it.
/// Throws std::invalid_argument when the orientation count differs from the row count or
/// is zero, the start sample is past the last, the period is not positive and finite, or
/// the specific force holds a non-finite value.
template <typename T>
NavigationSolution<T> integrateStrapdown(const std::vector<Eigen::Quaternion<T>>& sensorToNav,
                                         const Eigen::MatrixX3d& specificForce_m_s2,
                                         const typename Eigen::Quaternion<T>::Vector3& accBias_m_s2,
                                         double samplePeriod_s, std::size_t startSample = 0);

/// The same into `solution`, reusing its storage (the optimiser calls this hundreds of times
/// per solve: fresh allocations of this size cost as much as the arithmetic).
template <typename T>
void integrateStrapdown(const std::vector<Eigen::Quaternion<T>>& sensorToNav,
                        const Eigen::MatrixX3d& specificForce_m_s2,
                        const typename Eigen::Quaternion<T>::Vector3& accBias_m_s2,
                        double samplePeriod_s, std::size_t startSample,
                        NavigationSolution<T>& solution);

/// The same over a recording's accelerometer, as a Trajectory in the navigation frame
/// (time_s of the recording, the orientations given, position and velocity; all valid).
/// The period is 1 / rate_hz. Throws std::invalid_argument as integrateStrapdown(), and when
/// the recording has no accelerometer data or no rate > 0.
Trajectory strapdownTrajectory(const ImuRecording& imu,
                               const std::vector<Eigen::Quaterniond>& sensorToNav,
                               const Eigen::Vector3d& accBias_m_s2 = Eigen::Vector3d::Zero(),
                               std::size_t startSample = 0);

/// The heading tie (docs/PIPELINES.md, "Common steps"). Each filter starts with yaw 0 in its own
/// navigation frame, so the head's frame is turned about the vertical from the shaft's.
/// Given the shaft's and the head's orientation at one instant of the first static window
/// (each in its own navigation frame) and the model's R_12 = `headToShaft` (the rotation
/// head-to-shaft, relativeSensorPose(model, "shaft", "head").rotation), returns the yaw
/// rotation Rz(psi) (shaft navigation frame <- head navigation frame) that brings
/// Rz(psi) R_head closest to R_shaft R_12: psi maximises trace((R_shaft R_12)^T Rz(psi)
/// R_head), the least-squares rotation about z, which is exact when the tilts agree and
/// splits a tilt disagreement evenly otherwise. Apply it as Rz * q_head to every head
/// orientation. Throws std::invalid_argument when no heading is defined (the tilts differ
/// by a half turn). T is deduced from the orientations; R_12 converts to it.
template <typename T>
Eigen::Quaternion<T> headHeadingCorrection(
    const Eigen::Quaternion<T>& shaftToNav, const Eigen::Quaternion<T>& headToHeadNav,
    const typename Eigen::Quaternion<T>::Matrix3& headToShaft);

// ---------------------------------------------------------------------------------------
// Implementation
// ---------------------------------------------------------------------------------------

template <typename T>
NavigationSolution<T> integrateStrapdown(const std::vector<Eigen::Quaternion<T>>& sensorToNav,
                                         const Eigen::MatrixX3d& specificForce_m_s2,
                                         const typename Eigen::Quaternion<T>::Vector3& accBias_m_s2,
                                         double samplePeriod_s, std::size_t startSample) {
  NavigationSolution<T> solution;
  integrateStrapdown(sensorToNav, specificForce_m_s2, accBias_m_s2, samplePeriod_s, startSample,
                     solution);
  return solution;
}

template <typename T>
void integrateStrapdown(const std::vector<Eigen::Quaternion<T>>& sensorToNav,
                        const Eigen::MatrixX3d& specificForce_m_s2,
                        const typename Eigen::Quaternion<T>::Vector3& accBias_m_s2,
                        double samplePeriod_s, std::size_t startSample,
                        NavigationSolution<T>& solution) {
  const std::size_t count = sensorToNav.size();
  if (count == 0 || static_cast<std::size_t>(specificForce_m_s2.rows()) != count) {
    throw std::invalid_argument("strapdown: " + std::to_string(count) + " orientations for " +
                                std::to_string(specificForce_m_s2.rows()) +
                                " accelerometer rows (need the same number, >= 1)");
  }
  if (startSample >= count) {
    throw std::invalid_argument("strapdown: start sample " + std::to_string(startSample) +
                                " is past the last (" + std::to_string(count - 1) + ")");
  }
  if (!(samplePeriod_s > 0.0 && std::isfinite(samplePeriod_s))) {
    throw std::invalid_argument("strapdown: the sample period must be finite and > 0 s");
  }
  if (!specificForce_m_s2.allFinite()) {
    throw std::invalid_argument("strapdown: the specific force holds a non-finite value");
  }
  using Vector3 = typename Eigen::Quaternion<T>::Vector3;
  const auto rows = static_cast<Eigen::Index>(count);
  const auto start = static_cast<Eigen::Index>(startSample);
  const Vector3 up_m_s2(T(0), T(0), T(kNavigationGravity_m_s2));
  solution.acceleration_m_s2.resize(rows, 3);
  solution.velocity_m_s.resize(rows, 3);
  solution.position_m.resize(rows, 3);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const Vector3 force_m_s2 =
        specificForce_m_s2.row(k).transpose().template cast<T>() - accBias_m_s2;
    solution.acceleration_m_s2.row(k) =
        (sensorToNav[static_cast<std::size_t>(k)] * force_m_s2 - up_m_s2).transpose();
  }
  const T halfPeriod_s(0.5 * samplePeriod_s);
  auto& a = solution.acceleration_m_s2;
  auto& v = solution.velocity_m_s;
  auto& p = solution.position_m;
  v.row(start).setZero();
  p.row(start).setZero();
  for (Eigen::Index k = start + 1; k < rows; ++k) {
    v.row(k) = v.row(k - 1) + halfPeriod_s * (a.row(k - 1) + a.row(k));
    p.row(k) = p.row(k - 1) + halfPeriod_s * (v.row(k - 1) + v.row(k));
  }
  for (Eigen::Index k = start - 1; k >= 0; --k) {
    v.row(k) = v.row(k + 1) - halfPeriod_s * (a.row(k) + a.row(k + 1));
    p.row(k) = p.row(k + 1) - halfPeriod_s * (v.row(k) + v.row(k + 1));
  }
}

template <typename T>
Eigen::Quaternion<T> headHeadingCorrection(
    const Eigen::Quaternion<T>& shaftToNav, const Eigen::Quaternion<T>& headToHeadNav,
    const typename Eigen::Quaternion<T>::Matrix3& headToShaft) {
  using std::atan2;
  using std::cos;
  using std::sin;
  // trace(Rz(psi) M) with M = R_head (R_shaft R_12)^T is
  // cos(psi) (M00 + M11) + sin(psi) (M01 - M10) + M22: largest at psi = atan2(sine, cosine).
  const Eigen::Matrix<T, 3, 3> m =
      headToHeadNav.toRotationMatrix() * (shaftToNav.toRotationMatrix() * headToShaft).transpose();
  const T cosine = m(0, 0) + m(1, 1);
  const T sine = m(0, 1) - m(1, 0);
  if (!(cosine * cosine + sine * sine > T(1e-12))) {
    throw std::invalid_argument(
        "heading tie: the head's and the shaft's tilts differ by a half turn; no heading");
  }
  const T halfYaw_rad = 0.5 * atan2(sine, cosine);
  return Eigen::Quaternion<T>(cos(halfYaw_rad), T(0), T(0), sin(halfYaw_rad));
}

}  // namespace puttkin::estimation
