// Phase segmentation against the simulator's truth: the static windows lie inside the true
// still phases, the top and the impact land near the true events, on many seeds and with
// the default (and three times the default) IMU errors; recordings without a stroke give a
// PhaseError that says what is missing.

#include "core/estimation/phase_segmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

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

/// Samples [from_s, to_s) of `imu` (times on its clock) as a recording of their own, its clock
/// restarting at 0.
ImuRecording cut(const ImuRecording& imu, double from_s, double to_s) {
  const auto first = static_cast<Eigen::Index>(std::lround(from_s * imu.rate_hz));
  const auto last = std::min(static_cast<Eigen::Index>(std::lround(to_s * imu.rate_hz)),
                             static_cast<Eigen::Index>(imu.size()));
  ImuRecording part;
  part.rate_hz = imu.rate_hz;
  part.hasAcc = imu.hasAcc;
  part.hasGyro = imu.hasGyro;
  part.acc_m_s2 = imu.acc_m_s2.middleRows(first, last - first);
  part.gyro_rad_s = imu.gyro_rad_s.middleRows(first, last - first);
  for (Eigen::Index k = first; k < last; ++k) {
    part.time_s.push_back(imu.time_s[static_cast<std::size_t>(k)] - imu.time_s[first]);
  }
  return part;
}

struct Tolerances {
  double top_s;
  double impact_samples;
  double impactWithinOneSampleShare;  ///< of the trials
};

struct WorstErrors {
  double top_s = 0.0, impact_samples = 0.0;
  double slackBefore_s = 1e9, slackAfter_s = 1e9;  ///< static window to the true motion
  int impactWithinOneSample = 0;
};

/// Segments `trials` simulated trials and checks every result against the truth.
WorstErrors checkAgainstTruth(const sim::TrialSimulationSettings& settings, int trials,
                              const Tolerances& tolerance) {
  WorstErrors worst;
  for (int seed = 1; seed <= trials; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const sim::SimulatedTrial trial = sim::simulateTrial(nominalPutter(), settings, seed);
    const sim::StrokePhases& truth = trial.truth.phases;
    const ImuRecording& shaft = trial.imus[sensorIndex("shaft")];
    const PhaseSegmentation phases = segmentPhases(shaft, trial.imus[sensorIndex("head")]);
    const double period_s = 1.0 / shaft.rate_hz;

    // Every sample's interval [t - dt/2, t + dt/2] of a static window is truly still.
    const double slackBefore_s = truth.takeaway_s - (phases.staticBefore.end_s - 0.5 * period_s);
    const double slackAfter_s = (phases.staticAfter.begin_s - 0.5 * period_s) - truth.finish_s;
    EXPECT_GE(slackBefore_s, 0.0);
    EXPECT_GE(slackAfter_s, 0.0);
    EXPECT_GE(phases.staticBefore.duration_s(), 1.0);
    EXPECT_GE(phases.staticAfter.duration_s(), 1.0);
    EXPECT_EQ(phases.swing.begin, phases.staticBefore.end);
    EXPECT_EQ(phases.swing.end, phases.staticAfter.begin);

    const double topError_s = phases.top.time_s - truth.top_s;
    EXPECT_LE(std::abs(topError_s), tolerance.top_s);
    EXPECT_LE(std::abs(shaft.time_s[phases.top.sample] - phases.top.time_s), 0.5 * period_s);
    // Sample k stands for [t_k - dt/2, t_k + dt/2]: truth.impact_s / dt is the contact's
    // position in samples.
    const double impactError_samples =
        static_cast<double>(phases.impact.sample) - truth.impact_s / period_s;
    EXPECT_LE(std::abs(impactError_samples), tolerance.impact_samples);
    EXPECT_DOUBLE_EQ(phases.impact.time_s, shaft.time_s[phases.impact.sample]);
    // The axis is signed forward: the shaft turns positively about it just before impact.
    EXPECT_GT(shaft.gyro_rad_s.row(static_cast<Eigen::Index>(phases.impact.sample) - 1)
                  .dot(phases.swingAxis_shaft),
              0.0);

    worst.top_s = std::max(worst.top_s, std::abs(topError_s));
    worst.impact_samples = std::max(worst.impact_samples, std::abs(impactError_samples));
    worst.slackBefore_s = std::min(worst.slackBefore_s, slackBefore_s);
    worst.slackAfter_s = std::min(worst.slackAfter_s, slackAfter_s);
    if (std::abs(impactError_samples) <= 1.0) ++worst.impactWithinOneSample;
  }
  EXPECT_GE(worst.impactWithinOneSample, tolerance.impactWithinOneSampleShare * trials);
  std::cout << trials << " trials: worst top " << 1e3 * worst.top_s << " ms, worst impact "
            << worst.impact_samples << " samples (" << worst.impactWithinOneSample
            << " within 1), least slack of a static window to the motion: before "
            << 1e3 * worst.slackBefore_s << " ms, after " << 1e3 * worst.slackAfter_s << " ms\n";
  return worst;
}

