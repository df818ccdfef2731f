// The fused smoother (docs/FUSED_SMOOTHER.md) on simulated trials, its residuals' Jacobians, its
// cancel, and the calibrated model it offers. The truth is read here, by the test, to score it.
#include <gtest/gtest.h>

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>

#include "core/common/units.h"
#include "core/estimation/fused_smoother.h"
#include "core/estimation/pipeline.h"
#include "core/sim/stroke_simulator.h"
#include "tests/core/pipeline_scoring.h"

namespace puttkin {
namespace {

using test::bladePutter;
using test::perfectRigidSettings;
using test::runAndScore;
using test::Scored;

TEST(FusedSmoother, PerfectSensorsRecoverTheTruth) {
  const estimation::PipelineSettings settings;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const sim::SimulatedTrial trial =
        sim::simulateTrial(bladePutter(), perfectRigidSettings(seed), seed);
    const Scored fused = runAndScore("fused", trial, settings);
    EXPECT_EQ(fused.result.status, estimation::PipelineStatus::Ok) << fused.result.message;
    EXPECT_EQ(fused.result.pipeline, "fused");
    ASSERT_EQ(fused.result.mountCorrections.size(), 1u);
    EXPECT_EQ(fused.result.mountCorrections[0].sensor, "head");
    EXPECT_LT(fused.result.mountCorrections[0].rotation_deg.norm(), 0.02);
    EXPECT_EQ(fused.result.mountCorrections[0].leverArm_m, Eigen::Vector3d::Zero());
    for (std::size_t s = 0; s < fused.metrics.size(); ++s) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " sensor " + std::to_string(s));
      const validation::RmsErrors& whole = fused.metrics[s].wholeTrial;
      EXPECT_LT(whole.orientation_deg(), 0.05);
      EXPECT_LT(whole.position_m, 0.001);
      EXPECT_LT(fused.metrics[s].window.position_m, 0.001);
    }
  }
}

/// The head IMU sits 1.2 deg off its model mount (as a taped plate does) and its origin
/// 3 mm away: the smoother finds both from the data, and the corrected model carries them.
TEST(FusedSmoother, RecoversTheRelativeMount) {
  model::PutterModel truePutter = bladePutter();
  const std::size_t head = *truePutter.findSensor("head");
  const Eigen::Vector3d trueTurn_rad = Eigen::Vector3d(0.8, -0.6, 0.6) * kDegToRad;
  truePutter.sensors[head].rotationSensorToLink =
      truePutter.sensors[head].rotationSensorToLink *
      Eigen::AngleAxisd(trueTurn_rad.norm(), trueTurn_rad.normalized()).toRotationMatrix();
  truePutter.sensors[head].position_m += Eigen::Vector3d(0.003, -0.002, 0.001);
  const sim::SimulatedTrial trial = sim::simulateTrial(truePutter, perfectRigidSettings(5), 5);
  estimation::PipelineSettings settings;
  settings.fused.leverArmPriorSigma_m = 0.005;  // off by default
  // Scored where the model puts the head: the tape is the correction's, not an error.
  const Scored fused = runAndScore("fused", trial, settings, bladePutter(),
                                   test::truthAtModelFrames(trial, truePutter, bladePutter()));
  ASSERT_EQ(fused.result.mountCorrections.size(), 1u);
  const estimation::MountCorrection& correction = fused.result.mountCorrections[0];
  EXPECT_LT((correction.rotation_deg * kDegToRad - trueTurn_rad).norm() / kDegToRad, 0.05)
      << correction.rotation_deg.transpose();
  const model::PutterModel calibrated =
      estimation::applyMountCorrections(bladePutter(), fused.result.mountCorrections);
  const model::RelativePose truth = model::relativeSensorPose(truePutter, "shaft", "head");
  const model::RelativePose found = model::relativeSensorPose(calibrated, "shaft", "head");
  const double angle_deg =
      Eigen::AngleAxisd(truth.rotation.transpose() * found.rotation).angle() / kDegToRad;
  EXPECT_LT(angle_deg, 0.05);
  // Weakly observable (pipeline_settings.h): within 2 mm of a 3.7 mm change.
  EXPECT_LT((truth.leverArm_m - found.leverArm_m).norm(), 0.002)
      << (found.leverArm_m - truth.leverArm_m).transpose();
  for (std::size_t s = 0; s < fused.metrics.size(); ++s) {
    SCOPED_TRACE("sensor " + std::to_string(s));
    EXPECT_LT(fused.metrics[s].wholeTrial.orientation_deg(), 0.05);
    EXPECT_LT(fused.metrics[s].wholeTrial.position_m, 0.001);
  }
  RecordProperty("mountErrorAfterCalibration_deg", std::to_string(angle_deg));
  EXPECT_THROW(estimation::applyMountCorrections(bladePutter(), {{"grip", {}, {}}}),
               std::invalid_argument);
}

