// The pipeline registry and its runner: dependency order, each pipeline once, the requested
// results only, progress over the whole run, cancel. Fake registries count what runs; the
// real one shows that a downstream pipeline starts from exactly its upstream's result.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/analysis/trial_analysis.h"
#include "core/estimation/pipeline.h"
#include "core/sim/stroke_simulator.h"
#include "tests/core/pipeline_scoring.h"

namespace puttkin {
namespace {

using estimation::PipelineDefinition;
using estimation::PipelineResult;
using estimation::UpstreamResults;
using test::bladePutter;

const estimation::EstimationInput& simulatedInput() {
  static const estimation::EstimationInput input =
      estimation::makeEstimationInput(bladePutter(), sim::simulateTrial(bladePutter(), {}, 3).imus);
  return input;
}

/// What the fake pipelines saw: the order they ran in and the upstream results each got.
struct Journal {
  std::vector<std::string> ran;
  std::map<std::string, std::vector<std::string>> upstreamSeen;
  std::map<std::string, std::vector<int>> upstreamEvaluationsSeen;
};

/// A fake pipeline that records itself, reports fractions 0.5 and 1 of its own work, calls
/// `during` between them and returns `evaluations`.
PipelineDefinition fake(const std::string& name, std::vector<std::string> upstream, double cost_ms,
                        int evaluations, Journal& journal, std::function<void()> during = {}) {
  PipelineDefinition definition;
  definition.name = name;
  definition.upstream = std::move(upstream);
  definition.expectedCost_ms = cost_ms;
  definition.run = [name, evaluations, &journal, during](
                       const estimation::EstimationInput&, const estimation::PipelineSettings&,
                       const UpstreamResults& results, const RunControl& control) {
    journal.ran.push_back(name);
    for (const PipelineResult* result : results) {
      journal.upstreamSeen[name].push_back(result->pipeline);
      journal.upstreamEvaluationsSeen[name].push_back(result->evaluations);
    }
    control.report({name, 0.5});
    if (during) during();
    control.report({name, 1.0});
    PipelineResult result;
    result.status = estimation::PipelineStatus::Ok;
    result.evaluations = evaluations;
    return result;
  };
  return definition;
}

/// a <- b <- c, a <- d: b and d start from a, c from b.
std::vector<PipelineDefinition> fakeRegistry(Journal& journal) {
  return {fake("a", {}, 1.0, 1, journal), fake("b", {"a"}, 2.0, 2, journal),
          fake("c", {"b"}, 1.0, 3, journal), fake("d", {"a"}, 4.0, 4, journal)};
}

std::vector<std::string> namesOf(const std::vector<PipelineResult>& results) {
  std::vector<std::string> names;
  for (const PipelineResult& result : results) names.push_back(result.pipeline);
  return names;
}

TEST(PipelineRegistry, NamesComeFromTheRegistry) {
  std::vector<std::string> registered;
  for (const PipelineDefinition& definition : estimation::pipelineRegistry()) {
    registered.push_back(definition.name);
    for (const std::string& upstream : definition.upstream) {
      EXPECT_NO_THROW(estimation::findPipeline(upstream)) << definition.name;
    }
  }
  EXPECT_EQ(estimation::pipelineNames(), registered);
  EXPECT_EQ(estimation::findPipeline("proposed").upstream, std::vector<std::string>{"partial"});
  EXPECT_EQ(estimation::findPipeline("fused").upstream, std::vector<std::string>{"proposed"});
}

TEST(PipelineRegistry, UpstreamRunsFirstAndEveryPipelineOnce) {
  Journal journal;
  const std::vector<PipelineDefinition> registry = fakeRegistry(journal);
  const std::vector<PipelineResult> results =
      estimation::runPipelines({"c", "d", "b"}, simulatedInput(), {}, {}, registry);
  EXPECT_EQ(journal.ran, (std::vector<std::string>{"a", "b", "c", "d"}));
  // Requested only, in the requested order, each with its name.
  EXPECT_EQ(namesOf(results), (std::vector<std::string>{"c", "d", "b"}));
  EXPECT_EQ(results[0].evaluations, 3);
  EXPECT_EQ(results[2].evaluations, 2);
  // Each got its upstream's finished result.
  EXPECT_EQ(journal.upstreamSeen["b"], std::vector<std::string>{"a"});
  EXPECT_EQ(journal.upstreamSeen["c"], std::vector<std::string>{"b"});
  EXPECT_EQ(journal.upstreamEvaluationsSeen["c"], std::vector<int>{2});
  EXPECT_EQ(journal.upstreamSeen["d"], std::vector<std::string>{"a"});
  EXPECT_TRUE(journal.upstreamSeen["a"].empty());
  // Runtimes include the upstream's.
  EXPECT_GE(results[0].runtime_s, results[2].runtime_s);
}

TEST(PipelineRegistry, AnUnknownNameIsRefusedBeforeAnyWorkListingTheRegistry) {
  Journal journal;
  const std::vector<PipelineDefinition> registry = fakeRegistry(journal);
  try {
    estimation::runPipelines({"a", "e"}, simulatedInput(), {}, {}, registry);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("unknown pipeline 'e' (known: a, b, c, d)"),
              std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(journal.ran.empty());
  try {
    estimation::runPipeline("fused-later", simulatedInput(), {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    std::string known;
    for (const std::string& name : estimation::pipelineNames()) {
      known += (known.empty() ? "" : ", ") + name;
    }
    EXPECT_NE(std::string(error.what()).find("(known: " + known + ")"), std::string::npos)
        << error.what();
  }
}

TEST(PipelineRegistry, APipelineStartingFromItselfIsRefused) {
  Journal journal;
  const std::vector<PipelineDefinition> registry = {fake("x", {"y"}, 1.0, 1, journal),
                                                    fake("y", {"x"}, 1.0, 1, journal)};
  EXPECT_THROW(estimation::runPipelines({"x"}, simulatedInput(), {}, {}, registry),
               std::invalid_argument);
  EXPECT_TRUE(journal.ran.empty());
}

TEST(PipelineRegistry, ProgressRisesFromZeroToOneOverTheWholeRun) {
  Journal journal;
  const std::vector<PipelineDefinition> registry = fakeRegistry(journal);
  std::vector<RunProgress> reports;
  RunControl control;
  control.progress = [&reports](const RunProgress& progress) { reports.push_back(progress); };
  estimation::runPipelines({"c", "d"}, simulatedInput(), {}, control, registry);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.front().fraction, 0.0);
  EXPECT_EQ(reports.back().fraction, 1.0);
  for (std::size_t i = 1; i < reports.size(); ++i) {
    EXPECT_GE(reports[i].fraction, reports[i - 1].fraction) << i;
  }
  // Weighted by the expected costs (a 1, b 2, c 1, d 4 of 8): b's midpoint at (1 + 1) / 8,
  // d's start at 4 / 8.
  std::map<std::string, std::vector<double>> fractions;
  for (const RunProgress& report : reports) fractions[report.stage].push_back(report.fraction);
  EXPECT_EQ(fractions["b"], (std::vector<double>{0.125, 0.25, 0.375, 0.375}));
  EXPECT_EQ(fractions["d"].front(), 0.5);
}

TEST(PipelineRegistry, ACancelLetsTheRunningPipelineFinishAndStartsNoFurtherOne) {
  Journal journal;
  CancelToken cancel;
  std::vector<PipelineDefinition> registry = fakeRegistry(journal);
  registry[1] = fake("b", {"a"}, 2.0, 2, journal, [&cancel] { cancel.requestCancel(); });
  int reportsAfterCancel = 0;
  RunControl control;
  control.cancel = &cancel;
  control.progress = [&](const RunProgress&) {
    if (cancel.cancelRequested()) ++reportsAfterCancel;
  };
  const std::vector<PipelineResult> results =
      estimation::runPipelines({"c", "d"}, simulatedInput(), {}, control, registry);
  // c was running (its upstream b cancelled): it ends with what b returned; d never starts.
  EXPECT_EQ(journal.ran, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(namesOf(results), std::vector<std::string>{"c"});
  // The fakes report after the request; the runner itself does not.
  EXPECT_EQ(reportsAfterCancel, 3);  // b's 1.0, c's 0.5 and 1.0
}

TEST(PipelineRegistry, RealPipelinesStartFromTheirUpstreamsResultComputedOnce) {
  const estimation::EstimationInput& input = simulatedInput();
  std::vector<RunProgress> reports;
  RunControl control;
  control.progress = [&reports](const RunProgress& progress) { reports.push_back(progress); };
  const std::vector<PipelineResult> all =
      estimation::runPipelines(estimation::pipelineNames(), input, {}, control);
  ASSERT_EQ(namesOf(all), estimation::pipelineNames());
  const PipelineResult& partial = all[1];
  const PipelineResult& proposed = all[2];
  const PipelineResult& fused = all[3];

  // Each stage runs once, in dependency order, and the fraction never falls.
  std::vector<std::string> stages;
  std::map<std::string, int> evaluationReports;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    if (stages.empty() || stages.back() != reports[i].stage) stages.push_back(reports[i].stage);
    if (reports[i].evaluation > 0) ++evaluationReports[reports[i].stage];
    if (i > 0) EXPECT_GE(reports[i].fraction, reports[i - 1].fraction) << i;
  }
  EXPECT_EQ(stages, estimation::pipelineNames());
  EXPECT_EQ(reports.front().fraction, 0.0);
  EXPECT_EQ(reports.back().fraction, 1.0);
  // One orientation fit: proposed counts it in its evaluations and did not evaluate it again.
  EXPECT_EQ(evaluationReports["partial"], partial.evaluations);
  EXPECT_EQ(evaluationReports["proposed"], proposed.evaluations - partial.evaluations);

  // The same numbers as each pipeline on its own.
  const PipelineResult alone = estimation::runPipeline("proposed", input, {});
  EXPECT_EQ(alone.pipeline, "proposed");
  EXPECT_EQ(alone.status, proposed.status);
  EXPECT_EQ(alone.evaluations, proposed.evaluations);
  EXPECT_EQ(alone.objective_deg2, proposed.objective_deg2);
  ASSERT_EQ(alone.sensors.size(), proposed.sensors.size());
  for (std::size_t s = 0; s < alone.sensors.size(); ++s) {
    EXPECT_EQ(alone.sensors[s].accBias_m_s2, proposed.sensors[s].accBias_m_s2);
    EXPECT_EQ(alone.sensors[s].trajectory.position_m, proposed.sensors[s].trajectory.position_m);
  }
  const std::vector<PipelineResult> fusedOnly = estimation::runPipelines({"fused"}, input, {});
  ASSERT_EQ(namesOf(fusedOnly), std::vector<std::string>{"fused"});
  EXPECT_EQ(fusedOnly[0].objective_deg2, fused.objective_deg2);
  EXPECT_EQ(fusedOnly[0].evaluations, fused.evaluations);
}

TEST(PipelineRegistry, AnalyzeTrialHoldsTheRequestedPipelinesWithOneProgressOverThemAll) {
  const sim::SimulatedTrial trial = sim::simulateTrial(bladePutter(), {}, 4);
  std::vector<RunProgress> reports;
  RunControl control;
  control.progress = [&reports](const RunProgress& progress) { reports.push_back(progress); };
  const analysis::TrialAnalysis analysis = analysis::analyzeTrial(
      "trial", bladePutter(), trial.imus, nullptr, {}, {"fused", "standard"}, control);
  EXPECT_EQ(namesOf(analysis.pipelines), (std::vector<std::string>{"fused", "standard"}));
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.front().stage, "partial");
  EXPECT_EQ(reports.front().fraction, 0.0);
  EXPECT_EQ(reports.back().stage, "standard");
  EXPECT_EQ(reports.back().fraction, 1.0);
  for (std::size_t i = 1; i < reports.size(); ++i) {
    EXPECT_GE(reports[i].fraction, reports[i - 1].fraction) << i;
  }
}

}  // namespace
}  // namespace puttkin