TEST(PhaseSegmentation, FindsTheTruePhasesOfSimulatedTrialsWithDefaultImuErrors) {
  checkAgainstTruth(sim::TrialSimulationSettings{}, 100, {0.003, 2.0, 0.9});
}

TEST(PhaseSegmentation, FindsTheTruePhasesWithThreeTimesTheDefaultImuErrors) {
  sim::TrialSimulationSettings settings;
  settings.imuErrors = settings.imuErrors.scaled(3.0);
  checkAgainstTruth(settings, 60, {0.006, 2.5, 0.9});
}

TEST(PhaseSegmentation, ShortStillnessBeforeTheSwingIsAPhaseError) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, 3);
  const double from_s = trial.truth.phases.takeaway_s - 0.6;
  const double end_s = trial.truth.phases.end_s + 1.0;
  try {
    segmentPhases(cut(trial.imus[sensorIndex("shaft")], from_s, end_s),
                  cut(trial.imus[sensorIndex("head")], from_s, end_s));
    FAIL() << "expected a PhaseError";
  } catch (const PhaseError& error) {
    const std::string message = error.what();
    const std::string expected = "no static phase of at least 1.0 s before the swing (longest: ";
    EXPECT_EQ(message.rfind(expected, 0), 0u) << message;
    // 0.6 s still, plus the slow start of the takeaway, less the 0.3 s margin.
    const double longest_s = std::stod(message.substr(expected.size()));
    EXPECT_GT(longest_s, 0.25) << message;
    EXPECT_LT(longest_s, 0.6) << message;
    EXPECT_NE(message.find("after trimming 0.3 s next to the swing)"), std::string::npos);
  }
}

TEST(PhaseSegmentation, ShortStillnessAfterTheSwingIsAPhaseError) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, 4);
  const double to_s = trial.truth.phases.finish_s + 0.5;
  try {
    segmentPhases(cut(trial.imus[sensorIndex("shaft")], 0.0, to_s),
                  cut(trial.imus[sensorIndex("head")], 0.0, to_s));
    FAIL() << "expected a PhaseError";
  } catch (const PhaseError& error) {
    EXPECT_EQ(std::string(error.what())
                  .rfind("no static phase of at least 1.0 s after the swing (longest: 0.", 0),
              0u)
        << error.what();
  }
}

TEST(PhaseSegmentation, StillnessAloneHasNoSwing) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, 5);
  const double to_s = trial.truth.phases.takeaway_s - 0.1;
  try {
    segmentPhases(cut(trial.imus[sensorIndex("shaft")], 0.0, to_s),
                  cut(trial.imus[sensorIndex("head")], 0.0, to_s));
    FAIL() << "expected a PhaseError";
  } catch (const PhaseError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("no swing: the fastest shaft rate", 0), 0u)
        << error.what();
  }
}

TEST(PhaseSegmentation, RejectsMisalignedRecordingsAndSettingsOutOfRange) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, 6);
  const ImuRecording& shaft = trial.imus[sensorIndex("shaft")];
  const ImuRecording& head = trial.imus[sensorIndex("head")];
  EXPECT_THROW(segmentPhases(shaft, cut(head, 0.0, trial.truth.phases.end_s - 0.5)),
               std::invalid_argument);
  ImuRecording withNaN = head;
  withNaN.gyro_rad_s(10, 1) = std::nan("");
  EXPECT_THROW(segmentPhases(shaft, withNaN), std::invalid_argument);
  PhaseSegmentationSettings settings;
  settings.minimumSwingRate_rad_s = settings.staticRateThreshold_rad_s;
  EXPECT_THROW(segmentPhases(shaft, head, settings), std::invalid_argument);
  settings = {};
  settings.impactOnsetFraction = 0.0;
  EXPECT_THROW(segmentPhases(shaft, head, settings), std::invalid_argument);
}

