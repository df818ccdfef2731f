// The estimation pipelines on simulated trials (estimators get only the IMU recordings and
// the model; the truth is read here, by the test, to score them).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/estimation/pipeline.h"
#include "core/estimation/stroke_problem.h"
#include "core/sim/stroke_simulator.h"
#include "tests/core/pipeline_scoring.h"

namespace puttkin {
namespace {

using test::bladePutter;
using test::perfectRigidSettings;
using test::runAndScore;
using test::Scored;

TEST(Pipelines, NamesAndUnknownPipeline) {
  EXPECT_EQ(estimation::pipelineNames(),
            (std::vector<std::string>{"standard", "partial", "proposed", "fused"}));
  const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), {}, 3);
  const estimation::EstimationInput input =
      estimation::makeEstimationInput(bladePutter(), trial.imus);
  EXPECT_THROW(estimation::runPipeline("fused-later", input, {}), std::invalid_argument);
  estimation::PipelineSettings bad;
  bad.bounds.beta_rad_s = {0.5, 0.1};
  EXPECT_THROW(estimation::runPipeline("proposed", input, bad), std::invalid_argument);
}

TEST(Pipelines, PerfectSensorsEveryPipelineRecoversTheTruth) {
  estimation::PipelineSettings settings;
  settings.standardBeta_rad_s = 0.0;  // perfect gyros: any gain only adds swing accelerations
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const sim::SimulatedTrial trial =
        sim::simulateTrial(bladePutter(), perfectRigidSettings(seed), seed);
    for (const std::string& pipeline : estimation::pipelineNames()) {
      const Scored scored = runAndScore(pipeline, trial, settings);
      for (std::size_t s = 0; s < scored.metrics.size(); ++s) {
        SCOPED_TRACE(pipeline + " seed " + std::to_string(seed) + " sensor " + std::to_string(s));
        const validation::RmsErrors& trialErrors = scored.metrics[s].wholeTrial;
        EXPECT_LT(trialErrors.orientation_deg(), 0.1);
        EXPECT_LT(trialErrors.position_m, 0.001);
        EXPECT_LT(scored.metrics[s].window.position_m, 0.001);
      }
    }
  }
}

TEST(Pipelines, ProposedRecoversInjectedBiasesAndBeatsStandard) {
  // Realistic MTw errors (datasheet noise, scale, misalignment, walking biases) plus large
  // known start biases on both IMUs.
  const estimation::PipelineSettings settings;
  double worstGyroBiasError_rad_s = 0.0;
  double worstAccBiasError_m_s2 = 0.0;
  for (std::uint64_t seed : {4u, 5u, 6u}) {
    sim::TrialSimulationSettings simulation;
    simulation.imuErrors.gyroTurnOnBias_rad_s = 0.005;  // 0.3 deg/s, 1.5x the datasheet's
    simulation.imuErrors.accTurnOnBias_m_s2 = 0.05;
    const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), simulation, seed);
    const Scored standard = runAndScore("standard", trial, settings);
    const Scored proposed = runAndScore("proposed", trial, settings);
    for (std::size_t s = 0; s < trial.imus.size(); ++s) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " sensor " + std::to_string(s));
      EXPECT_LT(proposed.metrics[s].window.position_m, standard.metrics[s].window.position_m);
      // Seed 4's first start leads into a local minimum that tilts the shaft's filter (5.9 cm);
      // the second start (pipeline.cpp, solveProposed) brings it to 2.3 mm.
      EXPECT_LT(proposed.metrics[s].window.position_m, 0.015);
      test::trackBiasErrors(proposed.result, trial, s, worstGyroBiasError_rad_s,
                            worstAccBiasError_m_s2);
    }
  }
  // Stated tolerances (docs/PIPELINES.md): gyro bias per axis within 0.002 rad/s
  // (0.11 deg/s) of the trial's mean bias, from start biases of 0.005 rad/s; accelerometer
  // bias within 0.08 m/s^2 from 0.05 (only partly observable: the static windows hold two
  // orientations, and the swing's drift also comes from scale and misalignment errors).
  EXPECT_LT(worstGyroBiasError_rad_s, 0.002);
  EXPECT_LT(worstAccBiasError_m_s2, 0.08);
  RecordProperty("worstGyroBiasError_rad_s", std::to_string(worstGyroBiasError_rad_s));
  RecordProperty("worstAccBiasError_m_s2", std::to_string(worstAccBiasError_m_s2));
}

