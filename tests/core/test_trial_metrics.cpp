// The metrics of an analysed trial for every pipeline and for the marker reference, and the
// CSV tables of them: the reference's metrics (markers that start later than the IMUs and
// have gaps) against the same metrics from the simulator's truth, and the tables' layout;
// the report's figures of them.

#include "core/analysis/trial_metrics.h"

#include <gtest/gtest.h>

#include "core/session/session_report.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "core/common/units.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"
#include "tests/test_support.h"

namespace puttkin::analysis {
namespace {

const model::PutterModel& putter() {
  static const model::PutterModel model =
      model::loadPutterModel(test::bundledPutterModelFile()).model;
  return model;
}

TrialAnalysis analysedTrial(std::uint64_t seed) {
  const sim::SimulatedTrial trial = sim::simulateTrial(putter(), {}, seed);
  return analyzeTrial("trial", putter(), trial.imus, &trial.markers, {}, {"standard"});
}

TEST(TrialMetrics, TheReferenceFindsTheImpactWithItsOwnSettings) {
  const TrialAnalysis analysis = analysedTrial(3);
  StrokeMetricsSettings settings;
  settings.referenceImpactLookback_samples = 3;
  settings.referenceImpactFitSamples = 12;
  const TrialMetrics metrics = computeTrialMetrics(analysis, settings);
  ASSERT_TRUE(metrics.reference.has_value());
  ASSERT_TRUE(metrics.reference->metrics.has_value()) << metrics.reference->problem;
  StrokeMetricsSettings asReference = settings;
  asReference.impactLookback_samples = 3;
  asReference.impactFitSamples = 12;
  const StrokeMetrics expected = computeStrokeMetrics(putter(), analysis.input.phases,
                                                      analysis.reference->onImuClock, asReference);
  for (const StrokeMetricField& field : strokeMetricFields()) {
    const double value = field.si(*metrics.reference->metrics);
    if (std::isnan(field.si(expected))) {
      EXPECT_TRUE(std::isnan(value)) << field.column;
    } else {
      EXPECT_EQ(value, field.si(expected)) << field.column;
    }
  }
  ASSERT_TRUE(metrics.pipelines[0].metrics.has_value()) << metrics.pipelines[0].problem;
  std::vector<Trajectory> estimate;
  for (const auto& sensor : analysis.pipelines[0].sensors) estimate.push_back(sensor.trajectory);
  EXPECT_EQ(
      metrics.pipelines[0].metrics->impactHeadSpeed_m_s,
      computeStrokeMetrics(putter(), analysis.input.phases, estimate, settings).impactHeadSpeed_m_s)
      << "the estimates keep impactLookback_samples and impactFitSamples";
}

TEST(TrialMetrics, TheReferenceMetricsAgreeWithTheTruth) {
  // The simulated markers start later and stop earlier than the IMUs, with 0.3 mm noise and
  // gaps: the metrics must come from what they cover.
  double worstFace_deg = 0.0, worstPath_deg = 0.0, worstLength_mm = 0.0, worstSpeed = 0.0;
  double worstDownswing_s = 0.0, worstBackswing_s = 0.0, worstFollowThrough_s = 0.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const sim::SimulatedTrial trial = sim::simulateTrial(putter(), {}, seed);
    const TrialAnalysis analysis =
        analyzeTrial("trial", putter(), trial.imus, &trial.markers, {}, {"standard"});
    const TrialMetrics metrics = computeTrialMetrics(analysis, StrokeMetricsSettings{});
    ASSERT_TRUE(metrics.reference.has_value());
    ASSERT_TRUE(metrics.reference->metrics.has_value()) << metrics.reference->problem;
    const StrokeMetrics truth =
        computeStrokeMetrics(putter(), analysis.input.phases, test::truthTrajectories(trial.truth),
                             StrokeMetricsSettings{});
    const StrokeMetrics& reference = *metrics.reference->metrics;
    worstFace_deg =
        std::max(worstFace_deg,
                 std::abs(reference.faceAngleImpact_rad - truth.faceAngleImpact_rad) * kRadToDeg);
    worstPath_deg = std::max(worstPath_deg,
                             std::abs(reference.pathAngle_rad - truth.pathAngle_rad) * kRadToDeg);
    worstLength_mm = std::max(
        worstLength_mm, 1000.0 * std::abs(reference.backswingLength_m - truth.backswingLength_m));
    worstSpeed = std::max(
        worstSpeed, std::abs(reference.impactHeadSpeed_m_s / truth.impactHeadSpeed_m_s - 1.0));
    worstDownswing_s =
        std::max(worstDownswing_s, std::abs(reference.downswingTime_s - truth.downswingTime_s));
    worstBackswing_s =
        std::max(worstBackswing_s, std::abs(reference.backswingTime_s - truth.backswingTime_s));
    worstFollowThrough_s = std::max(
        worstFollowThrough_s, std::abs(reference.followThroughTime_s - truth.followThroughTime_s));
  }
  std::cout << "reference vs truth, worst of 6 trials: face " << worstFace_deg << " deg, path "
            << worstPath_deg << " deg, backswing length " << worstLength_mm << " mm, impact speed "
            << 100.0 * worstSpeed << " %, downswing time " << worstDownswing_s
            << " s, backswing time " << worstBackswing_s << " s, follow-through time "
            << worstFollowThrough_s << " s\n";
  // What markers at 100 Hz with 0.3 mm noise, low-passed at 12 Hz, allow at the impact, where
  // the state is extrapolated over the lookback (measured: face 0.51 deg, path 2.6 deg, speed
  // 8.1 %; the lengths come from still or slow samples and agree to a fraction of a mm). The
  // times: the reference's speed at rest is noise of about 6 mm/s, so its takeaway and finish
  // come from the displacement (measured backswing 19 ms, follow-through 11 ms; from the speed's
  // crossings of per-frame fits 125 / 205 ms).
  EXPECT_LT(worstFace_deg, 1.0);
  EXPECT_LT(worstPath_deg, 4.0);
  EXPECT_LT(worstLength_mm, 1.0);
  EXPECT_LT(worstSpeed, 0.12);
  EXPECT_LT(worstDownswing_s, 1e-9);  // both from the same phases
  EXPECT_LT(worstBackswing_s, 0.04);
  EXPECT_LT(worstFollowThrough_s, 0.04);
}

TEST(TrialMetrics, TablesHoldEverySourceAndTheDifferences) {
  const TrialAnalysis analysis = analysedTrial(2);
  const std::vector<TrialMetrics> trials = {computeTrialMetrics(analysis, StrokeMetricsSettings{})};
  EXPECT_EQ(metricSources(trials), (std::vector<std::string>{"standard", "reference"}));

  const io::CsvTable table = metricsTable(trials);
  ASSERT_EQ(table.header.size(), 2 + strokeMetricFields().size());
  EXPECT_EQ(table.header[2], "backswing_time_s");
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.rows[0][1], "standard");
  EXPECT_EQ(table.rows[1][1], "reference");
  EXPECT_EQ(table.rows[2][1], "standard-reference");
  for (std::size_t c = 2; c < table.header.size(); ++c) {
    const double estimate = std::stod(table.rows[0][c]);
    const double reference = std::stod(table.rows[1][c]);
    // Each cell has 6 significant digits.
    EXPECT_NEAR(std::stod(table.rows[2][c]), estimate - reference,
                1e-5 * (std::abs(estimate) + std::abs(reference)) + 1e-9)
        << table.header[c];
  }

