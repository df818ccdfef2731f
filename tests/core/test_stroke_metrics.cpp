// Stroke metrics against the simulator's truth: the metrics are computed from the true
// trajectories of perfect sensors and compared with the drawn stroke (times, path, the face's
// rotation about the shaft as seen about the vertical) and with what the true head positions
// give independently (lengths, height, speed). Also: the model geometry, the phases found from
// the simulated IMUs, frame invariance, refusals, and the statistics over trials.

#include "core/analysis/stroke_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include "core/common/units.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"
#include "tests/test_support.h"

namespace puttkin::analysis {
namespace {

constexpr double kPeriod_s = 0.01;  // the simulator's default 100 Hz

const model::PutterModel& putter() {
  static const model::PutterModel model =
      model::loadPutterModel(test::bundledPutterModelFile()).model;
  return model;
}

std::size_t sensorIndex(const std::string& name) {
  return *putter().findSensor(name);
}

sim::TrialSimulationSettings perfectSettings(std::optional<sim::StrokeProfile> profile) {
  sim::TrialSimulationSettings settings;
  settings.imuErrors = sim::ImuErrorModel::perfect();
  settings.profile = profile;
  return settings;
}

/// A mid-range putt whose ball contact falls in the middle of a sample's interval
/// (2.0 + 0.66 + 0.33 = 2.99 s), 1.5 deg open about the shaft, 2 deg in-to-out.
sim::StrokeProfile openInToOutPutt() {
  sim::StrokeProfile profile;
  profile.address_s = 2.0;
  profile.backswing_s = 0.66;
  profile.tempoRatio = 2.0;
  profile.impactHeadSpeed_m_s = 1.2;
  profile.faceAtImpact_rad = 1.5 * kDegToRad;
  profile.pathAngle_rad = 2.0 * kDegToRad;
  return profile;
}

estimation::SampleRange range(std::size_t begin, std::size_t end) {
  return {begin, end, static_cast<double>(begin) * kPeriod_s, static_cast<double>(end) * kPeriod_s};
}

/// The phases as segmentPhases() would give them if it were exact: static windows 0.3 s from
/// the true motion, the true top, and the sample whose interval holds the ball contact.
estimation::PhaseSegmentation phasesFromTruth(const sim::TrialTruth& truth) {
  const sim::StrokePhases& events = truth.phases;
  estimation::PhaseSegmentation phases;
  const auto before = static_cast<std::size_t>(std::floor((events.takeaway_s - 0.3) / kPeriod_s));
  const auto after = static_cast<std::size_t>(std::ceil((events.finish_s + 0.3) / kPeriod_s));
  phases.staticBefore = range(0, before);
  phases.swing = range(before, after);
  phases.staticAfter = range(after, truth.time_s.size());
  phases.top = {static_cast<std::size_t>(std::lround(events.top_s / kPeriod_s)), events.top_s};
  const auto contact = static_cast<std::size_t>(std::lround(events.impact_s / kPeriod_s));
  phases.impact = {contact, static_cast<double>(contact) * kPeriod_s};
  return phases;
}

/// Positions and directions from the truth, computed here without the code under test.
struct TruthView {
  const sim::TrialTruth& truth;
  Eigen::Vector3d centreInHead_m, gripTopInShaft_m, hoselInShaft_m, faceNormalInHead,
      heelToToeInHead;

