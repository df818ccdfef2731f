#include "core/common/rotation.h"
#include "core/common/units.h"
#include "core/estimation/madgwick.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "core/io/imu_readers.h"
#include "core/io/text.h"
#include "tests/test_support.h"

namespace puttkin::estimation {
namespace {

constexpr double kGravity_m_s2 = 9.81;

/// Rotation angle between two orientations, deg (q and -q are the same orientation).
double angleBetween_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond difference = a.conjugate() * b;
  return 2.0 * std::atan2(difference.vec().norm(), std::abs(difference.w())) * kRadToDeg;
}

/// Specific force at rest in the sensor frame of `sensorToWorld`.
Eigen::Vector3d restingSpecificForce(const Eigen::Quaterniond& sensorToWorld) {
  return sensorToWorld.conjugate() * Eigen::Vector3d(0.0, 0.0, kGravity_m_s2);
}

/// Angle between the world's up as the orientation sees it and the measured specific force.
double tiltError_rad(const Eigen::Quaterniond& sensorToWorld, const Eigen::Vector3d& acc_m_s2) {
  const Eigen::Vector3d up = sensorToWorld.conjugate() * Eigen::Vector3d::UnitZ();
  return std::atan2(up.cross(acc_m_s2).norm(), up.dot(acc_m_s2));
}

MadgwickParams<double> paramsWith(double beta_rad_s, GyroIntegration integration) {
  MadgwickParams<double> params;
  params.beta_rad_s = beta_rad_s;
  params.gyroIntegration = integration;
  return params;
}

// ---------------------------------------------------------------------------------------
// Against the published implementation on real data
// ---------------------------------------------------------------------------------------

/// A numeric CSV with a header row, as columns by name.
std::map<std::string, std::vector<double>> readNumericCsv(const std::string& path) {
  const std::string content = io::readFileBytes(path);
  const std::vector<io::TextLine> lines = io::splitLines(content);
  std::vector<std::string> names;
  for (std::string_view name : io::splitFields(lines.at(0).text, ',')) names.emplace_back(name);
  std::map<std::string, std::vector<double>> columns;
  for (std::size_t row = 1; row < lines.size(); ++row) {
    const std::vector<std::string_view> fields = io::splitFields(lines[row].text, ',');
    if (fields.size() != names.size()) {
      throw std::runtime_error(path + ": line " + std::to_string(lines[row].number) +
                               " has the wrong number of fields");
    }
    for (std::size_t c = 0; c < names.size(); ++c) {
      columns[names[c]].push_back(io::parseCell(fields[c]).value);
    }
  }
  return columns;
}

TEST(MadgwickReferenceVectors, LatestSampleMatchesPublishedDoubleImuUpdateOnRealXsensData) {
  const auto recordingPath =
      test::externalData("opensim-core/xsens/MT_012005D6_031-000_00B421AF.txt");
  const auto vectorsPath =
      test::externalData("madgwick-reference-vectors/xsens_00B421AF_madgwick_beta0.1_100Hz.csv");
  PUTTKIN_REQUIRE_EXTERNAL(recordingPath);
  PUTTKIN_REQUIRE_EXTERNAL(vectorsPath);
  const ImuRecording recording =
      io::readXsensMtManager(io::readFileBytes(recordingPath.string()), recordingPath.string());
  auto reference = readNumericCsv(vectorsPath.string());

  // The reference was computed from the same file's numbers: check that we read them alike.
  const std::size_t rows = reference.at("sample").size();
  ASSERT_EQ(recording.size(), rows);
  const std::array<const char*, 3> gyroColumns = {"gx_rad_s", "gy_rad_s", "gz_rad_s"};
  const std::array<const char*, 3> accColumns = {"ax_m_s2", "ay_m_s2", "az_m_s2"};
  for (std::size_t k = 0; k < rows; ++k) {
    for (Eigen::Index axis = 0; axis < 3; ++axis) {
      const auto r = static_cast<Eigen::Index>(k);
      ASSERT_EQ(recording.gyro_rad_s(r, axis), reference.at(gyroColumns[axis])[k]) << "row " << k;
      ASSERT_EQ(recording.acc_m_s2(r, axis), reference.at(accColumns[axis])[k]) << "row " << k;
    }
  }

  // The README's settings: beta 0.1, 100 Hz, q = identity, row k = state after sample k.
  MadgwickImuFilter<double> filter(paramsWith(0.1, GyroIntegration::LatestSample));
  const std::vector<Eigen::Quaterniond> estimate = filter.updateBatch(recording);
  ASSERT_EQ(estimate.size(), rows);
  double maxDifference = 0.0;
  for (std::size_t k = 0; k < rows; ++k) {
    const Eigen::Vector4d published(
        reference.at("imu_ahrs_f64_w")[k], reference.at("imu_ahrs_f64_x")[k],
        reference.at("imu_ahrs_f64_y")[k], reference.at("imu_ahrs_f64_z")[k]);
    const Eigen::Vector4d ours(estimate[k].w(), estimate[k].x(), estimate[k].y(), estimate[k].z());
    maxDifference = std::max(maxDifference, (ours - published).cwiseAbs().maxCoeff());
  }
  std::cout << "max |q_ours - q_imu_ahrs_f64| per component over " << rows
            << " samples: " << maxDifference << "\n";
  EXPECT_LE(maxDifference, 1e-9);
}

// ---------------------------------------------------------------------------------------
// Gyro integration (beta = 0) against a known rotation
// ---------------------------------------------------------------------------------------

constexpr double kSamplePeriod_s = 0.01;
constexpr std::size_t kSamples = 1001;  // 10 s at 100 Hz

/// One axis of a body-frame angular velocity: offset + amplitude sin(2 pi f t + phase).
struct SineRate {
  double offset_rad_s, amplitude_rad_s, frequency_hz, phase_rad;
  double at(double t_s) const {
    return offset_rad_s + amplitude_rad_s * std::sin(2.0 * kPi * frequency_hz * t_s + phase_rad);
  }
  /// Mean over [t - period/2, t + period/2]: the sine shrinks by sinc(pi f period).
  double intervalMean(double t_s, double period_s) const {
    const double halfAngle = kPi * frequency_hz * period_s;
    const double shrink = halfAngle == 0.0 ? 1.0 : std::sin(halfAngle) / halfAngle;
    return offset_rad_s +
           amplitude_rad_s * shrink * std::sin(2.0 * kPi * frequency_hz * t_s + phase_rad);
  }
};
using BodyRate = std::array<SineRate, 3>;

struct SyntheticMotion {
  Eigen::MatrixX3d gyro_rad_s;            ///< interval means centred on each sample time
  Eigen::MatrixX3d acc_m_s2;              ///< specific force at rest in the true orientation
  std::vector<Eigen::Quaterniond> truth;  ///< at each sample time
};

/// The truth from 100 exponential-map steps per sample (rate at each step's midpoint).
SyntheticMotion simulate(const BodyRate& rate, const Eigen::Quaterniond& start) {
  constexpr int kStepsPerSample = 100;
  const double step_s = kSamplePeriod_s / kStepsPerSample;
  const auto rateAt = [&](double t_s) {
    return Eigen::Vector3d(rate[0].at(t_s), rate[1].at(t_s), rate[2].at(t_s));
  };
  SyntheticMotion motion;
  motion.gyro_rad_s.resize(kSamples, 3);
  motion.acc_m_s2.resize(kSamples, 3);
  Eigen::Quaterniond orientation = start;
  for (std::size_t k = 0; k < kSamples; ++k) {
    const double t_s = static_cast<double>(k) * kSamplePeriod_s;
    if (k > 0) {
      for (int s = 0; s < kStepsPerSample; ++s) {
        const double midpoint_s = t_s - kSamplePeriod_s + (s + 0.5) * step_s;
        orientation =
            (orientation * quaternionFromRotationVectorViaAngleAxis(rateAt(midpoint_s) * step_s))
                .normalized();
      }
    }
    motion.truth.push_back(orientation);
    const auto r = static_cast<Eigen::Index>(k);
    for (Eigen::Index axis = 0; axis < 3; ++axis) {
      motion.gyro_rad_s(r, axis) = rate[axis].intervalMean(t_s, kSamplePeriod_s);
    }
    motion.acc_m_s2.row(r) = restingSpecificForce(orientation).transpose();
  }
  return motion;
}

/// Largest angle between the filter's output and the truth, deg, starting from the truth at
/// t = 0. In LatestSample mode every update advances one period, so the first sample fed is
/// that of t = dt, and the output lags the sample index by one.
double maxGyroIntegrationError_deg(const SyntheticMotion& motion, GyroIntegration integration) {
  MadgwickImuFilter<double> filter(paramsWith(0.0, integration));
  filter.setState({motion.truth.front(), std::nullopt});
  const Eigen::Index skipped = integration == GyroIntegration::LatestSample ? 1 : 0;
  const Eigen::Index fed = motion.gyro_rad_s.rows() - skipped;
  const std::vector<Eigen::Quaterniond> estimate =
      filter.updateBatch(motion.gyro_rad_s.bottomRows(fed), motion.acc_m_s2.bottomRows(fed));
  double worst_deg = 0.0;
  for (std::size_t k = 0; k < estimate.size(); ++k) {
    worst_deg = std::max(worst_deg, angleBetween_deg(estimate[k], motion.truth[k + skipped]));
  }
  return worst_deg;
}

const Eigen::Quaterniond kTiltedStart(
    Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()));