/// Central differences of the objective and of every constraint against the Jet gradient.
TEST(Pipelines, StrokeProblemGradientsMatchCentralDifferences) {
  const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), {}, 7);
  const estimation::EstimationInput input =
      estimation::makeEstimationInput(bladePutter(), trial.imus);
  const estimation::PipelineSettings settings;
  std::vector<estimation::SensorParameters<double>> start(2);
  start[0].beta_rad_s = 0.03;
  start[1].beta_rad_s = 0.05;
  start[0].gyroBias_rad_s = {0.001, -0.002, 0.0015};
  start[1].accBias_m_s2 = {0.01, -0.02, 0.005};
  const estimation::StrokeProblem problem(input, settings, start, {true, true, true}, true);
  const Eigen::VectorXd x = problem.startPoint();
  const estimation::StrokeProblem::Evaluation at = problem.evaluate(x);
  ASSERT_EQ(at.gradient.size(), 14);
  ASSERT_GT(at.constraints.size(), 100);
  const Eigen::VectorXd scale = problem.typicalScale();
  double worstObjective = 0.0;
  double worstConstraint = 0.0;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double h = 1e-4 * scale[j];
    Eigen::VectorXd plus = x, minus = x;
    plus[j] += h;
    minus[j] -= h;
    const estimation::StrokeProblem::Evaluation up = problem.evaluate(plus);
    const estimation::StrokeProblem::Evaluation down = problem.evaluate(minus);
    const double numeric = (up.value - down.value) / (2.0 * h);
    worstObjective = std::max(worstObjective, std::abs(numeric - at.gradient[j]) /
                                                  std::max(1.0, std::abs(at.gradient[j])));
    const Eigen::VectorXd numericColumn = (up.constraints - down.constraints) / (2.0 * h);
    const Eigen::VectorXd difference = numericColumn - at.jacobian.col(j);
    for (Eigen::Index i = 0; i < difference.size(); ++i) {
      worstConstraint = std::max(
          worstConstraint, std::abs(difference[i]) / std::max(1.0, std::abs(at.jacobian(i, j))));
    }
  }
  // Central differences with h = 1e-4 of each parameter's scale agree to about 1e-4
  // (their own truncation and round-off); a wrong derivative is off by order 1.
  EXPECT_LT(worstObjective, 1e-3);
  EXPECT_LT(worstConstraint, 1e-3);
  RecordProperty("worstObjectiveGradientError", std::to_string(worstObjective));
  RecordProperty("worstConstraintJacobianError", std::to_string(worstConstraint));
}

TEST(Pipelines, BlockConstraintsAreTheSampleConstraintsWithFewerRows) {
  const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), {}, 11);
  const estimation::EstimationInput input =
      estimation::makeEstimationInput(bladePutter(), trial.imus);
  estimation::PipelineSettings perSample;
  perSample.optimiser.constraintBlock_s = 0.0;
  const estimation::PipelineSettings blocks;  // default 0.1 s
  std::vector<estimation::SensorParameters<double>> start(2);
  start[0].beta_rad_s = 0.04;
  start[1].accBias_m_s2 = {0.02, -0.01, 0.03};
  const estimation::StrokeProblem samples(input, perSample, start, {true, true, true}, true);
  const estimation::StrokeProblem blocked(input, blocks, start, {true, true, true}, true);
  EXPECT_LT(blocked.constraintCount() * 5, samples.constraintCount());
  ASSERT_EQ(blocked.constraintGroupCount(), samples.constraintGroupCount());
  const std::vector<estimation::ConstraintReport> bySample = samples.report(samples.startPoint());
  const std::vector<estimation::ConstraintReport> byBlock = blocked.report(blocked.startPoint());
  ASSERT_EQ(bySample.size(), byBlock.size());
  for (std::size_t g = 0; g < bySample.size(); ++g) {
    SCOPED_TRACE(bySample[g].name);
    EXPECT_EQ(byBlock[g].name, bySample[g].name);
    EXPECT_NEAR(byBlock[g].minimum, bySample[g].minimum, 1e-12);
    EXPECT_NEAR(byBlock[g].maximum, bySample[g].maximum, 1e-12);
  }
  // The optimiser's view: the worst row of each group is the same number either way.
  const auto worstPerGroup = [](const estimation::StrokeProblem& problem) {
    const estimation::StrokeProblem::Evaluation at = problem.evaluate(problem.startPoint());
    const std::vector<std::size_t> groups = problem.constraintGroups();
    std::vector<double> worst(problem.constraintGroupCount(), -1e300);
    for (Eigen::Index i = 0; i < at.constraints.size(); ++i) {
      double& w = worst[groups[static_cast<std::size_t>(i)]];
      w = std::max(w, at.constraints[i]);
    }
    return worst;
  };
  const std::vector<double> sampleWorst = worstPerGroup(samples);
  const std::vector<double> blockWorst = worstPerGroup(blocked);
  for (std::size_t g = 0; g < sampleWorst.size(); ++g) {
    EXPECT_NEAR(blockWorst[g], sampleWorst[g], 1e-12) << bySample[g].name;
  }
}

