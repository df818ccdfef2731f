// Frame alignment of an estimate to the lab: a known yaw and translation are recovered
// exactly, a tilt error does not bias the yaw, and the stroke cannot influence the result (it
// comes from the first static window only).

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/common/units.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"
#include "core/validation/frame_alignment.h"
#include "tests/test_support.h"

namespace puttkin::validation {
namespace {

model::PutterModel nominalPutter() {
  return model::loadPutterModel(test::bundledPutterModelFile()).model;
}

const sim::SimulatedTrial& simulatedTrial() {
  static const sim::SimulatedTrial trial =
      sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, 7);
  return trial;
}

Trajectory truthTrajectory(const sim::SimulatedTrial& trial, std::size_t sensor) {
  const sim::SensorTruth& truth = trial.truth.sensors[sensor];
  Trajectory trajectory;
  trajectory.time_s = trial.truth.time_s;
  trajectory.orientation = truth.orientation;
  trajectory.position_m = truth.position_m;
  trajectory.velocity_m_s = truth.velocity_m_s;
  return trajectory;
}

Eigen::Isometry3d yawAndShift(double yaw_rad, const Eigen::Vector3d& translation_m) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  transform.translation() = translation_m;
  return transform;
}

StaticWindow firstStaticWindow(const sim::SimulatedTrial& trial) {
  return {0.0, trial.truth.phases.takeaway_s};
}

void expectSameTrajectory(const Trajectory& actual, const Trajectory& expected, double tolerance) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < actual.size(); ++k) {
    ASSERT_LT(actual.orientation[k].angularDistance(expected.orientation[k]), tolerance) << k;
    const auto row = static_cast<Eigen::Index>(k);
    ASSERT_LT((actual.position_m.row(row) - expected.position_m.row(row)).norm(), tolerance) << k;
    ASSERT_LT((actual.velocity_m_s.row(row) - expected.velocity_m_s.row(row)).norm(), tolerance)
        << k;
  }
}