  const io::CsvTable consistency = consistencyTable(trials);
  EXPECT_EQ(consistency.header, (std::vector<std::string>{"source", "metric", "unit", "mean", "std",
                                                          "min", "max", "trials"}));
  ASSERT_EQ(consistency.rows.size(), 2 * strokeMetricFields().size());
  EXPECT_EQ(consistency.rows[0][3], table.rows[0][2]);  // one trial: mean = the value
  EXPECT_EQ(consistency.rows[0][4], "");                // no spread from one trial
  EXPECT_EQ(consistency.rows[0][7], "1");
}

TEST(TrialMetrics, ASourceWithoutMetricsSaysWhy) {
  TrialAnalysis analysis = analysedTrial(3);
  Trajectory& head = analysis.pipelines[0].sensors[*putter().findSensor("head")].trajectory;
  head.valid.assign(head.size(), false);
  const TrialMetrics metrics = computeTrialMetrics(analysis, StrokeMetricsSettings{});
  EXPECT_FALSE(metrics.pipelines[0].metrics.has_value());
  EXPECT_NE(metrics.pipelines[0].problem.find("no valid sample"), std::string::npos)
      << metrics.pipelines[0].problem;
  const io::CsvTable table = metricsTable({metrics});
  EXPECT_EQ(table.rows[0][2], "");  // unknown, not zero
}