  explicit TruthView(const sim::TrialTruth& trialTruth) : truth(trialTruth) {
    const model::PutterFrames frames =
        model::forwardKinematics(putter(), model::zeroPose(putter()));
    const Eigen::Isometry3d headSensor = frames.sensors[sensorIndex("head")];
    const Eigen::Isometry3d shaftSensor = frames.sensors[sensorIndex("shaft")];
    centreInHead_m = headSensor.inverse() * frames.links.back().translation();
    gripTopInShaft_m = shaftSensor.inverse() * frames.links.front().translation();
    hoselInShaft_m = shaftSensor.inverse() * frames.links[5].translation();  // the hosel top
    faceNormalInHead = headSensor.linear().transpose() * frames.links.back().linear().col(0);
    heelToToeInHead = headSensor.linear().transpose() * frames.links.back().linear().col(1);
  }
  const sim::SensorTruth& head() const { return truth.sensors[sensorIndex("head")]; }
  const sim::SensorTruth& shaft() const { return truth.sensors[sensorIndex("shaft")]; }
  Eigen::Vector3d centre(std::size_t k) const {
    return head().position_m.row(static_cast<Eigen::Index>(k)).transpose() +
           head().orientation[k] * centreInHead_m;
  }
  Eigen::Vector3d gripTop(std::size_t k) const {
    return shaft().position_m.row(static_cast<Eigen::Index>(k)).transpose() +
           shaft().orientation[k] * gripTopInShaft_m;
  }
  // The mat's axes in the lab: x is the target line, y the toe side (heel to toe at address).
  Eigen::Vector3d target() const { return truth.labFromMat.linear() * Eigen::Vector3d::UnitX(); }
  Eigen::Vector3d toeSide() const { return truth.labFromMat.linear() * Eigen::Vector3d::UnitY(); }
  double yaw(const Eigen::Vector3d& v) const {
    return std::atan2(v.dot(toeSide()), v.dot(target()));
  }
  std::size_t sampleAt(double t_s) const {
    return static_cast<std::size_t>(std::lround(t_s / kPeriod_s));
  }
  // A still sample of the address, 0.1 s before the takeaway.
  std::size_t addressSample() const { return sampleAt(truth.phases.takeaway_s - 0.1); }
  Eigen::Vector3d shaftAxisAtAddress() const {
    const std::size_t k = addressSample();
    return (gripTop(k) - centre(k)).normalized();
  }
  // The shaft axis (hosel top to grip top, both on it) at address.
  Eigen::Vector3d shaftAtAddress() const {
    const std::size_t k = addressSample();
    const Eigen::Matrix3d rotation = shaft().orientation[k].toRotationMatrix();
    return (rotation * (gripTopInShaft_m - hoselInShaft_m)).normalized();
  }
  // The simulator's pendulum axis in the lab (stroke_simulator.cpp: the mat's -y, yawed by the
  // path angle).
  Eigen::Vector3d swingAxis() const {
    return truth.labFromMat.linear() *
           (Eigen::AngleAxisd(truth.profile.pathAngle_rad, Eigen::Vector3d::UnitZ()) *
            -Eigen::Vector3d::UnitY());
  }
  double backswingAngle_rad() const {
    const sim::StrokeProfile& p = truth.profile;
    return p.impactHeadSpeed_m_s / p.pivotToHead_m * (p.backswing_s / p.tempoRatio) /
           p.impactToMeanSpeed;
  }
};

double elevation(const Eigen::Vector3d& v) {
  return std::asin(v.normalized().z());
}

/// How close each metric must be to the truth.
struct Tolerances {
  double takeaway_s, finish_s;  ///< event times (and the times and tempo built on them)
  double speed;                 ///< relative, against the pendulum's speed
  double direction_rad;         ///< path, face, face to path, face at the top
  double angle_rad;             ///< rise, loft, lie, shaft lean
};

/// Perfect sensors, no tremor, no sway, the contact at a sample's time: what is left is the
/// metrics' own error. Every time within one sample; 300 seeds: 7.7 ms at worst
/// (docs/STROKE_METRICS.md, "Accuracy on simulated strokes").
constexpr Tolerances kExact{kPeriod_s, kPeriod_s, 0.005, 0.1 * kDegToRad, 0.1 * kDegToRad};
/// Perfect sensors with the simulator's hand tremor and body sway, the contact anywhere within
/// its sample's interval.
constexpr Tolerances kRealistic{0.02, 0.04, 0.025, 0.3 * kDegToRad, 0.6 * kDegToRad};

/// The largest error of each kind over the trials checked.
struct Worst {
  double time_s = 0, tempo = 0, length_m = 0, speed = 0, path_rad = 0, face_rad = 0, angle_rad = 0,
         top_rad = 0;
  void print(const char* what) const {
    std::cout << what << ": worst time " << time_s * 1000 << " ms, tempo " << tempo << ", length "
              << length_m * 1000 << " mm, speed " << speed * 100 << " %, path "
              << path_rad / kDegToRad << " deg, face " << face_rad / kDegToRad
              << " deg, rise/loft/lie/lean " << angle_rad / kDegToRad << " deg, face at top "
              << top_rad / kDegToRad << " deg\n";
  }
};

/// Checks every metric of `metrics` (of the trial `truth`) against the truth.
void checkAgainstTruth(const StrokeMetrics& metrics, const sim::TrialTruth& truth,
                       const Tolerances& tolerance, Worst& worst) {
  const TruthView view(truth);
  const sim::StrokeProfile& profile = truth.profile;
  const sim::StrokePhases& events = truth.phases;
  const auto track = [](double& worstSoFar, double error) {
    worstSoFar = std::max(worstSoFar, std::abs(error));
    return std::abs(error);
  };

  // Times against the drawn stroke.
  const double downswing_s = profile.backswing_s / profile.tempoRatio;
  const double back_s = tolerance.takeaway_s, through_s = tolerance.finish_s;
  EXPECT_LE(track(worst.time_s, metrics.takeaway_s - events.takeaway_s), back_s);
  EXPECT_LE(track(worst.time_s, metrics.finish_s - events.finish_s), through_s);
  EXPECT_LE(track(worst.time_s, metrics.backswingTime_s - profile.backswing_s), back_s);
  EXPECT_LE(track(worst.time_s, metrics.downswingTime_s - downswing_s), kPeriod_s);
  EXPECT_LE(track(worst.time_s, metrics.followThroughTime_s - (events.finish_s - events.impact_s)),
            through_s);
  // The ratio's error is at most tempo * (error of back / back + error of down / down).
  const double tempoBound =
      profile.tempoRatio * (back_s / profile.backswing_s + kPeriod_s / downswing_s);
  EXPECT_LE(track(worst.tempo, metrics.tempoRatio - profile.tempoRatio), tempoBound);

  // Lengths and height of the head centre from the true positions, within 1 mm.
  const std::size_t address = view.addressSample();
  const Eigen::Vector3d start = view.centre(address);
  double back_m = 0.0, high_m = 0.0;
  for (std::size_t k = address; k < truth.time_s.size(); ++k) {
    back_m = std::max(back_m, -(view.centre(k) - start).dot(view.target()));
    high_m = std::max(high_m, view.centre(k).z() - start.z());
  }
  const double through_m = (view.centre(truth.time_s.size() - 1) - start).dot(view.target());
  EXPECT_LE(track(worst.length_m, metrics.backswingLength_m - back_m), 0.001);
  EXPECT_LE(track(worst.length_m, metrics.followThroughLength_m - through_m), 0.001);
  EXPECT_LE(track(worst.length_m, metrics.maxHeadHeight_m - high_m), 0.001);

  // Impact speed: the pendulum's axis is horizontal but the shaft leans towards the golfer
  // (the lie), so the head moves at |axis x shaft| of the profile's nominal speed.
  const Eigen::Vector3d axis = view.shaftAxisAtAddress();
  const double pendulumSpeed = profile.impactHeadSpeed_m_s * view.swingAxis().cross(axis).norm();
  EXPECT_LE(track(worst.speed, metrics.impactHeadSpeed_m_s / pendulumSpeed - 1.0), tolerance.speed);
  EXPECT_NEAR(metrics.impactHeadSpeed_m_s, profile.impactHeadSpeed_m_s,
              0.1 * profile.impactHeadSpeed_m_s);

  // Path: the pendulum's plane is yawed by the path angle.
  EXPECT_LE(track(worst.path_rad, metrics.pathAngle_rad - profile.pathAngle_rad),
            tolerance.direction_rad);
  const Eigen::Vector3d swingVelocity = axis.cross(view.swingAxis());
  EXPECT_LE(track(worst.angle_rad, metrics.riseAngle_rad - elevation(swingVelocity)),
            tolerance.angle_rad);

  // Face: the simulator turns the face about the shaft by faceAtImpact_rad; about the
  // vertical that is a little less (the shaft leans from the vertical).
  const Eigen::Matrix3d headAtAddress = view.head().orientation[address].toRotationMatrix();
  const Eigen::Vector3d face0 = headAtAddress * view.faceNormalInHead;
  const Eigen::Vector3d toe0 = headAtAddress * view.heelToToeInHead;
  const Eigen::AngleAxisd squareUp(profile.faceAtImpact_rad, axis);
  const Eigen::Vector3d face1 = squareUp * face0, toe1 = squareUp * toe0;
  EXPECT_LE(track(worst.face_rad, metrics.faceAngleImpact_rad - view.yaw(face1)),
            tolerance.direction_rad);
  EXPECT_LE(
      track(worst.face_rad, metrics.faceToPath_rad - (view.yaw(face1) - profile.pathAngle_rad)),
      tolerance.direction_rad);
  EXPECT_LE(track(worst.angle_rad, metrics.loftChange_rad - (elevation(face1) - elevation(face0))),
            tolerance.angle_rad);
  EXPECT_LE(track(worst.angle_rad, metrics.lieChange_rad - (elevation(toe1) - elevation(toe0))),
            tolerance.angle_rad);
  // The face turns about the line from the head centre to the grip top, which is within a
  // degree of the shaft: the shaft keeps its lean.
  EXPECT_LE(track(worst.angle_rad, metrics.shaftLeanChange_rad), tolerance.angle_rad);
  const Eigen::Vector3d shaft = view.shaftAtAddress();
  EXPECT_NEAR(metrics.shaftLeanAddress_rad, std::atan2(shaft.dot(view.target()), shaft.z()),
              0.01 * kDegToRad);

  // At the top: swung back about the pendulum axis, the face turned open about the shaft.
  const double back_rad = view.backswingAngle_rad();
  const Eigen::Vector3d faceTop =
      Eigen::AngleAxisd(-back_rad, view.swingAxis()) *
      (Eigen::AngleAxisd(profile.faceRotationPerRad * back_rad, axis) * face0);
  EXPECT_LE(track(worst.top_rad, metrics.faceRotationTop_rad - view.yaw(faceTop)),
            tolerance.direction_rad);
  EXPECT_GT(metrics.faceRotationTop_rad, 0.0);  // opens going back
}

TEST(StrokeMetrics, GeometryOfTheBundledPutter) {
  const StrokeGeometry geometry = strokeGeometry(putter());
  EXPECT_EQ(geometry.headSensor, sensorIndex("head"));
  EXPECT_EQ(geometry.shaftSensor, sensorIndex("shaft"));
  // docs/PUTTER_MODEL.md: head IMU x heel to toe, y backwards, z up, 8 mm behind and 23 mm
  // above the head centre; shaft IMU x up the shaft.
  EXPECT_TRUE(geometry.faceNormal_head.isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(geometry.heelToToe_head.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(geometry.soleUp_head.isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(geometry.headCentre_head_m.isApprox(Eigen::Vector3d(0.0, -0.008, -0.023), 1e-12));
  EXPECT_TRUE(geometry.shaftUp_shaft.isApprox(Eigen::Vector3d::UnitX(), 1e-12));

  model::PutterModel noHead = putter();
  noHead.sensors[sensorIndex("head")].name = "club";
  try {
    strokeGeometry(noHead);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("no sensor named 'head'"), std::string::npos);
  }
}

/// `profile` without the hand tremor and the body sway, its address lengthened by under half
/// a sample so that the ball contact falls on a sample's time.
sim::StrokeProfile exactStroke(sim::StrokeProfile profile) {
  profile.tremorHeadSpeed_m_s = 0.0;
  profile.sway_m = 0.0;
  const double impact_s =
      profile.address_s + profile.backswing_s + profile.backswing_s / profile.tempoRatio;
  profile.address_s += std::round(impact_s / kPeriod_s) * kPeriod_s - impact_s;
  return profile;
}

StrokeMetrics metricsFromTruth(const sim::SimulatedTrial& trial) {
  return computeStrokeMetrics(putter(), phasesFromTruth(trial.truth),
                              test::truthTrajectories(trial.truth), StrokeMetricsSettings{});
}

TEST(StrokeMetrics, OpenInToOutPuttFromTheTruth) {
  Worst worst;
  const sim::SimulatedTrial exact =
      sim::simulateTrial(putter(), perfectSettings(exactStroke(openInToOutPutt())), 11);
  const StrokeMetrics metrics = metricsFromTruth(exact);
  checkAgainstTruth(metrics, exact.truth, kExact, worst);
  // About the vertical the face is about cos(shaft from the vertical) of its turn about the
  // shaft: less than the profile's 1.5 deg.
  EXPECT_NEAR(metrics.faceAngleImpact_rad, 1.5 * kDegToRad, 0.12 * kDegToRad);
  EXPECT_LT(metrics.faceAngleImpact_rad, 1.5 * kDegToRad);
  EXPECT_NEAR(metrics.pathAngle_rad, 2.0 * kDegToRad, 0.01 * kDegToRad);
  EXPECT_NEAR(metrics.faceToPath_rad, metrics.faceAngleImpact_rad - metrics.pathAngle_rad, 1e-15);
  worst.print("open in-to-out putt, exact");

  const sim::SimulatedTrial realistic =
      sim::simulateTrial(putter(), perfectSettings(openInToOutPutt()), 11);
  Worst realisticWorst;
  checkAgainstTruth(metricsFromTruth(realistic), realistic.truth, kRealistic, realisticWorst);
  realisticWorst.print("open in-to-out putt, tremor and sway");
}

TEST(StrokeMetrics, RandomStrokesFromTheTruthWithinTolerances) {
  Worst exactWorst, realisticWorst;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const sim::StrokeProfile drawn = sim::randomStrokeProfile(seed * 7919);
    const sim::SimulatedTrial exact =
        sim::simulateTrial(putter(), perfectSettings(exactStroke(drawn)), seed);
    checkAgainstTruth(metricsFromTruth(exact), exact.truth, kExact, exactWorst);
    const sim::SimulatedTrial realistic = sim::simulateTrial(putter(), perfectSettings({}), seed);
    checkAgainstTruth(metricsFromTruth(realistic), realistic.truth, kRealistic, realisticWorst);
  }
  exactWorst.print("30 random strokes, exact");
  realisticWorst.print("30 random strokes, tremor and sway");
}

TEST(StrokeMetrics, PhasesFromTheSimulatedImus) {
  Worst worst;
  int matchedImpacts = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const sim::SimulatedTrial trial = sim::simulateTrial(putter(), perfectSettings({}), seed);
    const estimation::PhaseSegmentation phases = estimation::segmentPhases(
        trial.imus[sensorIndex("shaft")], trial.imus[sensorIndex("head")]);
    const StrokeMetrics metrics = computeStrokeMetrics(
        putter(), phases, test::truthTrajectories(trial.truth), StrokeMetricsSettings{});
    // segmentPhases() puts the impact within a sample or two of the contact
    // (phase_segmentation.h); the state at impact is right when it is the contact's sample.
    if (phases.impact.sample != phasesFromTruth(trial.truth).impact.sample) {
      EXPECT_NEAR(metrics.impact_s, trial.truth.phases.impact_s, 2.5 * kPeriod_s);
      continue;
    }
    ++matchedImpacts;
    checkAgainstTruth(metrics, trial.truth, kRealistic, worst);
  }
  EXPECT_GE(matchedImpacts, 6);
  std::cout << matchedImpacts << " of 10 impacts on the contact's sample\n";
  worst.print("phases from the simulated IMUs");
}

TEST(StrokeMetrics, DoNotDependOnTheFramesHeadingOrOrigin) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(putter(), perfectSettings(openInToOutPutt()), 5);
  const estimation::PhaseSegmentation phases = phasesFromTruth(trial.truth);
  std::vector<Trajectory> moved = test::truthTrajectories(trial.truth);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitZ()));
  const Eigen::RowVector3d shift(3.0, -7.0, 0.4);
  for (Trajectory& trajectory : moved) {
    for (Eigen::Quaterniond& q : trajectory.orientation) q = turn * q;
    trajectory.position_m =
        (trajectory.position_m * turn.toRotationMatrix().transpose()).rowwise() + shift;
    trajectory.velocity_m_s = trajectory.velocity_m_s * turn.toRotationMatrix().transpose();
  }
  const StrokeMetrics original = computeStrokeMetrics(
      putter(), phases, test::truthTrajectories(trial.truth), StrokeMetricsSettings{});
  const StrokeMetrics turned =
      computeStrokeMetrics(putter(), phases, moved, StrokeMetricsSettings{});
  for (const StrokeMetricField& field : strokeMetricFields()) {
    EXPECT_NEAR(field.si(turned), field.si(original), 1e-9) << field.column;
  }
}

