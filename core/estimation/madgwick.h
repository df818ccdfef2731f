#pragma once
// Madgwick's IMU orientation filter (gyroscope + accelerometer, no magnetometer). Each
// sample integrates the gyroscope's quaternion rate and subtracts beta times the normalised
// gradient of the misfit between the measured and the predicted gravity direction
// (S. Madgwick, "An efficient orientation filter for inertial and inertial/magnetic sensor
// arrays", 2010). Its place in the pipelines: docs/PIPELINES.md; its validation against the
// published code and real data: docs/MADGWICK_VALIDATION.md.
//
// The arithmetic is that of x-io's MadgwickAHRSupdateIMU (the published C code) in the
// scalar type T, with an exact 1/sqrt in place of the fast inverse square root. With
// T = double and GyroIntegration::LatestSample it reproduces the published algorithm to
// round-off (docs/MADGWICK_VALIDATION.md).
//
// Why a template: the optimiser differentiates a whole filter pass with respect to beta and
// the gyro bias by running it with T = ceres::Jet. The only branches are the reference's
// guards against a zero accelerometer norm and a zero gradient (where the normalisation
// would divide by zero); they compare values, so derivatives flow through every other step.
// Generic math (std::sqrt for double, ceres::sqrt for Jet by argument-dependent lookup); this
// header names no Ceres type.
//
// Frames: the orientation is sensor-to-world (Hamilton, w-x-y-z), world z up, accelerometer
// specific force (+9.81 m/s^2 along up at rest). Without a magnetometer the heading is
// unobservable: it stays that of the initial state, plus gyro drift.
//
// Threads: a filter object is not synchronised; distinct objects may run on distinct threads.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/data/imu_recording.h"

