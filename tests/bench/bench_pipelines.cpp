// Pipeline speed (docs/PIPELINES.md, docs/FUSED_SMOOTHER.md). Targets, two IMUs, a 6 s trial at 100
// Hz: proposed pipeline median <= 0.2 s; fused smoother (its proposed start included) <= 1 s. Also
// where the time goes: one filter + strapdown pass with Jets (what every evaluation runs per IMU),
// one evaluation of objective, constraints and all their derivatives, and each pipeline whole.
// Run: build/release/tests/bench/puttkin_bench_pipelines --benchmark_repetitions=7

#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include "core/estimation/pipeline.h"
#include "core/estimation/sensor_pass.h"
#include "core/estimation/stroke_problem.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"

namespace {

using namespace puttkin;

/// A default simulated stroke: 2 s address, the stroke, 2 s finish; about 6 s at 100 Hz.
const estimation::EstimationInput& sixSecondTrial() {
  static const estimation::EstimationInput input = [] {
    const model::PutterModel model =
        model::loadPutterModel(PUTTKIN_RESOURCES_DIR "/models/blade_putter.json").model;
    sim::TrialSimulationSettings settings;
    sim::StrokeProfile profile = sim::randomStrokeProfile(42);
    profile.address_s = 2.0;
    profile.finish_s = 2.0;
    settings.profile = profile;
    return estimation::makeEstimationInput(model, sim::simulateTrial(model, settings, 42).imus);
  }();
  return input;
}

void BM_SensorPassJet(benchmark::State& state) {
  const estimation::EstimationInput& input = sixSecondTrial();
  using Jet = ceres::Jet<double, 7>;
  estimation::SensorParameters<Jet> parameters;
  estimation::SensorPass<Jet> pass;
  for (auto _ : state) {
    estimation::runSensorPass<Jet>(input.imus[0], parameters, input.phases.staticBefore,
                                   estimation::GyroIntegration::IntervalMean, pass);
    benchmark::DoNotOptimize(pass.navigation.position_m.data());
  }
  state.counters["samples"] = static_cast<double>(input.imus[0].size());
}
BENCHMARK(BM_SensorPassJet)->Unit(benchmark::kMillisecond);

void BM_ProposedEvaluation(benchmark::State& state) {
  const estimation::EstimationInput& input = sixSecondTrial();
  const estimation::PipelineSettings settings;
  const estimation::StrokeProblem problem(input, settings,
                                          std::vector<estimation::SensorParameters<double>>(2),
                                          {true, true, true}, true);
  estimation::StrokeProblem::Evaluation evaluation;
  const Eigen::VectorXd x = problem.startPoint();
  for (auto _ : state) {
    problem.evaluate(x, evaluation);
    benchmark::DoNotOptimize(evaluation.value);
  }
  state.counters["constraints"] = static_cast<double>(problem.constraintCount());
}
BENCHMARK(BM_ProposedEvaluation)->Unit(benchmark::kMillisecond);

void BM_Pipeline(benchmark::State& state, const std::string& name) {
  const estimation::EstimationInput& input = sixSecondTrial();
  const estimation::PipelineSettings settings;
  int evaluations = 0;
  for (auto _ : state) {
    const estimation::PipelineResult result = estimation::runPipeline(name, input, settings);
    evaluations = result.evaluations;
    benchmark::DoNotOptimize(result.objective_deg2);
  }
  state.counters["evaluations"] = evaluations;
  state.counters["samples"] = static_cast<double>(input.imus[0].size());
}
BENCHMARK_CAPTURE(BM_Pipeline, standard, std::string("standard"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, partial, std::string("partial"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, proposed, std::string("proposed"))->Unit(benchmark::kMillisecond);
// evaluations = the smoother's Ceres iterations.
BENCHMARK_CAPTURE(BM_Pipeline, fused, std::string("fused"))->Unit(benchmark::kMillisecond);

}  // namespace