std::string refusalOf(const estimation::PhaseSegmentation& phases,
                      const std::vector<Trajectory>& trajectories,
                      const model::PutterModel& model = putter(),
                      const StrokeMetricsSettings& settings = {}) {
  try {
    computeStrokeMetrics(model, phases, trajectories, settings);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return "";
}

TEST(StrokeMetrics, RefusesUnusableInput) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(putter(), perfectSettings(openInToOutPutt()), 3);
  const estimation::PhaseSegmentation phases = phasesFromTruth(trial.truth);
  const std::vector<Trajectory> good = test::truthTrajectories(trial.truth);
  const auto has = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };

  EXPECT_TRUE(has(refusalOf(phases, {good[0]}), "1 trajectories for a model of 2 sensors"));

  std::vector<Trajectory> short_ = good;
  short_[sensorIndex("head")].position_m.conservativeResize(10, 3);
  EXPECT_TRUE(has(refusalOf(phases, short_), "head trajectory"));

  std::vector<Trajectory> shifted = good;
  for (double& t_s : shifted[sensorIndex("shaft")].time_s) t_s += 0.001;
  EXPECT_TRUE(has(refusalOf(phases, shifted), "do not share their sample times"));

  std::vector<Trajectory> gap = good;
  gap[sensorIndex("head")].valid.assign(good[0].size(), true);
  gap[sensorIndex("head")].valid[phases.impact.sample - 1] = false;
  EXPECT_TRUE(has(refusalOf(phases, gap),
                  "sample " + std::to_string(phases.impact.sample - 1) + " (2.980 s), needed for"));

  estimation::PhaseSegmentation backwards = phases;
  std::swap(backwards.top, backwards.impact);
  EXPECT_TRUE(has(refusalOf(backwards, good), "in order"));

  // A putter that never moves.
  std::vector<Trajectory> still = good;
  for (Trajectory& trajectory : still) {
    for (Eigen::Index k = 0; k < trajectory.position_m.rows(); ++k) {
      trajectory.orientation[static_cast<std::size_t>(k)] = trajectory.orientation[0];
      trajectory.position_m.row(k) = trajectory.position_m.row(0);
    }
    trajectory.velocity_m_s.setZero();
  }
  EXPECT_TRUE(has(refusalOf(phases, still), "never moves faster than"));

  StrokeMetricsSettings inverted;
  inverted.restSpeed_m_s = 0.05;
  EXPECT_THROW(computeStrokeMetrics(putter(), phases, good, inverted), std::invalid_argument);
  StrokeMetricsSettings noQuietLevel;
  noQuietLevel.quietRestSpeed_m_s = 0.0;  // a level no speed is below
  EXPECT_TRUE(
      has(refusalOf(phases, good, putter(), noQuietLevel), "quietRestSpeed_m_s: must be > 0"));
  StrokeMetricsSettings twoSamples;
  twoSamples.stopFitSamples = 2;
  EXPECT_TRUE(has(refusalOf(phases, good, putter(), twoSamples), "stopFitSamples"));
}