namespace puttkin::estimation {

/// How the rotation between two samples is taken from the gyroscope.
enum class GyroIntegration {
  /// The rate of sample k over [t_{k-1}, t_k]: x-io's MadgwickAHRSupdateIMU exactly. This
  /// is right when each sample is the mean rate over the interval that ends at its time.
  /// Every update advances one period, so the orientation set by setState is that of one
  /// period before the first sample's time.
  LatestSample,
  /// The mean of samples k-1 and k over [t_{k-1}, t_k] (the trapezoid rule): second-order
  /// accurate when sample k stands for the rate around t_k (an instant, or a mean over an
  /// interval centred on t_k). MTw samples are interval means (docs/PIPELINES.md), and there
  /// the latest sample alone lags by half a period. The two modes differ by a half-period shift
  /// of the output in time: which one fits is a question of the data's time stamps (on
  /// BROAD, time-aligned by its authors, LatestSample fits; docs/MADGWICK_VALIDATION.md).
  /// Before the first update after a reset or setState there is no sample k-1: that first
  /// update only records its gyro sample and leaves the orientation as set, which is then
  /// the orientation at that sample's time.
  IntervalMean,
};

/// Parameters of the filter. T is double, or ceres::Jet to differentiate with respect to
/// beta and the gyro bias.
template <typename T>
struct MadgwickParams {
  /// Gain of the accelerometer correction, rad/s (>= 0): the magnitude of the quaternion
  /// rate |dq/dt| given to the gradient step. Since |dq/dt| = |w|/2, a tilt error shrinks
  /// at up to 2 * beta rad/s. 0 integrates the gyroscope only. Default 0.1, the published
  /// default of x-io's and the ahrs package's implementations; the pipelines tune it.
  T beta_rad_s = T(0.1);
  /// Time between samples, s (> 0). Default 0.01 (100 Hz, the MTw's rate).
  double samplePeriod_s = 0.01;
  /// Subtracted from every gyroscope sample, rad/s, sensor frame. Default zero.
  Eigen::Matrix<T, 3, 1> gyroBias_rad_s = Eigen::Matrix<T, 3, 1>::Zero();
  /// Default IntervalMean: Puttkin's sensors are MTw, and its time sync aligns the gyro rate
  /// itself with the optical angular speed, which makes sample k the rate at t_k
  /// (docs/MADGWICK_VALIDATION.md). LatestSample reproduces the published code.
  GyroIntegration gyroIntegration = GyroIntegration::IntervalMean;
};

/// Everything the filter remembers between samples.
template <typename T>
struct MadgwickState {
  /// Sensor-to-world orientation, unit norm.
  Eigen::Quaternion<T> sensorToWorld = Eigen::Quaternion<T>::Identity();
  /// IntervalMean only: the previous gyroscope sample as measured (bias not removed), rad/s;
  /// empty until the first update after a reset or setState.
  std::optional<Eigen::Matrix<T, 3, 1>> previousGyro_rad_s;
};

/// The orientation at the start of a recording from its static window (docs/PIPELINES.md):
/// roll and pitch put the mean specific force over rows [firstSample, firstSample +
/// sampleCount) of `acc_m_s2` along world +z, and the yaw is 0 (Z-Y-X angles: q = Rz(0)
/// Ry(pitch) Rx(roll); at pitch +-90 deg the roll is taken as 0). Throws
/// std::invalid_argument when the window is empty or extends past the last row, holds a
/// non-finite value, or its mean is the zero vector.
Eigen::Quaterniond tiltFromStaticWindow(const Eigen::MatrixX3d& acc_m_s2, std::size_t firstSample,
                                        std::size_t sampleCount);

/// The orientation with yaw 0 whose roll and pitch put the specific force `atRest_m_s2`
/// (sensor frame, nonzero) along world +z: the core of tiltFromStaticWindow(), in T so that
/// the optimiser can differentiate it with respect to an accelerometer bias subtracted from
/// the mean. At rest f = R^T (0, 0, g); with R = Ry(pitch) Rx(roll) that is
/// g (-sin pitch, sin roll cos pitch, cos roll cos pitch).
template <typename T>
Eigen::Quaternion<T> tiltFromSpecificForce(const Eigen::Matrix<T, 3, 1>& atRest_m_s2) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T halfRoll_rad = 0.5 * atan2(atRest_m_s2.y(), atRest_m_s2.z());
  const T halfPitch_rad = 0.5 * atan2(-atRest_m_s2.x(), sqrt(atRest_m_s2.y() * atRest_m_s2.y() +
                                                             atRest_m_s2.z() * atRest_m_s2.z()));
  const Eigen::Quaternion<T> pitch(cos(halfPitch_rad), T(0), sin(halfPitch_rad), T(0));
  const Eigen::Quaternion<T> roll(cos(halfRoll_rad), sin(halfRoll_rad), T(0), T(0));
  return pitch * roll;
}

template <typename T>
class MadgwickImuFilter {
 public:
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Quaternion = Eigen::Quaternion<T>;

  /// Starts at the identity orientation. Throws std::invalid_argument when beta is negative
  /// or not finite, or the sample period is not positive and finite.
  explicit MadgwickImuFilter(const MadgwickParams<T>& params = {});

  const MadgwickParams<T>& params() const { return params_; }
  const MadgwickState<T>& state() const { return state_; }
  /// Sets the state; the orientation is normalised. Throws std::invalid_argument when the
  /// orientation's norm is zero or not finite.
  void setState(const MadgwickState<T>& state);
  /// Back to the identity orientation, with no previous sample.
  void resetState() { state_ = MadgwickState<T>{}; }

  /// One sample: gyroscope rate (rad/s) and specific force (m/s^2, any scale: only its
  /// direction is used), sensor frame. An accelerometer sample of zero norm applies no
  /// correction (as in the reference), nor does a NaN one; any other non-finite input makes
  /// the state NaN (updateBatch checks its input, this call does not).
  void update(const Vector3& gyro_rad_s, const Vector3& acc_m_s2);

  /// Updates with every row in turn and returns the orientation after each (row k is the
  /// state after sample k); the state continues from the last row. Throws
  /// std::invalid_argument when the row counts differ or a value is not finite.
  std::vector<Quaternion> updateBatch(const Eigen::MatrixX3d& gyro_rad_s,
                                      const Eigen::MatrixX3d& acc_m_s2);
  /// The same over a whole recording. Also throws std::invalid_argument when it lacks
  /// gyroscope or accelerometer data, or its rate differs from 1 / samplePeriod_s by more
  /// than 0.1 %.
  std::vector<Quaternion> updateBatch(const ImuRecording& recording);