TEST(MadgwickGyroIntegration, ConstantRateWithBetaZeroFollowsTheExactRotation) {
  const BodyRate constant = {{{0.3, 0.0, 0.0, 0.0}, {-0.5, 0.0, 0.0, 0.0}, {0.8, 0.0, 0.0, 0.0}}};
  const SyntheticMotion motion = simulate(constant, kTiltedStart);
  // A constant rate has a closed form: q(t) = q0 exp(w t / 2).
  const Eigen::Vector3d rate_rad_s(0.3, -0.5, 0.8);
  for (std::size_t k = 0; k < kSamples; k += 100) {
    const double t_s = static_cast<double>(k) * kSamplePeriod_s;
    ASSERT_LT(
        angleBetween_deg(motion.truth[k],
                         kTiltedStart * quaternionFromRotationVectorViaAngleAxis(rate_rad_s * t_s)),
        1e-9);
  }
  EXPECT_LT(maxGyroIntegrationError_deg(motion, GyroIntegration::IntervalMean), 0.05);
  EXPECT_LT(maxGyroIntegrationError_deg(motion, GyroIntegration::LatestSample), 0.05);
}

TEST(MadgwickGyroIntegration, TimeVaryingRateWithBetaZeroFollowsTheTruthInIntervalMeanMode) {
  const BodyRate varying = {{{0.1, 0.8, 0.5, 0.0}, {0.0, 0.6, 0.3, 1.2}, {0.4, 0.5, 0.7, 1.0}}};
  const SyntheticMotion motion = simulate(varying, kTiltedStart);
  const double intervalMean_deg =
      maxGyroIntegrationError_deg(motion, GyroIntegration::IntervalMean);
  const double latestSample_deg =
      maxGyroIntegrationError_deg(motion, GyroIntegration::LatestSample);
  std::cout << "gyro integration over 10 s, max error: interval mean " << intervalMean_deg
            << " deg, latest sample " << latestSample_deg << " deg\n";
  EXPECT_LT(intervalMean_deg, 0.05);
  // Why the mode exists: the latest sample alone lags the centred samples by half a period.
  EXPECT_GT(latestSample_deg, 2.0 * intervalMean_deg);
}