TEST(FrameAlignment, RecoversAKnownYawAndTranslationExactly) {
  const sim::SimulatedTrial& trial = simulatedTrial();
  for (const double yaw_rad : {0.7, -2.9, 3.0}) {
    SCOPED_TRACE("yaw " + std::to_string(yaw_rad));
    const Eigen::Isometry3d labFromNav = yawAndShift(yaw_rad, {0.31, -1.24, 0.052});
    const Trajectory reference = truthTrajectory(trial, 0);
    const Trajectory estimate = toLabFrame(reference, labFromNav.inverse());

    const FrameAlignment alignment = alignFrames(estimate, reference, firstStaticWindow(trial));
    ASSERT_TRUE(alignment.ok()) << toString(alignment.status);
    EXPECT_NEAR(alignment.yaw_rad, yaw_rad, 1e-9);
    EXPECT_LT((alignment.labFromNav.matrix() - labFromNav.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(alignment.headingResidualRms_rad, 1e-9);
    EXPECT_LT(alignment.positionResidualRms_m, 1e-9);
    EXPECT_GT(alignment.samplesUsed, 150u);  // 1.8 s or more at 100 Hz
    // The aligned estimate is the reference over the whole trial.
    expectSameTrajectory(toLabFrame(estimate, alignment.labFromNav), reference, 1e-9);
  }
}

TEST(FrameAlignment, BothSensorsJointlyShareOneNavigationFrame) {
  const sim::SimulatedTrial& trial = simulatedTrial();
  const Eigen::Isometry3d labFromNav = yawAndShift(-1.1, {2.0, 0.5, -0.3});
  const Trajectory shaft = truthTrajectory(trial, 0), head = truthTrajectory(trial, 1);
  const Trajectory shaftEstimate = toLabFrame(shaft, labFromNav.inverse());
  const Trajectory headEstimate = toLabFrame(head, labFromNav.inverse());
  const FrameAlignment alignment =
      alignFrames({{shaftEstimate, shaft}, {headEstimate, head}}, firstStaticWindow(trial));
  ASSERT_TRUE(alignment.ok());
  EXPECT_LT((alignment.labFromNav.matrix() - labFromNav.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(alignment.samplesUsed,
            2 * alignFrames(shaftEstimate, shaft, firstStaticWindow(trial)).samplesUsed);
}

TEST(FrameAlignment, ATiltErrorOfTheEstimateDoesNotBiasTheYaw) {
  // The estimate's vertical is 3 deg off (a roll/pitch error of the filter), in the
  // navigation frame: the sensor's forward axis no longer projects at the true heading, the
  // yaw of the closest rotation about z still does.
  const sim::SimulatedTrial& trial = simulatedTrial();
  const Trajectory reference = truthTrajectory(trial, 1);
  const Eigen::Isometry3d labFromNav = yawAndShift(0.4, {0.1, 0.2, 0.0});
  Trajectory estimate = toLabFrame(reference, labFromNav.inverse());
  const Eigen::Quaterniond tilt(
      Eigen::AngleAxisd(3.0 * kDegToRad, Eigen::Vector3d(1.0, 2.0, 0.0).normalized()));
  for (Eigen::Quaterniond& orientation : estimate.orientation) orientation = tilt * orientation;

  const FrameAlignment alignment = alignFrames(estimate, reference, firstStaticWindow(trial));
  ASSERT_TRUE(alignment.ok());
  EXPECT_NEAR(alignment.yaw_rad, 0.4, 1e-9);
}

TEST(FrameAlignment, TheStrokeDoesNotInfluenceTheAlignment) {
  // Corrupt the estimate only after the first static window: a large position and heading
  // drift, garbage velocities, a lost sample. A fit over the stroke would move; this must be
  // bit-identical.
  const sim::SimulatedTrial& trial = simulatedTrial();
  const StaticWindow window = firstStaticWindow(trial);
  const Eigen::Isometry3d labFromNav = yawAndShift(0.9, {-0.4, 0.8, 0.02});
  const Trajectory shaft = truthTrajectory(trial, 0), head = truthTrajectory(trial, 1);
  const Trajectory shaftEstimate = toLabFrame(shaft, labFromNav.inverse());
  const Trajectory headEstimate = toLabFrame(head, labFromNav.inverse());

  Trajectory shaftCorrupted = shaftEstimate, headCorrupted = headEstimate;
  std::size_t corrupted = 0;
  for (Trajectory* estimate : {&shaftCorrupted, &headCorrupted}) {
    estimate->valid.assign(estimate->size(), true);
    for (std::size_t k = 0; k < estimate->size(); ++k) {
      const double sinceWindow_s = estimate->time_s[k] - window.end_s;
      if (sinceWindow_s <= 0.0) continue;
      const auto row = static_cast<Eigen::Index>(k);
      estimate->position_m.row(row) += Eigen::RowVector3d(3.0, -2.0, 1.0) * sinceWindow_s;
      estimate->velocity_m_s.row(row).setConstant(1e6);
      estimate->orientation[k] =
          Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * sinceWindow_s, Eigen::Vector3d::UnitZ())) *
          estimate->orientation[k];
      ++corrupted;
    }
    estimate->valid[estimate->size() / 2] = false;
  }
  ASSERT_GT(corrupted, 400u);

  const FrameAlignment clean = alignFrames({{shaftEstimate, shaft}, {headEstimate, head}}, window);
  const FrameAlignment corruptedAlignment =
      alignFrames({{shaftCorrupted, shaft}, {headCorrupted, head}}, window);
  ASSERT_TRUE(clean.ok());
  EXPECT_TRUE(corruptedAlignment.labFromNav.matrix() == clean.labFromNav.matrix());
  EXPECT_EQ(corruptedAlignment.yaw_rad, clean.yaw_rad);
  EXPECT_EQ(corruptedAlignment.samplesUsed, clean.samplesUsed);
  EXPECT_EQ(corruptedAlignment.headingResidualRms_rad, clean.headingResidualRms_rad);
  EXPECT_EQ(corruptedAlignment.positionResidualRms_m, clean.positionResidualRms_m);
  // The same window over the whole trial would not be: the corruption is large enough to see.
  const StaticWindow wholeTrial{0.0, trial.truth.time_s.back()};
  EXPECT_GT(
      std::abs(alignFrames({{shaftCorrupted, shaft}, {headCorrupted, head}}, wholeTrial).yaw_rad -
               clean.yaw_rad),
      0.01);
}

TEST(FrameAlignment, InvalidReferenceSamplesAreSkipped) {
  // A marker gap in the window: the remaining samples still give the exact alignment.
  const sim::SimulatedTrial& trial = simulatedTrial();
  const Eigen::Isometry3d labFromNav = yawAndShift(1.3, {0.2, 0.2, 0.2});
  Trajectory reference = truthTrajectory(trial, 0);
  const Trajectory estimate = toLabFrame(reference, labFromNav.inverse());
  reference.valid.assign(reference.size(), true);
  for (std::size_t k = 20; k < 60; ++k) {
    reference.valid[k] = false;
    reference.orientation[k].coeffs().setConstant(std::nan(""));
    reference.position_m.row(static_cast<Eigen::Index>(k)).setConstant(std::nan(""));
  }
  const FrameAlignment alignment = alignFrames(estimate, reference, firstStaticWindow(trial));
  ASSERT_TRUE(alignment.ok());
  EXPECT_LT((alignment.labFromNav.matrix() - labFromNav.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(
      alignment.samplesUsed,
      alignFrames(estimate, truthTrajectory(trial, 0), firstStaticWindow(trial)).samplesUsed - 40);
}

TEST(FrameAlignment, FailuresAreAStatus) {
  const sim::SimulatedTrial& trial = simulatedTrial();
  const Trajectory reference = truthTrajectory(trial, 0);
  const FrameAlignment empty = alignFrames(reference, reference, StaticWindow{-2.0, -1.0});
  EXPECT_EQ(empty.status, FrameAlignmentStatus::NoSamples);
  EXPECT_TRUE(empty.labFromNav.matrix().isIdentity());
  EXPECT_TRUE(std::isnan(empty.yaw_rad));

  // Upside down: no rotation about z maps the estimate's up onto the reference's.
  Trajectory upsideDown = reference;
  const Eigen::Quaterniond flip(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
  for (Eigen::Quaterniond& orientation : upsideDown.orientation) orientation = flip * orientation;
  EXPECT_EQ(alignFrames(upsideDown, reference, firstStaticWindow(trial)).status,
            FrameAlignmentStatus::HeadingUndefined);
}

TEST(FrameAlignment, EstimateAndReferenceMustShareATimeBase) {
  const sim::SimulatedTrial& trial = simulatedTrial();
  const Trajectory reference = truthTrajectory(trial, 0);
  Trajectory shorter = reference;
  shorter.time_s.pop_back();
  shorter.orientation.pop_back();
  shorter.position_m.conservativeResize(shorter.position_m.rows() - 1, 3);
  shorter.velocity_m_s.conservativeResize(shorter.velocity_m_s.rows() - 1, 3);
  EXPECT_THROW(alignFrames(shorter, reference, firstStaticWindow(trial)), std::invalid_argument);
  Trajectory shifted = reference;
  for (double& t_s : shifted.time_s) t_s += 0.005;
  EXPECT_THROW(alignFrames(shifted, reference, firstStaticWindow(trial)), std::invalid_argument);
  Trajectory broken = reference;
  broken.orientation.pop_back();
  EXPECT_THROW(toLabFrame(broken, Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(alignFrames({}, firstStaticWindow(trial)), std::invalid_argument);
}

}  // namespace
}  // namespace puttkin::validation