 private:
  MadgwickParams<T> params_;
  MadgwickState<T> state_;
};

// ---------------------------------------------------------------------------------------
// Implementation
// ---------------------------------------------------------------------------------------

template <typename T>
MadgwickImuFilter<T>::MadgwickImuFilter(const MadgwickParams<T>& params) : params_(params) {
  const T infinity(std::numeric_limits<double>::infinity());
  if (!(params.beta_rad_s >= T(0) && params.beta_rad_s < infinity)) {
    throw std::invalid_argument("Madgwick beta must be finite and >= 0 rad/s");
  }
  if (!(params.samplePeriod_s > 0.0 && std::isfinite(params.samplePeriod_s))) {
    throw std::invalid_argument("Madgwick sample period must be finite and > 0 s");
  }
}

template <typename T>
void MadgwickImuFilter<T>::setState(const MadgwickState<T>& state) {
  using std::sqrt;
  const T normSquared = state.sensorToWorld.coeffs().squaredNorm();
  if (!(normSquared > T(0) && normSquared < T(std::numeric_limits<double>::infinity()))) {
    throw std::invalid_argument("Madgwick state: orientation norm is zero or not finite");
  }
  state_ = state;
  state_.sensorToWorld.coeffs() *= T(1) / sqrt(normSquared);
}

template <typename T>
void MadgwickImuFilter<T>::update(const Vector3& gyro_rad_s, const Vector3& acc_m_s2) {
  using std::sqrt;
  Vector3 rate_rad_s;
  if (params_.gyroIntegration == GyroIntegration::IntervalMean) {
    if (!state_.previousGyro_rad_s) {
      state_.previousGyro_rad_s = gyro_rad_s;
      return;
    }
    rate_rad_s = 0.5 * (*state_.previousGyro_rad_s + gyro_rad_s) - params_.gyroBias_rad_s;
    state_.previousGyro_rad_s = gyro_rad_s;
  } else {
    rate_rad_s = gyro_rad_s - params_.gyroBias_rad_s;
  }

  // Operation order and (spelled-out) names follow MadgwickAHRSupdateIMU, so that the
  // double version rounds as the reference does.
  T q0 = state_.sensorToWorld.w();
  T q1 = state_.sensorToWorld.x();
  T q2 = state_.sensorToWorld.y();
  T q3 = state_.sensorToWorld.z();
  const T& gx = rate_rad_s.x();
  const T& gy = rate_rad_s.y();
  const T& gz = rate_rad_s.z();

  // Quaternion rate from the gyroscope: 1/2 q (x) (0, w).
  T qDot1 = 0.5 * (-q1 * gx - q2 * gy - q3 * gz);
  T qDot2 = 0.5 * (q0 * gx + q2 * gz - q3 * gy);
  T qDot3 = 0.5 * (q0 * gy - q1 * gz + q3 * gx);
  T qDot4 = 0.5 * (q0 * gz + q1 * gy - q2 * gx);

  const T accNormSquared = acc_m_s2.squaredNorm();
  if (accNormSquared > T(0)) {
    const T accRecipNorm = T(1) / sqrt(accNormSquared);
    const T ax = acc_m_s2.x() * accRecipNorm;
    const T ay = acc_m_s2.y() * accRecipNorm;
    const T az = acc_m_s2.z() * accRecipNorm;

    const T twoQ0 = 2.0 * q0;
    const T twoQ1 = 2.0 * q1;
    const T twoQ2 = 2.0 * q2;
    const T twoQ3 = 2.0 * q3;
    const T fourQ0 = 4.0 * q0;
    const T fourQ1 = 4.0 * q1;
    const T fourQ2 = 4.0 * q2;
    const T eightQ1 = 8.0 * q1;
    const T eightQ2 = 8.0 * q2;
    const T q0q0 = q0 * q0;
    const T q1q1 = q1 * q1;
    const T q2q2 = q2 * q2;
    const T q3q3 = q3 * q3;

    // Gradient of 1/2 |R(q)^T e_z - a|^2 (simplified with |q| = 1), the corrective step.
    T s0 = fourQ0 * q2q2 + twoQ2 * ax + fourQ0 * q1q1 - twoQ1 * ay;
    T s1 = fourQ1 * q3q3 - twoQ3 * ax + 4.0 * q0q0 * q1 - twoQ0 * ay - fourQ1 + eightQ1 * q1q1 +
           eightQ1 * q2q2 + fourQ1 * az;
    T s2 = 4.0 * q0q0 * q2 + twoQ0 * ax + fourQ2 * q3q3 - twoQ3 * ay - fourQ2 + eightQ2 * q1q1 +
           eightQ2 * q2q2 + fourQ2 * az;
    T s3 = 4.0 * q1q1 * q3 - twoQ1 * ax + 4.0 * q2q2 * q3 - twoQ2 * ay;
    // A zero gradient (the estimate already agrees with the accelerometer) has no
    // direction; the C code divides 0 by 0 there, the ahrs package skips the step.
    const T stepNormSquared = s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3;
    if (stepNormSquared > T(0)) {
      const T stepRecipNorm = T(1) / sqrt(stepNormSquared);
      s0 *= stepRecipNorm;
      s1 *= stepRecipNorm;
      s2 *= stepRecipNorm;
      s3 *= stepRecipNorm;
      qDot1 -= params_.beta_rad_s * s0;
      qDot2 -= params_.beta_rad_s * s1;
      qDot3 -= params_.beta_rad_s * s2;
      qDot4 -= params_.beta_rad_s * s3;
    }
  }

  const double dt_s = params_.samplePeriod_s;
  q0 += qDot1 * dt_s;
  q1 += qDot2 * dt_s;
  q2 += qDot3 * dt_s;
  q3 += qDot4 * dt_s;
  const T recipNorm = T(1) / sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3);
  state_.sensorToWorld = Quaternion(q0 * recipNorm, q1 * recipNorm, q2 * recipNorm, q3 * recipNorm);
}