TEST(MadgwickGyroIntegration, IntervalMeanIsLatestSampleFedTheMeanOfConsecutiveSamples) {
  const BodyRate varying = {{{0.1, 0.8, 0.5, 0.0}, {0.0, 0.6, 0.3, 1.2}, {0.4, 0.5, 0.7, 1.0}}};
  const SyntheticMotion motion = simulate(varying, kTiltedStart);
  MadgwickParams<double> params = paramsWith(0.05, GyroIntegration::IntervalMean);
  params.gyroBias_rad_s = Eigen::Vector3d(0.01, -0.02, 0.03);
  MadgwickImuFilter<double> intervalMean(params);
  const std::vector<Eigen::Quaterniond> fromMeans =
      intervalMean.updateBatch(motion.gyro_rad_s, motion.acc_m_s2);

  const Eigen::Index n = motion.gyro_rad_s.rows();
  const Eigen::MatrixX3d consecutiveMeans =
      0.5 * (motion.gyro_rad_s.topRows(n - 1) + motion.gyro_rad_s.bottomRows(n - 1));
  params.gyroIntegration = GyroIntegration::LatestSample;
  MadgwickImuFilter<double> latestSample(params);
  const std::vector<Eigen::Quaterniond> fromLatest =
      latestSample.updateBatch(consecutiveMeans, motion.acc_m_s2.bottomRows(n - 1));

  // The first sample only primes the mean: the orientation stays as set.
  EXPECT_EQ(fromMeans.front().coeffs(), Eigen::Quaterniond::Identity().coeffs());
  for (std::size_t k = 1; k < fromMeans.size(); ++k) {
    ASSERT_EQ(fromMeans[k].coeffs(), fromLatest[k - 1].coeffs()) << "sample " << k;
  }
}