TEST(FusedSmoother, RecoversInjectedBiasesAndBeatsProposed) {
  // Realistic MTw errors (datasheet noise, scale, misalignment, walking biases) plus large
  // known start biases on both IMUs, as Pipelines.ProposedRecoversInjectedBiasesAndBeatsStandard.
  const estimation::PipelineSettings settings;
  double worstGyroBiasError_rad_s = 0.0;
  double worstAccBiasError_m_s2 = 0.0;
  double worstPosition_m = 0.0;
  for (std::uint64_t seed : {4u, 5u, 6u}) {
    sim::TrialSimulationSettings simulation;
    simulation.imuErrors.gyroTurnOnBias_rad_s = 0.005;
    simulation.imuErrors.accTurnOnBias_m_s2 = 0.05;
    const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), simulation, seed);
    const Scored proposed = runAndScore("proposed", trial, settings);
    const Scored fused = runAndScore("fused", trial, settings);
    for (std::size_t s = 0; s < trial.imus.size(); ++s) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " sensor " + std::to_string(s));
      EXPECT_LT(fused.metrics[s].window.position_m, proposed.metrics[s].window.position_m);
      worstPosition_m = std::max(worstPosition_m, fused.metrics[s].window.position_m);
      test::trackBiasErrors(fused.result, trial, s, worstGyroBiasError_rad_s,
                            worstAccBiasError_m_s2);
    }
  }
  // Stated tolerances (docs/FUSED_SMOOTHER.md): swing position within 4 mm for every sensor;
  // gyro bias per axis within 0.0005 rad/s of the trial's mean bias (from start biases of
  // 0.005); accelerometer bias within 0.12 m/s^2 (from 0.05): only partly observable, since a
  // head tilt of 0.1 deg, which the gyroscopes' 0.1 deg axis errors leave open in the mount,
  // trades against 0.017 m/s^2 of bias.
  EXPECT_LT(worstPosition_m, 0.004);
  EXPECT_LT(worstGyroBiasError_rad_s, 0.0005);
  EXPECT_LT(worstAccBiasError_m_s2, 0.12);
  RecordProperty("worstSwingPosition_m", std::to_string(worstPosition_m));
  RecordProperty("worstGyroBiasError_rad_s", std::to_string(worstGyroBiasError_rad_s));
  RecordProperty("worstAccBiasError_m_s2", std::to_string(worstAccBiasError_m_s2));
}