template <typename T>
std::vector<typename MadgwickImuFilter<T>::Quaternion> MadgwickImuFilter<T>::updateBatch(
    const Eigen::MatrixX3d& gyro_rad_s, const Eigen::MatrixX3d& acc_m_s2) {
  if (gyro_rad_s.rows() != acc_m_s2.rows()) {
    throw std::invalid_argument("Madgwick batch: " + std::to_string(gyro_rad_s.rows()) +
                                " gyroscope rows but " + std::to_string(acc_m_s2.rows()) +
                                " accelerometer rows");
  }
  if (!gyro_rad_s.allFinite() || !acc_m_s2.allFinite()) {
    throw std::invalid_argument("Madgwick batch: input holds a non-finite value");
  }
  std::vector<Quaternion> orientations;
  orientations.reserve(static_cast<std::size_t>(gyro_rad_s.rows()));
  for (Eigen::Index k = 0; k < gyro_rad_s.rows(); ++k) {
    update(gyro_rad_s.row(k).transpose().template cast<T>(),
           acc_m_s2.row(k).transpose().template cast<T>());
    orientations.push_back(state_.sensorToWorld);
  }
  return orientations;
}

template <typename T>
std::vector<typename MadgwickImuFilter<T>::Quaternion> MadgwickImuFilter<T>::updateBatch(
    const ImuRecording& recording) {
  if (!recording.hasGyro || !recording.hasAcc) {
    throw std::invalid_argument("Madgwick batch: the recording lacks gyroscope or accelerometer");
  }
  if (!(std::abs(recording.rate_hz * params_.samplePeriod_s - 1.0) <= 1e-3)) {
    throw std::invalid_argument("Madgwick batch: the recording's rate (" +
                                std::to_string(recording.rate_hz) +
                                " Hz) is not 1 / the filter's sample period (" +
                                std::to_string(1.0 / params_.samplePeriod_s) + " Hz)");
  }
  return updateBatch(recording.gyro_rad_s, recording.acc_m_s2);
}

}  // namespace puttkin::estimation
