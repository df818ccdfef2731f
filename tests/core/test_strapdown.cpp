// Strapdown navigation and the heading tie: exact cases (rest, constant acceleration, a
// known yaw), the simulator's truth reproduced from the true orientations and perfect
// sensors, Jets agreeing with doubles and with finite differences, and two Madgwick runs
// put into one navigation frame.

#include "core/common/units.h"
#include "core/estimation/strapdown.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "core/estimation/madgwick.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"
#include "tests/test_support.h"

namespace puttkin::estimation {
namespace {

const model::PutterModel& nominalPutter() {
  static const model::PutterModel putter =
      model::loadPutterModel(test::bundledPutterModelFile()).model;
  return putter;
}

std::size_t sensorIndex(const std::string& name) {
  return *nominalPutter().findSensor(name);
}

/// Perfect sensors and no ring (the ring is vibration, not rigid motion): the outputs are the
/// interval means of the true motion.
sim::SimulatedTrial perfectTrial(std::uint64_t seed) {
  sim::TrialSimulationSettings settings;
  settings.imuErrors = sim::ImuErrorModel::perfect();
  settings.ring.accPerHeadSpeed_m_s2_per_m_s = 0.0;
  settings.ring.gyroPerHeadSpeed_rad_s_per_m_s = 0.0;
  return sim::simulateTrial(nominalPutter(), settings, seed);
}

/// Rotation angle between two orientations, deg (q and -q are the same orientation).
double angleBetween_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond difference = a.conjugate() * b;
  return 2.0 * std::atan2(difference.vec().norm(), std::abs(difference.w())) * kRadToDeg;
}

Eigen::Quaterniond yaw(double angle_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()));
}

/// A fixed tilted orientation for the exact cases.
Eigen::Quaterniond tilted() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()));
}

