#pragma once
// The error model of a simulated IMU, after the Xsens MTw datasheet (docs/SIMULATOR.md,
// "Sensors"), and its application to perfect (interval-mean) sensor outputs.

#include <Eigen/Core>

#include <cstdint>
#include <random>

#include "core/sim/simulator_degrees.h"

namespace puttkin::sim {

/// Error magnitudes of one IMU type (1-sigma unless stated). SI units; the degrees convert with
/// the error model's own pi (simulator_degrees.h says why).
struct ImuErrorModel {
  double gyroNoiseDensity_rad_s_rtHz = simulatorRadians(0.01, kErrorModelPi);  ///< 0.01 deg/s/rtHz
  double accNoiseDensity_m_s2_rtHz = 200e-6 * 9.80665;                         ///< 200 ug/rtHz
  double gyroTurnOnBias_rad_s = simulatorRadians(0.2, kErrorModelPi);  ///< residual after warm-up
  double accTurnOnBias_m_s2 = 0.02;      ///< accelerometer calibration residual
  double gyroBiasWalk_rad_s_rts = 5e-6;  ///< drift of the bias; ~10 deg/h over a minute
  double accBiasWalk_m_s2_rts = 1e-4;    ///< ~0.1 mg stability over a minute
  double scaleFactor = 1e-3;             ///< relative scale error per axis
  double misalignment_rad = simulatorRadians(0.1, kErrorModelPi);  ///< axis alignment error
  double gyroFullScale_rad_s = simulatorRadians(2000.0, kErrorModelPi);
  double accFullScale_m_s2 = 160.0;

  /// No errors at all (full-scale clipping kept): the kinematic truth, averaged.
  static ImuErrorModel perfect();
  /// Every error magnitude times `factor` (robustness sessions use 3).
  ImuErrorModel scaled(double factor) const;
};

/// The errors one IMU has in one trial, drawn from an ImuErrorModel.
struct ImuErrorDraw {
  Eigen::Vector3d gyroBias_rad_s = Eigen::Vector3d::Zero();  ///< at the start of the trial
  Eigen::Vector3d accBias_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d gyroMisalignment = Eigen::Matrix3d::Identity();  ///< (I + scale + skew)
  Eigen::Matrix3d accMisalignment = Eigen::Matrix3d::Identity();
};

ImuErrorDraw drawImuErrors(const ImuErrorModel& model, std::mt19937_64& random);

/// Applies the errors to perfect interval-mean outputs sampled at `rate_hz` (rows are
/// samples): measured = M * true + bias(t) + white noise, clipped to full scale. The bias
/// walks from the drawn start value; `gyroBias_rad_s` / `accBias_m_s2` receive the bias of
/// every sample (N x 3), which the truth files record.
void applyImuErrors(const ImuErrorModel& model, const ImuErrorDraw& draw, double rate_hz,
                    std::mt19937_64& random, Eigen::MatrixX3d& gyro_rad_s,
                    Eigen::MatrixX3d& acc_m_s2, Eigen::MatrixX3d& gyroBias_rad_s,
                    Eigen::MatrixX3d& accBias_m_s2);

}  // namespace puttkin::sim