// ---------------------------------------------------------------------------------------
// Accelerometer correction
// ---------------------------------------------------------------------------------------

// beta is the norm of a quaternion rate, and an angle changes at twice the quaternion's
// rate (|dq/dt| = |w| / 2): a normalised gradient step closes a tilt error at a constant
// 2 * beta rad/s (slightly less when the sensor is tilted, where part of the step is along
// q and is normalised away), then chatters within one step, 2 * beta * dt.
TEST(MadgwickAccelerometerCorrection,
     StaticTiltErrorFallsAtTwiceBetaUntilItReachesTheAccelerometer) {
  constexpr double kBeta_rad_s = 0.02;
  constexpr double kInitialError_rad = 0.2;
  for (const double trueRoll_rad : {0.0, 0.5, 1.2}) {
    SCOPED_TRACE("true roll " + std::to_string(trueRoll_rad) + " rad");
    const Eigen::Quaterniond truth(Eigen::AngleAxisd(trueRoll_rad, Eigen::Vector3d::UnitX()));
    const Eigen::Vector3d acc_m_s2 = restingSpecificForce(truth);
    const Eigen::Quaterniond start =
        Eigen::Quaterniond(
            Eigen::AngleAxisd(kInitialError_rad, Eigen::Vector3d(0.3, 1.0, 0.0).normalized())) *
        truth;
    MadgwickImuFilter<double> filter(paramsWith(kBeta_rad_s, GyroIntegration::LatestSample));
    filter.setState({start, std::nullopt});
    ASSERT_NEAR(tiltError_rad(start, acc_m_s2), kInitialError_rad, 1e-12);

    const double convergenceTime_s = kInitialError_rad / (2.0 * kBeta_rad_s);  // 5 s
    const auto samples = static_cast<int>(2.0 * convergenceTime_s / kSamplePeriod_s);
    for (int k = 1; k <= samples; ++k) {
      filter.update(Eigen::Vector3d::Zero(), acc_m_s2);
      const double t_s = k * kSamplePeriod_s;
      const double error_rad = tiltError_rad(filter.state().sensorToWorld, acc_m_s2);
      if (t_s <= 0.8 * convergenceTime_s) {
        const double closingRate_rad_s = (kInitialError_rad - error_rad) / t_s;
        ASSERT_GT(closingRate_rad_s, 1.8 * kBeta_rad_s) << "t = " << t_s << " s";
        ASSERT_LT(closingRate_rad_s, 2.0 * kBeta_rad_s + 1e-9) << "t = " << t_s << " s";
      } else if (t_s >= 1.15 * convergenceTime_s) {
        ASSERT_LT(error_rad, 2.0 * kBeta_rad_s * kSamplePeriod_s) << "t = " << t_s << " s";
      }
    }
  }
}