// An estimate that drifts metres (the standard pipeline does) with a velocity too noisy for the
// speed's crossings: the displacement's rest level then lies above the stroke itself. Once that
// walked out of the trajectory (a crash in the report of the sample session); now it is
// either metrics or a refusal.
TEST(StrokeMetrics, ADriftingNoisyEstimateGivesMetricsOrARefusal) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(putter(), perfectSettings(openInToOutPutt()), 3);
  const estimation::PhaseSegmentation phases = phasesFromTruth(trial.truth);
  std::vector<Trajectory> drifting = test::truthTrajectories(trial.truth);
  for (Trajectory& trajectory : drifting) {
    for (Eigen::Index k = 0; k < trajectory.position_m.rows(); ++k) {
      const double t_s = trajectory.time_s[static_cast<std::size_t>(k)];
      // A 0.3 m sway at 0.7 Hz: its RMS over a static window, times 5, exceeds 1 m.
      const double phase = 2.0 * kPi * 0.7 * t_s;
      trajectory.position_m(k, 0) += 0.3 * std::sin(phase);
      trajectory.velocity_m_s(k, 0) +=
          0.3 * 2.0 * kPi * 0.7 * std::cos(phase) + (k % 2 == 0 ? 0.03 : -0.03);
    }
  }
  try {
    const StrokeMetrics metrics =
        computeStrokeMetrics(putter(), phases, drifting, StrokeMetricsSettings{});
    EXPECT_TRUE(std::isfinite(metrics.takeaway_s));
    EXPECT_TRUE(std::isfinite(metrics.finish_s));
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("stroke metrics"), std::string::npos);
  }
}