TEST(PhaseSegmentation, SettingsOutOfRangeAreRefusedWithTheSchemasReason) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, 6);
  PhaseSegmentationSettings settings;
  settings.impactOnsetFraction = 0.0;
  try {
    segmentPhases(trial.imus[sensorIndex("shaft")], trial.imus[sensorIndex("head")], settings);
    ADD_FAILURE() << "an onset fraction of 0 was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "phase segmentation: impactOnsetFraction: must lie in (0, 1], found 0.0");
  }
}

TEST(PhaseOverride, MovesOnlyTheBoundariesSetToTheNearestSamples) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, 7);
  const ImuRecording& shaft = trial.imus[sensorIndex("shaft")];
  const PhaseSegmentation detected = segmentPhases(shaft, trial.imus[sensorIndex("head")]);
  EXPECT_EQ(applyPhaseOverride(detected, {}, shaft).swing.begin, detected.swing.begin);

  const double period_s = 1.0 / shaft.rate_hz;
  PhaseOverride byHand;
  // 0.3 of a period off a sample: the boundary lands on that sample.
  byHand.swingBegin_s = detected.swing.begin_s - 20.3 * period_s;
  byHand.impact_s = detected.impact.time_s + 1.4 * period_s;
  byHand.top_s = detected.top.time_s + 0.123;
  byHand.finishEnd_s = shaft.time_s.back() + 0.6 * period_s;  // past the last sample's interval
  const PhaseSegmentation moved = applyPhaseOverride(detected, byHand, shaft);
  EXPECT_EQ(moved.swing.begin, detected.swing.begin - 20);
  EXPECT_EQ(moved.staticBefore.end, moved.swing.begin);
  EXPECT_DOUBLE_EQ(moved.swing.begin_s, shaft.time_s[moved.swing.begin]);
  EXPECT_EQ(moved.staticBefore.begin, detected.staticBefore.begin);
  EXPECT_EQ(moved.impact.sample, detected.impact.sample + 1);
  EXPECT_DOUBLE_EQ(moved.impact.time_s, shaft.time_s[moved.impact.sample]);
  EXPECT_DOUBLE_EQ(moved.top.time_s, byHand.top_s);
  EXPECT_EQ(moved.top.sample, static_cast<std::size_t>(std::lround(byHand.top_s * shaft.rate_hz)));
  EXPECT_EQ(moved.staticAfter.end, shaft.size());  // one past the last sample
  EXPECT_EQ(moved.swing.end, detected.swing.end);
  EXPECT_EQ(moved.staticAfter.begin, detected.staticAfter.begin);
}

TEST(PhaseOverride, RefusesBoundariesOutOfOrderOrOutsideTheRecording) {
  const sim::SimulatedTrial trial =
      sim::simulateTrial(nominalPutter(), sim::TrialSimulationSettings{}, 7);
  const ImuRecording& shaft = trial.imus[sensorIndex("shaft")];
  const PhaseSegmentation detected = segmentPhases(shaft, trial.imus[sensorIndex("head")]);
  const auto refusal = [&](PhaseBoundary boundary, double time_s) {
    PhaseOverride byHand;
    boundaryTime(byHand, boundary) = time_s;
    try {
      applyPhaseOverride(detected, byHand, shaft);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal(PhaseBoundary::Top, detected.impact.time_s + 0.05).find("in the order"),
            std::string::npos);
  EXPECT_NE(refusal(PhaseBoundary::SwingBegin, detected.staticBefore.begin_s).find("two samples"),
            std::string::npos);
  EXPECT_NE(refusal(PhaseBoundary::SwingEnd, detected.staticAfter.end_s).find("finish window"),
            std::string::npos);
  EXPECT_NE(refusal(PhaseBoundary::Impact, shaft.time_s.back() + 1.0).find("impact at"),
            std::string::npos);
  EXPECT_NE(refusal(PhaseBoundary::AddressBegin, -1.0).find("outside the recording"),
            std::string::npos);
  EXPECT_NE(refusal(PhaseBoundary::FinishEnd, std::numeric_limits<double>::infinity())
                .find("outside the recording"),
            std::string::npos);
}

}  // namespace
}  // namespace puttkin::estimation