TEST(MadgwickAccelerometerCorrection, ZeroAccelerometerAndZeroGradientApplyNoCorrection) {
  const Eigen::Vector3d gyro_rad_s(0.2, -0.1, 0.3);
  MadgwickImuFilter<double> gyroOnly(paramsWith(0.0, GyroIntegration::LatestSample));
  gyroOnly.update(gyro_rad_s, Eigen::Vector3d::Zero());

  MadgwickImuFilter<double> zeroAcc(paramsWith(0.5, GyroIntegration::LatestSample));
  zeroAcc.update(gyro_rad_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(zeroAcc.state().sensorToWorld.coeffs(), gyroOnly.state().sensorToWorld.coeffs());

  // Level and at rest: the estimate already agrees with the accelerometer, the gradient is 0.
  MadgwickImuFilter<double> agreeing(paramsWith(0.5, GyroIntegration::LatestSample));
  agreeing.update(gyro_rad_s, Eigen::Vector3d(0.0, 0.0, kGravity_m_s2));
  EXPECT_EQ(agreeing.state().sensorToWorld.coeffs(), gyroOnly.state().sensorToWorld.coeffs());
}

// ---------------------------------------------------------------------------------------
// ceres::Jet: the optimiser's path
// ---------------------------------------------------------------------------------------

using Jet4 = ceres::Jet<double, 4>;  // derivatives by beta, bias x, bias y, bias z

struct DifferentiableInputs {
  double beta_rad_s = 0.05;
  Eigen::Vector3d bias_rad_s{0.01, -0.02, 0.005};
};

/// A motion whose accelerometer also feels linear acceleration, started with a tilt error,
/// so that the correction acts with a non-zero gradient at every sample.
SyntheticMotion differentiableMotion() {
  const BodyRate varying = {{{0.1, 0.8, 0.5, 0.0}, {0.0, 0.6, 0.3, 1.2}, {0.4, 0.5, 0.7, 1.0}}};
  SyntheticMotion motion = simulate(varying, kTiltedStart);
  for (Eigen::Index k = 0; k < motion.acc_m_s2.rows(); ++k) {
    const double t_s = static_cast<double>(k) * kSamplePeriod_s;
    motion.acc_m_s2.row(k) +=
        Eigen::RowVector3d(std::sin(3.0 * t_s), 0.5 * std::cos(2.0 * t_s), 0.0);
  }
  return motion;
}

const Eigen::Quaterniond kWrongStart(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));

std::vector<Eigen::Quaterniond> runDouble(const SyntheticMotion& motion,
                                          const DifferentiableInputs& inputs) {
  MadgwickParams<double> params;
  params.beta_rad_s = inputs.beta_rad_s;
  params.gyroBias_rad_s = inputs.bias_rad_s;
  MadgwickImuFilter<double> filter(params);
  filter.setState({kWrongStart * motion.truth.front(), std::nullopt});
  return filter.updateBatch(motion.gyro_rad_s, motion.acc_m_s2);
}