// The summary's metric-per-trial figures are scaled to the reference and the pipeline the
// report leads with: a drifting pipeline's dots are drawn only where they fall inside.
TEST(SessionReport, MetricsAcrossTrialsFollowTheLeadAndTheReference) {
  const sim::SimulatedTrial simulated = sim::simulateTrial(putter(), {}, 3);
  const TrialAnalysis trial = analyzeTrial("trial_01", putter(), simulated.imus, &simulated.markers,
                                           {}, {"standard", "proposed"});
  ReportInput input;
  input.sessionName = "test";
  input.trials = {&trial};
  input.metrics = {computeTrialMetrics(trial, StrokeMetricsSettings{})};
  const ReportDocument report = buildSessionReport(input);
  ASSERT_FALSE(report.sections.empty());
  int checked = 0;
  for (const ReportFigure& figure : report.sections.front().figures) {
    if (figure.title.find("across trials") == std::string::npos) continue;
    ++checked;
    ASSERT_EQ(figure.series.size(), 3u) << figure.title;
    for (const ReportSeries& series : figure.series) {
      EXPECT_EQ(series.setsRange, series.source != "standard") << figure.title << series.source;
      EXPECT_EQ(series.points.size(), 1u) << figure.title << series.source;
    }
  }
  EXPECT_EQ(checked, 2);  // tempo and face angle
}

// The summary pools the trials' fused mount corrections and names the trial farthest from
// the pooled one; a trial whose solve did not converge is left out.
TEST(SessionReport, TheSummaryShowsTheSessionsMountCorrection) {
  const sim::SimulatedTrial simulated = sim::simulateTrial(putter(), {}, 3);
  TrialAnalysis first =
      analyzeTrial("trial_01", putter(), simulated.imus, &simulated.markers, {}, {"fused"});
  ASSERT_EQ(first.pipelines[0].status, estimation::PipelineStatus::Ok);
  ASSERT_EQ(first.pipelines[0].mountCorrections.size(), 1u);
  TrialAnalysis second = first;
  second.trialName = "trial_02";
  second.pipelines[0].mountCorrections[0].rotation_deg += Eigen::Vector3d(1.0, 0.0, 0.0);
  TrialAnalysis unconverged = first;
  unconverged.trialName = "trial_03";
  unconverged.pipelines[0].status = estimation::PipelineStatus::MaxEvaluations;
  unconverged.pipelines[0].mountCorrections[0].rotation_deg = Eigen::Vector3d(10.0, 10.0, 10.0);
  ReportInput input;
  input.sessionName = "test";
  input.trials = {&first, &second, &unconverged};
  for (const TrialAnalysis* trial : input.trials)
    input.metrics.push_back(computeTrialMetrics(*trial, StrokeMetricsSettings{}));
  const ReportDocument report = buildSessionReport(input);
  ASSERT_FALSE(report.sections.empty());
  const auto& tables = report.sections.front().tables;
  const auto mounts = std::find_if(tables.begin(), tables.end(), [](const ReportTable& table) {
    return table.title == "Mount correction of the session";
  });
  ASSERT_NE(mounts, tables.end());
  ASSERT_EQ(mounts->rows.size(), 1u);
  // Two trials pooled: their mean per axis, each 0.5 deg from it.
  const Eigen::Vector3d pooled_deg =
      first.pipelines[0].mountCorrections[0].rotation_deg + Eigen::Vector3d(0.5, 0.0, 0.0);
  EXPECT_EQ(mounts->rows[0][0], "head");
  EXPECT_EQ(mounts->rows[0][2], reportNumber(pooled_deg.norm(), 2));
  EXPECT_EQ(mounts->rows[0][3], "2 of 3");
  EXPECT_EQ(mounts->rows[0][4].substr(0, 4), "0.50") << mounts->rows[0][4];
}

}  // namespace
}  // namespace puttkin::analysis