/// The robustness targets against the truth: every IMU error of the MTw datasheet tripled
/// (noise, start biases and their walk, scale factors, axis alignment), default settings. Against
/// the simulator's truth, so the markers' own noise plays no part (docs/FUSED_SMOOTHER.md, "The
/// head at 3x the IMU errors").
TEST(FusedSmoother, ThreeTimesTheDatasheetErrorsStayWithinTheTargets) {
  const estimation::PipelineSettings settings;
  sim::TrialSimulationSettings simulation;
  simulation.imuErrors = simulation.imuErrors.scaled(3.0);
  std::vector<double> fusedPosition_m, proposedPosition_m, fusedOrientation_deg;
  for (std::uint64_t seed = 101; seed <= 116; ++seed) {
    const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), simulation, seed);
    const Scored proposed = runAndScore("proposed", trial, settings);
    const Scored fused = runAndScore("fused", trial, settings);
    EXPECT_EQ(fused.result.status, estimation::PipelineStatus::Ok) << fused.result.message;
    for (std::size_t s = 0; s < trial.imus.size(); ++s) {
      fusedPosition_m.push_back(fused.metrics[s].window.position_m);
      proposedPosition_m.push_back(proposed.metrics[s].window.position_m);
      fusedOrientation_deg.push_back(fused.metrics[s].window.orientation_deg());
    }
  }
  const auto median = [](std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  };
  // Swing medians over 16 trials, both sensors: position within 10 mm and a third of
  // proposed's, orientation within 0.5 deg. Trials differ a lot at 3x (orientation 0.1-1.1
  // deg on these 16), so fewer trials would make the median a draw. Measured: 6.0 mm against
  // proposed's 21.5 mm, 0.32 deg.
  EXPECT_LT(median(fusedPosition_m), 0.010);
  EXPECT_LT(3.0 * median(fusedPosition_m), median(proposedPosition_m));
  EXPECT_LT(median(fusedOrientation_deg), 0.5);
  RecordProperty("medianSwingPosition_m", std::to_string(median(fusedPosition_m)));
  RecordProperty("medianProposedSwingPosition_m", std::to_string(median(proposedPosition_m)));
  RecordProperty("medianSwingOrientation_deg", std::to_string(median(fusedOrientation_deg)));
}

