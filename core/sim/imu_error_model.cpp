#include "core/sim/imu_error_model.h"

#include <algorithm>
#include <cmath>

namespace puttkin::sim {
namespace {

Eigen::Vector3d gaussianVector(std::mt19937_64& random, double sigma) {
  std::normal_distribution<double> normal(0.0, 1.0);
  return sigma * Eigen::Vector3d(normal(random), normal(random), normal(random));
}

// I + diag(scale errors) + a small rotation of the axes (misalignment).
Eigen::Matrix3d drawAxisErrors(const ImuErrorModel& model, std::mt19937_64& random) {
  const Eigen::Vector3d scale = gaussianVector(random, model.scaleFactor);
  const Eigen::Vector3d tilt = gaussianVector(random, model.misalignment_rad);
  Eigen::Matrix3d skew;
  skew << 0, -tilt.z(), tilt.y(), tilt.z(), 0, -tilt.x(), -tilt.y(), tilt.x(), 0;
  return Eigen::Matrix3d::Identity() + scale.asDiagonal().toDenseMatrix() + skew;
}

}  // namespace

ImuErrorModel ImuErrorModel::perfect() {
  ImuErrorModel model;
  model.gyroNoiseDensity_rad_s_rtHz = model.accNoiseDensity_m_s2_rtHz = 0.0;
  model.gyroTurnOnBias_rad_s = model.accTurnOnBias_m_s2 = 0.0;
  model.gyroBiasWalk_rad_s_rts = model.accBiasWalk_m_s2_rts = 0.0;
  model.scaleFactor = model.misalignment_rad = 0.0;
  return model;
}

ImuErrorModel ImuErrorModel::scaled(double factor) const {
  ImuErrorModel model = *this;
  for (double* value :
       {&model.gyroNoiseDensity_rad_s_rtHz, &model.accNoiseDensity_m_s2_rtHz,
        &model.gyroTurnOnBias_rad_s, &model.accTurnOnBias_m_s2, &model.gyroBiasWalk_rad_s_rts,
        &model.accBiasWalk_m_s2_rts, &model.scaleFactor, &model.misalignment_rad}) {
    *value *= factor;
  }
  return model;
}

ImuErrorDraw drawImuErrors(const ImuErrorModel& model, std::mt19937_64& random) {
  ImuErrorDraw draw;
  draw.gyroBias_rad_s = gaussianVector(random, model.gyroTurnOnBias_rad_s);
  draw.accBias_m_s2 = gaussianVector(random, model.accTurnOnBias_m_s2);
  draw.gyroMisalignment = drawAxisErrors(model, random);
  draw.accMisalignment = drawAxisErrors(model, random);
  return draw;
}

void applyImuErrors(const ImuErrorModel& model, const ImuErrorDraw& draw, double rate_hz,
                    std::mt19937_64& random, Eigen::MatrixX3d& gyro_rad_s,
                    Eigen::MatrixX3d& acc_m_s2, Eigen::MatrixX3d& gyroBias_rad_s,
                    Eigen::MatrixX3d& accBias_m_s2) {
  const Eigen::Index samples = gyro_rad_s.rows();
  const double dt = 1.0 / rate_hz;
  // A sample is the mean over one interval, so white noise of density N has sigma N/sqrt(dt).
  const double gyroNoise = model.gyroNoiseDensity_rad_s_rtHz * std::sqrt(rate_hz);
  const double accNoise = model.accNoiseDensity_m_s2_rtHz * std::sqrt(rate_hz);
  gyroBias_rad_s.resize(samples, 3);
  accBias_m_s2.resize(samples, 3);
  Eigen::Vector3d gyroBias = draw.gyroBias_rad_s, accBias = draw.accBias_m_s2;
  for (Eigen::Index k = 0; k < samples; ++k) {
    if (k > 0) {
      gyroBias += gaussianVector(random, model.gyroBiasWalk_rad_s_rts * std::sqrt(dt));
      accBias += gaussianVector(random, model.accBiasWalk_m_s2_rts * std::sqrt(dt));
    }
    gyroBias_rad_s.row(k) = gyroBias.transpose();
    accBias_m_s2.row(k) = accBias.transpose();
    const Eigen::Vector3d gyro = draw.gyroMisalignment * gyro_rad_s.row(k).transpose() + gyroBias +
                                 gaussianVector(random, gyroNoise);
    const Eigen::Vector3d acc = draw.accMisalignment * acc_m_s2.row(k).transpose() + accBias +
                                gaussianVector(random, accNoise);
    gyro_rad_s.row(k) =
        gyro.cwiseMax(-model.gyroFullScale_rad_s).cwiseMin(model.gyroFullScale_rad_s).transpose();
    acc_m_s2.row(k) =
        acc.cwiseMax(-model.accFullScale_m_s2).cwiseMin(model.accFullScale_m_s2).transpose();
  }
}

}  // namespace puttkin::sim