TEST(Pipelines, CancelReturnsPromptlyWithTheBestPoint) {
  const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), {}, 8);
  const estimation::EstimationInput input =
      estimation::makeEstimationInput(bladePutter(), trial.imus);
  CancelToken cancel;
  int reportsAfterCancel = 0;
  std::vector<std::string> stages;
  RunControl control;
  control.cancel = &cancel;
  control.progress = [&](const RunProgress& progress) {
    if (cancel.cancelRequested()) ++reportsAfterCancel;
    if (stages.empty() || stages.back() != progress.stage) stages.push_back(progress.stage);
    EXPECT_TRUE(std::isfinite(progress.objective));
    // Within the proposed pipeline's own solve (the orientation fit it starts from runs first).
    if (progress.stage == "proposed" && progress.evaluation == 5) cancel.requestCancel();
  };
  const estimation::PipelineResult result = estimation::runPipeline("proposed", input, {}, control);
  EXPECT_EQ(result.status, estimation::PipelineStatus::Cancelled);
  EXPECT_EQ(reportsAfterCancel, 0);  // no evaluation after the request
  EXPECT_EQ(stages, (std::vector<std::string>{"partial", "proposed"}));
  ASSERT_EQ(result.sensors.size(), 2u);
  EXPECT_EQ(result.sensors[0].trajectory.size(), trial.imus[0].time_s.size());
  EXPECT_NE(result.message.find("cancelled"), std::string::npos);
}

TEST(Pipelines, AnInfeasibleProblemReturnsItsBestPointWithTheViolation) {
  const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), {}, 9);
  const estimation::EstimationInput input =
      estimation::makeEstimationInput(bladePutter(), trial.imus);
  estimation::PipelineSettings settings;
  // No bias within the bounds brings |f - b_a| to 9.0 m/s^2.
  settings.staticPhases.gravityNorm_m_s2 = {true, 8.99, 9.0};
  settings.bounds.accBias_m_s2 = {-0.05, 0.05};
  const estimation::PipelineResult result = estimation::runPipeline("proposed", input, settings);
  EXPECT_EQ(result.status, estimation::PipelineStatus::Infeasible);
  EXPECT_GT(result.maxViolation, 1.0);
  const auto gravity = std::find_if(result.constraints.begin(), result.constraints.end(),
                                    [](const estimation::ConstraintReport& report) {
                                      return report.name == "shaft.staticBefore.gravityNorm_m_s2";
                                    });
  ASSERT_NE(gravity, result.constraints.end());
  EXPECT_GT(gravity->violation, 0.7);
  EXPECT_EQ(result.sensors.size(), 2u);
}

TEST(Pipelines, SwitchedOffConstraintsAreNotReported) {
  const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), {}, 10);
  const estimation::EstimationInput input =
      estimation::makeEstimationInput(bladePutter(), trial.imus);
  estimation::PipelineSettings settings;
  settings.staticPhases.speed_m_s.enabled = false;
  settings.swing.height_m.enabled = false;
  const estimation::PipelineResult result = estimation::runPipeline("proposed", input, settings);
  for (const estimation::ConstraintReport& report : result.constraints) {
    EXPECT_EQ(report.name.find("speed"), std::string::npos) << report.name;
    EXPECT_EQ(report.name.find("height"), std::string::npos) << report.name;
  }
  EXPECT_EQ(result.constraints.size(), 12u);  // 3 per window and IMU
}

}  // namespace
}  // namespace puttkin