TEST(StrokeMetrics, StatisticsOverTrials) {
  const MetricStatistics statistics =
      metricStatistics({1.0, 2.0, std::numeric_limits<double>::quiet_NaN(), 4.0, 5.0});
  EXPECT_EQ(statistics.count, 4u);
  EXPECT_DOUBLE_EQ(statistics.mean, 3.0);
  EXPECT_DOUBLE_EQ(statistics.standardDeviation, std::sqrt(10.0 / 3.0));
  EXPECT_DOUBLE_EQ(statistics.min, 1.0);
  EXPECT_DOUBLE_EQ(statistics.max, 5.0);

  const MetricStatistics one = metricStatistics({2.5});
  EXPECT_EQ(one.count, 1u);
  EXPECT_DOUBLE_EQ(one.mean, 2.5);
  EXPECT_TRUE(std::isnan(one.standardDeviation));
  EXPECT_TRUE(std::isnan(metricStatistics({}).mean));

  std::vector<StrokeMetrics> trials(3);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    trials[i].tempoRatio = 1.8 + 0.2 * static_cast<double>(i);
    trials[i].faceAngleImpact_rad = 0.01 * static_cast<double>(i);
  }
  const std::vector<MetricStatistics> summary = strokeMetricStatistics(trials);
  ASSERT_EQ(summary.size(), strokeMetricFields().size());
  for (std::size_t i = 0; i < summary.size(); ++i) {
    const StrokeMetricField& field = strokeMetricFields()[i];
    if (field.member == &StrokeMetrics::tempoRatio) {
      EXPECT_NEAR(summary[i].mean, 2.0, 1e-12);
      EXPECT_NEAR(summary[i].standardDeviation, 0.2, 1e-12);
    } else if (field.member == &StrokeMetrics::faceAngleImpact_rad) {
      EXPECT_NEAR(summary[i].max, 0.02, 1e-15);
      EXPECT_NEAR(field.display(trials[2]), 0.02 / kDegToRad, 1e-12);
    } else {
      EXPECT_EQ(summary[i].count, 0u) << field.column;
    }
  }
}

TEST(StrokeMetrics, FieldsHaveUniqueColumnsWithTheirUnits) {
  std::vector<std::string> columns;
  for (const StrokeMetricField& field : strokeMetricFields()) {
    const std::string column = field.column, unit = field.displayUnit;
    const std::string suffix = unit == "m/s" ? "_m_s" : unit.empty() ? "ratio" : "_" + unit;
    EXPECT_EQ(column.substr(column.size() - suffix.size()), suffix) << column;
    EXPECT_GT(field.displayScale, 0.0);
    EXPECT_EQ(std::count(columns.begin(), columns.end(), column), 0) << column;
    columns.push_back(column);
  }
  EXPECT_EQ(columns.size(), 17u);
}

}  // namespace
}  // namespace puttkin::analysis