TEST(Strapdown, AtRestWithTheBiasRemovedNothingMoves) {
  const Eigen::Quaterniond sensorToNav = tilted();
  const Eigen::Vector3d bias_m_s2(0.03, -0.02, 0.05);
  const Eigen::Vector3d atRest_m_s2 =
      sensorToNav.conjugate() * Eigen::Vector3d(0.0, 0.0, kNavigationGravity_m_s2) + bias_m_s2;
  const Eigen::MatrixX3d force_m_s2 = atRest_m_s2.transpose().replicate(200, 1);
  const NavigationSolution<double> solution = integrateStrapdown(
      std::vector<Eigen::Quaterniond>(200, sensorToNav), force_m_s2, bias_m_s2, 0.01);
  EXPECT_LT(solution.acceleration_m_s2.cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT(solution.velocity_m_s.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(solution.position_m.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Strapdown, ConstantAccelerationIntegratesExactlyForwardsAndBackwards) {
  // The trapezoid rule is exact for a constant acceleration: v = a t, p = a t^2 / 2 from
  // the start sample, on both sides of it.
  const Eigen::Quaterniond sensorToNav = tilted();
  const Eigen::Vector3d acceleration_m_s2(0.5, -1.0, 2.0);
  const Eigen::Vector3d force_m_s2 =
      sensorToNav.conjugate() *
      (acceleration_m_s2 + Eigen::Vector3d(0.0, 0.0, kNavigationGravity_m_s2));
  const std::size_t count = 301, start = 100;
  const double period_s = 0.01;
  const NavigationSolution<double> solution = integrateStrapdown(
      std::vector<Eigen::Quaterniond>(count, sensorToNav),
      force_m_s2.transpose().replicate(count, 1), Eigen::Vector3d::Zero(), period_s, start);
  for (std::size_t k = 0; k < count; ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    const double t_s = (static_cast<double>(k) - static_cast<double>(start)) * period_s;
    EXPECT_LT((solution.velocity_m_s.row(row).transpose() - acceleration_m_s2 * t_s).norm(), 1e-12);
    EXPECT_LT(
        (solution.position_m.row(row).transpose() - 0.5 * acceleration_m_s2 * t_s * t_s).norm(),
        1e-12);
  }
}

TEST(Strapdown, RejectsInconsistentInput) {
  const std::vector<Eigen::Quaterniond> orientations(10, Eigen::Quaterniond::Identity());
  const Eigen::MatrixX3d force_m_s2 = Eigen::MatrixX3d::Zero(10, 3);
  const Eigen::Vector3d noBias = Eigen::Vector3d::Zero();
  EXPECT_THROW(integrateStrapdown(orientations, Eigen::MatrixX3d::Zero(9, 3), noBias, 0.01),
               std::invalid_argument);
  EXPECT_THROW(integrateStrapdown(orientations, force_m_s2, noBias, 0.01, 10),
               std::invalid_argument);
  EXPECT_THROW(integrateStrapdown(orientations, force_m_s2, noBias, 0.0), std::invalid_argument);
  Eigen::MatrixX3d withNaN = force_m_s2;
  withNaN(3, 2) = std::nan("");
  EXPECT_THROW(integrateStrapdown(orientations, withNaN, noBias, 0.01), std::invalid_argument);
}

struct TrajectoryErrors {
  double position_m = 0.0, velocity_m_s = 0.0;
};

/// The strapdown trajectory from rest at `start` against the truth. The truth is not at rest
/// there (hand tremor, a few mm/s; the swing's speed at the top is near zero but not zero): its
/// velocity at `start` is removed, and the straight line it would draw, so both start from
/// rest at the origin. The ball contact (3 ms) lies within one sample's interval, and the
/// trapezoid rule spreads that sample's velocity change over the two intervals around it:
/// the velocity is off by up to half the change for the samples `contact` +- 1, so those are
/// left out of the velocity error (not of the position's).
TrajectoryErrors errorsAgainstTruth(const Trajectory& estimate, const sim::SensorTruth& truth,
                                    std::size_t start, std::size_t contact) {
  TrajectoryErrors errors;
  const auto origin = static_cast<Eigen::Index>(start);
  for (std::size_t k = 0; k < estimate.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    const double since_s = estimate.time_s[k] - estimate.time_s[start];
    const Eigen::RowVector3d trueVelocity =
        truth.velocity_m_s.row(row) - truth.velocity_m_s.row(origin);
    const Eigen::RowVector3d truePosition = truth.position_m.row(row) -
                                            truth.position_m.row(origin) -
                                            truth.velocity_m_s.row(origin) * since_s;
    errors.position_m =
        std::max(errors.position_m, (estimate.position_m.row(row) - truePosition).norm());
    if (k + 1 < contact || k > contact + 1) {
      errors.velocity_m_s =
          std::max(errors.velocity_m_s, (estimate.velocity_m_s.row(row) - trueVelocity).norm());
    }
  }
  return errors;
}

TEST(Strapdown, TrueOrientationsAndPerfectSensorsReproduceTheTrueTrajectory) {
  // The true orientations are sensor-to-lab, so the navigation frame is the lab frame.
  TrajectoryErrors worstFromFirst, worstFromTop;
  constexpr int kTrials = 10;
  for (std::uint64_t seed = 1; seed <= kTrials; ++seed) {
    const sim::SimulatedTrial trial = perfectTrial(seed);
    const double rate_hz = trial.imus[0].rate_hz;
    const auto top = static_cast<std::size_t>(std::lround(trial.truth.phases.top_s * rate_hz));
    const auto contact =
        static_cast<std::size_t>(std::lround(trial.truth.phases.impact_s * rate_hz));
    for (const char* name : {"shaft", "head"}) {
      const ImuRecording& imu = trial.imus[sensorIndex(name)];
      const sim::SensorTruth& truth = trial.truth.sensors[sensorIndex(name)];
      // From the first sample, and from the top of the backswing (backwards to the start too).
      for (const std::size_t start : {std::size_t{0}, top}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::string(name) + ", start sample " +
                     std::to_string(start));
        const Trajectory estimate =
            strapdownTrajectory(imu, truth.orientation, Eigen::Vector3d::Zero(), start);
        ASSERT_EQ(estimate.size(), imu.size());
        EXPECT_TRUE(estimate.valid.empty());
        EXPECT_EQ(estimate.position_m.row(static_cast<Eigen::Index>(start)).norm(), 0.0);
        const TrajectoryErrors errors = errorsAgainstTruth(estimate, truth, start, contact);
        EXPECT_LT(errors.position_m, 0.003);
        EXPECT_LT(errors.velocity_m_s, 0.002);
        TrajectoryErrors& worst = start == 0 ? worstFromFirst : worstFromTop;
        worst.position_m = std::max(worst.position_m, errors.position_m);
        worst.velocity_m_s = std::max(worst.velocity_m_s, errors.velocity_m_s);
      }
    }
  }
  std::cout << "strapdown from the true orientations, perfect sensors, " << kTrials
            << " trials at 100 Hz, both IMUs, worst (velocity away from the contact): from the "
            << "first sample " << 1e3 * worstFromFirst.position_m << " mm, "
            << 1e3 * worstFromFirst.velocity_m_s << " mm/s; from the top "
            << 1e3 * worstFromTop.position_m << " mm, " << 1e3 * worstFromTop.velocity_m_s
            << " mm/s\n";
}

TEST(Strapdown, JetsAgreeWithDoublesAndWithFiniteDifferences) {
  using Jet = ceres::Jet<double, 3>;
  const sim::SimulatedTrial trial = perfectTrial(7);
  const ImuRecording& imu = trial.imus[sensorIndex("head")];
  const std::vector<Eigen::Quaterniond>& orientations =
      trial.truth.sensors[sensorIndex("head")].orientation;
  const Eigen::Vector3d bias_m_s2(0.02, -0.01, 0.03);
  const double period_s = 1.0 / imu.rate_hz;
  const std::size_t start = 50;

  std::vector<Eigen::Quaternion<Jet>> jetOrientations;
  for (const Eigen::Quaterniond& q : orientations) jetOrientations.push_back(q.cast<Jet>());
  Eigen::Matrix<Jet, 3, 1> jetBias;
  for (int axis = 0; axis < 3; ++axis) jetBias[axis] = Jet(bias_m_s2[axis], axis);
  const NavigationSolution<Jet> jets =
      integrateStrapdown(jetOrientations, imu.acc_m_s2, jetBias, period_s, start);
  const NavigationSolution<double> doubles =
      integrateStrapdown(orientations, imu.acc_m_s2, bias_m_s2, period_s, start);

  // The trajectory is linear in the bias, so a central difference is exact but for rounding.
  const double step_m_s2 = 1e-3;
  double worstValue_m = 0.0, worstDerivative_s2 = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d step = step_m_s2 * Eigen::Vector3d::Unit(axis);
    const Eigen::MatrixX3d difference_s2 =
        (integrateStrapdown(orientations, imu.acc_m_s2, Eigen::Vector3d(bias_m_s2 + step), period_s,
                            start)
             .position_m -
         integrateStrapdown(orientations, imu.acc_m_s2, Eigen::Vector3d(bias_m_s2 - step), period_s,
                            start)
             .position_m) /
        (2.0 * step_m_s2);
    for (Eigen::Index k = 0; k < jets.position_m.rows(); ++k) {
      for (Eigen::Index c = 0; c < 3; ++c) {
        worstValue_m =
            std::max(worstValue_m, std::abs(jets.position_m(k, c).a - doubles.position_m(k, c)));
        worstDerivative_s2 = std::max(
            worstDerivative_s2, std::abs(jets.position_m(k, c).v[axis] - difference_s2(k, c)));
      }
    }
  }
  EXPECT_LT(worstValue_m, 1e-12);
  EXPECT_LT(worstDerivative_s2, 1e-8);
}

TEST(HeadingTie, UndoesAKnownYawExactly) {
  const Eigen::Quaterniond shaftToNav = tilted();
  const Eigen::Matrix3d headToShaft =
      Eigen::AngleAxisd(1.2, Eigen::Vector3d(0.3, 1.0, -0.4).normalized()).toRotationMatrix();
  for (const double headYaw_rad : {0.0, 0.7, -2.5, 3.1}) {
    const Eigen::Quaterniond headToHeadNav =
        yaw(headYaw_rad) * shaftToNav * Eigen::Quaterniond(headToShaft);
    const Eigen::Quaterniond correction =
        headHeadingCorrection(shaftToNav, headToHeadNav, headToShaft);
    EXPECT_LT(angleBetween_deg(correction, yaw(-headYaw_rad)), 1e-9) << headYaw_rad;
  }
  // Tilts a half turn apart define no heading.
  const Eigen::Quaterniond upsideDown(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
  EXPECT_THROW(headHeadingCorrection(Eigen::Quaterniond::Identity(), upsideDown,
                                     Eigen::Matrix3d::Identity()),
               std::invalid_argument);
}

TEST(HeadingTie, DifferentiatesWithJets) {
  // With the head's frame turned by theta, the correction's yaw is -theta: d yaw / d theta
  // is -1 whatever the tilts.
  using Jet = ceres::Jet<double, 1>;
  const Eigen::Quaternion<Jet> shaftToNav = tilted().cast<Jet>();
  const Eigen::Matrix<Jet, 3, 3> headToShaft =
      Eigen::AngleAxisd(0.8, Eigen::Vector3d(1.0, 0.2, 0.1).normalized())
          .toRotationMatrix()
          .cast<Jet>();
  const Jet theta(0.3, 0);
  const Eigen::Quaternion<Jet> turn(ceres::cos(theta / 2.0), Jet(0), Jet(0),
                                    ceres::sin(theta / 2.0));
  const Eigen::Quaternion<Jet> headToHeadNav =
      turn * shaftToNav * Eigen::Quaternion<Jet>(headToShaft);
  const Eigen::Quaternion<Jet> correction =
      headHeadingCorrection(shaftToNav, headToHeadNav, headToShaft);
  const Jet yaw_rad = 2.0 * ceres::atan2(correction.z(), correction.w());
  EXPECT_NEAR(yaw_rad.a, -0.3, 1e-12);
  EXPECT_NEAR(yaw_rad.v[0], -1.0, 1e-12);
}

TEST(HeadingTie, PutsTwoMadgwickRunsIntoOneNavigationFrame) {
  const sim::SimulatedTrial trial = perfectTrial(11);
  const Eigen::Matrix3d headToShaft =
      model::relativeSensorPose(nominalPutter(), "shaft", "head").rotation;
  // Each filter starts from its own accelerometer over the first second (still in every
  // simulated trial), yaw 0: the two navigation frames differ by a turn about the vertical.
  const auto runFilter = [&trial](const std::string& name) {
    const ImuRecording& imu = trial.imus[sensorIndex(name)];
    MadgwickParams<double> params;
    params.beta_rad_s = 0.005;
    params.samplePeriod_s = 1.0 / imu.rate_hz;
    MadgwickImuFilter<double> filter(params);
    filter.setState({tiltFromStaticWindow(imu.acc_m_s2, 0, 100), std::nullopt});
    return filter.updateBatch(imu);
  };
  const std::vector<Eigen::Quaterniond> shaft = runFilter("shaft");
  std::vector<Eigen::Quaterniond> head = runFilter("head");
  const double before_deg = angleBetween_deg(head[0], shaft[0] * Eigen::Quaterniond(headToShaft));

  const Eigen::Quaterniond correction = headHeadingCorrection(shaft[0], head[0], headToShaft);
  for (Eigen::Quaterniond& orientation : head) orientation = correction * orientation;
  double worstOverTrial_deg = 0.0;
  for (std::size_t k = 0; k < head.size(); ++k) {
    worstOverTrial_deg = std::max(
        worstOverTrial_deg, angleBetween_deg(head[k], shaft[k] * Eigen::Quaterniond(headToShaft)));
  }
  const double atStart_deg = angleBetween_deg(head[0], shaft[0] * Eigen::Quaterniond(headToShaft));
  EXPECT_GT(before_deg, 5.0);  // the tie has something to do
  EXPECT_LT(atStart_deg, 0.1);
  EXPECT_LT(worstOverTrial_deg, 1.0);
  std::cout << "heading tie: head vs shaft R_12 " << before_deg << " deg before, " << atStart_deg
            << " deg after at the first sample, worst over the trial " << worstOverTrial_deg
            << " deg\n";
}

}  // namespace
}  // namespace puttkin::estimation