TEST(MadgwickJet, JetPassEqualsDoublePassAndItsDerivativesEqualFiniteDifferences) {
  const SyntheticMotion motion = differentiableMotion();
  const DifferentiableInputs inputs;

  MadgwickParams<Jet4> params;
  params.beta_rad_s = Jet4(inputs.beta_rad_s, 0);
  for (int axis = 0; axis < 3; ++axis)
    params.gyroBias_rad_s[axis] = Jet4(inputs.bias_rad_s[axis], 1 + axis);
  MadgwickImuFilter<Jet4> jetFilter(params);
  jetFilter.setState({(kWrongStart * motion.truth.front()).cast<Jet4>(), std::nullopt});
  const std::vector<Eigen::Quaternion<Jet4>> jets =
      jetFilter.updateBatch(motion.gyro_rad_s, motion.acc_m_s2);
  const std::vector<Eigen::Quaterniond> doubles = runDouble(motion, inputs);

  ASSERT_EQ(jets.size(), doubles.size());
  double worstValueDifference = 0.0;
  for (std::size_t k = 0; k < jets.size(); ++k) {
    for (int c = 0; c < 4; ++c) {
      worstValueDifference =
          std::max(worstValueDifference, std::abs(jets[k].coeffs()[c].a - doubles[k].coeffs()[c]));
    }
  }
  EXPECT_LE(worstValueDifference, 1e-12);

  // Central differences of the double pass, at the middle and at the end of the pass.
  constexpr double kStep = 1e-6;
  const std::array<std::function<void(DifferentiableInputs&, double)>, 4> perturb = {
      [](DifferentiableInputs& in, double h) { in.beta_rad_s += h; },
      [](DifferentiableInputs& in, double h) { in.bias_rad_s.x() += h; },
      [](DifferentiableInputs& in, double h) { in.bias_rad_s.y() += h; },
      [](DifferentiableInputs& in, double h) { in.bias_rad_s.z() += h; }};
  double worstRelativeError = 0.0;
  for (int parameter = 0; parameter < 4; ++parameter) {
    DifferentiableInputs plus = inputs, minus = inputs;
    perturb[parameter](plus, kStep);
    perturb[parameter](minus, -kStep);
    const std::vector<Eigen::Quaterniond> up = runDouble(motion, plus);
    const std::vector<Eigen::Quaterniond> down = runDouble(motion, minus);
    for (const std::size_t k : {jets.size() / 2, jets.size() - 1}) {
      Eigen::Vector4d analytic, numeric;
      for (int c = 0; c < 4; ++c) {
        analytic[c] = jets[k].coeffs()[c].v[parameter];
        numeric[c] = (up[k].coeffs()[c] - down[k].coeffs()[c]) / (2.0 * kStep);
      }
      ASSERT_GT(analytic.norm(), 1e-3) << "parameter " << parameter << " has no effect";
      worstRelativeError = std::max(worstRelativeError,
                                    (analytic - numeric).cwiseAbs().maxCoeff() / analytic.norm());
    }
  }
  std::cout << "Jet vs double: max value difference " << worstValueDifference
            << ", max relative derivative error vs central differences " << worstRelativeError
            << "\n";
  EXPECT_LT(worstRelativeError, 1e-6);
}

// ---------------------------------------------------------------------------------------
// Initialisation and argument checks
// ---------------------------------------------------------------------------------------

TEST(MadgwickInitialisation, TiltFromStaticWindowRecoversRollAndPitchWithYawZero) {
  const Eigen::Quaterniond truth =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitX()));
  Eigen::MatrixX3d acc_m_s2(50, 3);
  for (Eigen::Index k = 0; k < acc_m_s2.rows(); ++k) {
    // Tremor that averages out over the window.
    const double tremor = 0.05 * ((k % 2 == 0) ? 1.0 : -1.0);
    acc_m_s2.row(k) =
        restingSpecificForce(truth).transpose() + Eigen::RowVector3d(tremor, -tremor, tremor);
  }
  acc_m_s2.row(0).setConstant(100.0);  // not in the window

  const Eigen::Quaterniond tilt = tiltFromStaticWindow(acc_m_s2, 2, 48);
  EXPECT_LT(tiltError_rad(tilt, restingSpecificForce(truth)), 1e-12);
  const Eigen::Matrix3d rotation = tilt.toRotationMatrix();
  EXPECT_NEAR(rotation(1, 0), 0.0, 1e-15);  // yaw 0: the sensor's x axis has no world y part
  EXPECT_GT(rotation(0, 0), 0.0);
  // The same tilt as the truth with its yaw removed.
  const Eigen::Quaterniond truthWithoutYaw =
      Eigen::Quaterniond(Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitZ())) * truth;
  EXPECT_LT(angleBetween_deg(tilt, truthWithoutYaw), 1e-10);
}