// A session's correction is the per-axis median: one trial far off does not move it.
TEST(FusedSmoother, PooledMountCorrectionsAreThePerAxisMedian) {
  const auto correction = [](const std::string& sensor, Eigen::Vector3d rotation_deg,
                             Eigen::Vector3d leverArm_m) {
    return estimation::MountCorrection{sensor, rotation_deg, leverArm_m};
  };
  const Eigen::Vector3d lever(0.001, 0.0, -0.002);
  const std::vector<std::vector<estimation::MountCorrection>> trials{
      {correction("head", {0.4, 0.3, -1.2}, lever)},
      {correction("head", {0.5, 0.1, -1.3}, lever), correction("grip", {0.2, 0.0, 0.0}, lever)},
      {correction("head", {4.0, -3.0, 2.0}, 10.0 * lever)},  // a solve gone astray
      {correction("head", {0.45, 0.2, -1.25}, lever), correction("grip", {0.4, 0.2, 0.0}, lever)},
  };
  const std::vector<estimation::MountCorrection> pooled =
      estimation::pooledMountCorrections(trials);
  ASSERT_EQ(pooled.size(), 2u);
  EXPECT_EQ(pooled[0].sensor, "head");  // sensors in the order they first appear
  EXPECT_EQ(pooled[1].sensor, "grip");
  // Four head trials: the mean of the middle two per axis.
  EXPECT_NEAR((pooled[0].rotation_deg - Eigen::Vector3d(0.475, 0.15, -1.225)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((pooled[0].leverArm_m - lever).norm(), 0.0, 1e-12);
  // Two grip trials, only in those that carry it.
  EXPECT_NEAR((pooled[1].rotation_deg - Eigen::Vector3d(0.3, 0.1, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(estimation::pooledMountCorrections({}).empty());
}

/// The largest difference between the autodiff Jacobians of `cost` at `blocks` and central
/// differences (ceres::GradientChecker; quaternion blocks on their manifold, in its tangent
/// space), relative to max(1, |entry|): near-zero entries are compared absolutely.
double worstJacobianError(const ceres::CostFunction& cost, const std::vector<double*>& blocks,
                          const std::vector<bool>& quaternion) {
  const ceres::QuaternionManifold sphere;
  std::vector<const ceres::Manifold*> manifolds;
  for (bool isQuaternion : quaternion) manifolds.push_back(isQuaternion ? &sphere : nullptr);
  const ceres::GradientChecker checker(&cost, &manifolds, ceres::NumericDiffOptions{});
  ceres::GradientChecker::ProbeResults results;
  checker.Probe(blocks.data(), 1.0, &results);  // the comparison is ours, below
  EXPECT_TRUE(results.return_value);
  double worst = 0.0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const ceres::Matrix& exact = results.local_jacobians.at(b);
    const ceres::Matrix& numeric = results.local_numeric_jacobians.at(b);
    worst = std::max(worst,
                     ((exact - numeric).array().abs() / exact.array().abs().max(1.0)).maxCoeff());
  }
  return worst;
}

TEST(FusedSmoother, ResidualJacobiansMatchFiniteDifferences) {
  namespace fused = estimation::fused;
  std::mt19937_64 random(17);
  std::normal_distribution<double> normal;
  const auto vector = [&](double scale) -> Eigen::Vector3d {
    return Eigen::Vector3d(normal(random), normal(random), normal(random)) * scale;
  };
  const double dt_s = 0.01;
  // Three orientations a swing apart (2 rad/s about a drifting axis), away from the identity.
  std::vector<std::array<double, 4>> q;
  Eigen::Quaterniond current(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  for (int k = 0; k < 3; ++k) {
    q.push_back({current.w(), current.x(), current.y(), current.z()});
    current = current * quaternionFromRotationVector<double>(vector(2.0 * dt_s));
  }
  Eigen::Vector3d a = vector(3.0), bias = vector(0.05), mount = vector(0.02), lever = vector(0.003),
                  axes = vector(0.002), p0 = vector(0.5), v0 = vector(1.0), a0 = vector(3.0),
                  p1 = vector(0.5), v1 = vector(1.0);
  const Eigen::Quaterniond modelMount(
      Eigen::AngleAxisd(1.2, Eigen::Vector3d(0, 1, 1).normalized()));
  const Eigen::Vector3d modelLever(0.05, -0.02, -0.85);

  ceres::AutoDiffCostFunction<fused::GyroResidual, 3, 4, 4, 3, 3, 3> gyro(
      new fused::GyroResidual{vector(2.0), modelMount, dt_s, 0.002});
  EXPECT_LT(
      worstJacobianError(gyro, {q[0].data(), q[1].data(), bias.data(), mount.data(), axes.data()},
                         {true, true, false, false, false}),
      1e-6);
  ceres::AutoDiffCostFunction<fused::ReferenceForceResidual, 3, 4, 3, 3> reference(
      new fused::ReferenceForceResidual{vector(9.0), 9.81, 0.02});
  EXPECT_LT(
      worstJacobianError(reference, {q[1].data(), a.data(), bias.data()}, {true, false, false}),
      1e-6);
  ceres::AutoDiffCostFunction<fused::MountedForceResidual, 3, 4, 4, 4, 3, 3, 3, 3, 3> mounted(
      new fused::MountedForceResidual{vector(9.0), modelMount, modelLever, 9.81, dt_s, 0.02});
  EXPECT_LT(worstJacobianError(mounted,
                               {q[0].data(), q[1].data(), q[2].data(), a.data(), bias.data(),
                                mount.data(), axes.data(), lever.data()},
                               {true, true, true, false, false, false, false, false}),
            1e-6);
  ceres::AutoDiffCostFunction<fused::KinematicResidual, 6, 3, 3, 3, 3, 3, 3> kinematic(
      new fused::KinematicResidual{dt_s, 1e-5, 1e-7});
  EXPECT_LT(worstJacobianError(kinematic,
                               {p0.data(), v0.data(), a0.data(), p1.data(), v1.data(), a.data()},
                               std::vector<bool>(6, false)),
            1e-6);
  ceres::AutoDiffCostFunction<fused::StillResidual, 6, 4, 4, 3> still(
      new fused::StillResidual{dt_s, 0.005, 0.003});
  EXPECT_LT(worstJacobianError(still, {q[0].data(), q[1].data(), v0.data()}, {true, true, false}),
            1e-6);
  // Above the band (the hinge's kink has no derivative to check).
  ceres::AutoDiffCostFunction<fused::HeightBandResidual, 1, 4, 3, 4, 3, 3> height(
      new fused::HeightBandResidual{modelLever, -20.0, -10.0, 0.05});
  EXPECT_LT(
      worstJacobianError(height, {q[2].data(), p1.data(), q[0].data(), p0.data(), lever.data()},
                         {true, false, true, false, false}),
      1e-6);
  ceres::AutoDiffCostFunction<fused::HeadingPrior, 1, 4> heading(
      new fused::HeadingPrior{Eigen::Quaterniond(q[0][0], q[0][1], q[0][2], q[0][3]), 1e-4});
  EXPECT_LT(worstJacobianError(heading, {q[2].data()}, {true}), 1e-6);
  // At the identity, where the rotation vector switches to its first-order form.
  std::array<double, 4> identity{1.0, 0.0, 0.0, 0.0};
  EXPECT_LT(
      worstJacobianError(still, {identity.data(), identity.data(), v0.data()}, {true, true, false}),
      1e-6);
}

TEST(FusedSmoother, InvalidSettingsAreRefusedBeforeAnyWork) {
  const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), {}, 9);
  const estimation::EstimationInput input =
      estimation::makeEstimationInput(bladePutter(), trial.imus);
  estimation::PipelineSettings settings;
  settings.fused.accNoiseDensity_m_s2_rtHz = 0.0;
  EXPECT_THROW(estimation::runPipeline("fused", input, settings), std::invalid_argument);
  settings = {};
  settings.fused.maxIterations = 0;
  EXPECT_THROW(estimation::runPipeline("fused", input, settings), std::invalid_argument);
  settings = {};
  settings.fused.maxIterations = 1;  // stops early: the last iterate, with its status
  const estimation::PipelineResult result = estimation::runPipeline("fused", input, settings);
  EXPECT_EQ(result.status, estimation::PipelineStatus::MaxEvaluations) << result.message;
  EXPECT_EQ(result.sensors.size(), 2u);
}

TEST(FusedSmoother, CancelReturnsPromptlyWithTheLastIterate) {
  const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), {}, 8);
  const estimation::EstimationInput input =
      estimation::makeEstimationInput(bladePutter(), trial.imus);
  for (const char* stage : {"proposed", "fused"}) {
    SCOPED_TRACE(stage);
    CancelToken cancel;
    int reportsAfterCancel = 0;
    std::chrono::steady_clock::time_point requested;
    RunControl control;
    control.cancel = &cancel;
    control.progress = [&](const RunProgress& progress) {
      EXPECT_TRUE(std::isfinite(progress.objective));
      if (cancel.cancelRequested()) ++reportsAfterCancel;
      if (progress.stage == stage && progress.evaluation == 2) {
        requested = std::chrono::steady_clock::now();
        cancel.requestCancel();
      }
    };
    const estimation::PipelineResult result = estimation::runPipeline("fused", input, {}, control);
    const double latency_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - requested).count();
    EXPECT_EQ(result.pipeline, "fused");
    EXPECT_EQ(result.status, estimation::PipelineStatus::Cancelled) << result.message;
    EXPECT_EQ(reportsAfterCancel, 0);
    EXPECT_LT(latency_s, 0.2);
    EXPECT_NE(result.message.find("cancelled"), std::string::npos) << result.message;
    ASSERT_EQ(result.sensors.size(), 2u);
    EXPECT_EQ(result.sensors[1].trajectory.size(), trial.imus[1].time_s.size());
  }
}

}  // namespace
}  // namespace puttkin