TEST(MadgwickInitialisation, TiltFromStaticWindowRejectsUnusableWindows) {
  Eigen::MatrixX3d acc_m_s2 = Eigen::MatrixX3d::Zero(10, 3);
  EXPECT_THROW(tiltFromStaticWindow(acc_m_s2, 0, 5), std::invalid_argument);  // zero mean
  acc_m_s2.col(2).setConstant(kGravity_m_s2);
  EXPECT_NO_THROW(tiltFromStaticWindow(acc_m_s2, 0, 10));
  EXPECT_THROW(tiltFromStaticWindow(acc_m_s2, 0, 0), std::invalid_argument);
  EXPECT_THROW(tiltFromStaticWindow(acc_m_s2, 5, 6), std::invalid_argument);
  EXPECT_THROW(tiltFromStaticWindow(acc_m_s2, 10, 1), std::invalid_argument);
  acc_m_s2(3, 1) = std::nan("");
  EXPECT_THROW(tiltFromStaticWindow(acc_m_s2, 0, 10), std::invalid_argument);
  EXPECT_NO_THROW(tiltFromStaticWindow(acc_m_s2, 4, 6));
}

TEST(MadgwickArguments, InvalidParametersStatesAndInputsThrow) {
  EXPECT_THROW(MadgwickImuFilter<double>(paramsWith(-0.1, GyroIntegration::IntervalMean)),
               std::invalid_argument);
  EXPECT_THROW(MadgwickImuFilter<double>(paramsWith(std::nan(""), GyroIntegration::IntervalMean)),
               std::invalid_argument);
  MadgwickParams<double> noPeriod;
  noPeriod.samplePeriod_s = 0.0;
  EXPECT_THROW(MadgwickImuFilter<double>{noPeriod}, std::invalid_argument);

  MadgwickImuFilter<double> filter;
  EXPECT_THROW(filter.setState({Eigen::Quaterniond(0, 0, 0, 0), std::nullopt}),
               std::invalid_argument);
  filter.setState({Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0), std::nullopt});
  EXPECT_EQ(filter.state().sensorToWorld.coeffs(), Eigen::Quaterniond::Identity().coeffs());

  const Eigen::MatrixX3d three = Eigen::MatrixX3d::Ones(3, 3);
  EXPECT_THROW(filter.updateBatch(three, Eigen::MatrixX3d::Ones(2, 3)), std::invalid_argument);
  Eigen::MatrixX3d withNan = three;
  withNan(1, 2) = std::nan("");
  EXPECT_THROW(filter.updateBatch(three, withNan), std::invalid_argument);

  ImuRecording recording;
  recording.time_s = {0.0, 0.01, 0.02};
  recording.acc_m_s2 = three;
  recording.gyro_rad_s = three;
  recording.hasAcc = true;
  recording.rate_hz = 100.0;
  EXPECT_THROW(filter.updateBatch(recording), std::invalid_argument);  // no gyroscope
  recording.hasGyro = true;
  EXPECT_EQ(filter.updateBatch(recording).size(), 3u);
  recording.rate_hz = 285.7;
  EXPECT_THROW(filter.updateBatch(recording), std::invalid_argument);
}

TEST(MadgwickState, ResetForgetsOrientationAndThePreviousSample) {
  MadgwickImuFilter<double> filter;  // IntervalMean by default
  ASSERT_EQ(filter.params().gyroIntegration, GyroIntegration::IntervalMean);
  filter.update(Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(filter.state().previousGyro_rad_s.has_value());
  filter.update(Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d::UnitZ());
  ASSERT_GT(angleBetween_deg(filter.state().sensorToWorld, Eigen::Quaterniond::Identity()), 0.1);
  filter.resetState();
  EXPECT_EQ(filter.state().sensorToWorld.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_FALSE(filter.state().previousGyro_rad_s.has_value());
}

}  // namespace
}  // namespace puttkin::estimation
