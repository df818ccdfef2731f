#include "core/estimation/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/estimation/fused_smoother.h"
#include "core/estimation/sensor_pass.h"
#include "core/estimation/sqp_optimiser.h"
#include "core/estimation/strapdown.h"
#include "core/estimation/stroke_problem.h"

namespace puttkin::estimation {
namespace {

void checkInput(const EstimationInput& input) {
  checkSensorCount(input.model, input.imus.size());
  const std::size_t sensorCount = input.model.sensors.size();
  const ImuRecording& first = input.imus[0];
  for (std::size_t sensor = 0; sensor < sensorCount; ++sensor) {
    const ImuRecording& imu = input.imus[sensor];
    if (!imu.hasGyro || !imu.hasAcc) {
      throw std::invalid_argument("pipeline: the '" + input.model.sensors[sensor].name +
                                  "' recording lacks gyroscope or accelerometer data");
    }
    if (imu.acc_m_s2.rows() != first.acc_m_s2.rows() ||
        std::abs(imu.rate_hz - first.rate_hz) > 1e-6 * first.rate_hz) {
      throw std::invalid_argument("pipeline: the '" + input.model.sensors[sensor].name +
                                  "' recording is not sample-aligned with the '" +
                                  input.model.sensors[0].name + "' one (count or rate)");
    }
  }
  if (input.phases.staticBefore.size() == 0 ||
      input.phases.staticAfter.end > static_cast<std::size_t>(first.acc_m_s2.rows())) {
    throw std::invalid_argument("pipeline: the phases do not fit the recordings");
  }
}

/// The standard parameters: the fixed gain, the gyro mean over the static window before the
/// swing, no accelerometer bias. With `bounds`, the optimisers' start: the start gain
/// instead, everything clipped into the bounds.
std::vector<SensorParameters<double>> standardParameters(const EstimationInput& input,
                                                         const PipelineSettings& settings,
                                                         const ParameterBounds* bounds) {
  std::vector<SensorParameters<double>> parameters;
  const SampleRange& still = input.phases.staticBefore;
  for (const ImuRecording& imu : input.imus) {
    SensorParameters<double> p;
    p.beta_rad_s = settings.standardBeta_rad_s;
    p.gyroBias_rad_s = imu.gyro_rad_s
                           .middleRows(static_cast<Eigen::Index>(still.begin),
                                       static_cast<Eigen::Index>(still.size()))
                           .colwise()
                           .mean()
                           .transpose();
    if (bounds != nullptr) {
      p.beta_rad_s =
          std::clamp(settings.startBeta_rad_s, bounds->beta_rad_s.lower, bounds->beta_rad_s.upper);
      p.gyroBias_rad_s = p.gyroBias_rad_s.cwiseMax(bounds->gyroBias_rad_s.lower)
                             .cwiseMin(bounds->gyroBias_rad_s.upper);
    }
    parameters.push_back(p);
  }
  return parameters;
}

/// Every sensor's trajectory in the first sensor's navigation frame: headings tied at the
/// end of the first static window, positions offset by the model's lever arm at the start.
std::vector<SensorEstimate> estimates(const EstimationInput& input,
                                      const PipelineSettings& settings,
                                      const std::vector<SensorParameters<double>>& parameters) {
  const PhaseSegmentation& phases = input.phases;
  const std::size_t tieSample = phases.staticBefore.end - 1;
  const std::size_t startSample = phases.staticBefore.begin;
  std::vector<SensorEstimate> result;
  std::vector<Eigen::Quaterniond> firstOrientation;
  for (std::size_t sensor = 0; sensor < input.imus.size(); ++sensor) {
    const ImuRecording& imu = input.imus[sensor];
    const SensorPass<double> pass = runSensorPass<double>(
        imu, parameters[sensor], phases.staticBefore, settings.gyroIntegration);
    Eigen::Quaterniond heading = Eigen::Quaterniond::Identity();
    Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
    if (sensor == 0) {
      firstOrientation = pass.orientation;
    } else {
      const model::RelativePose relative = model::relativeSensorPose(
          input.model, input.model.sensors[0].name, input.model.sensors[sensor].name);
      heading = headHeadingCorrection<double>(firstOrientation[tieSample],
                                              pass.orientation[tieSample], relative.rotation);
      offset_m = firstOrientation[startSample] * relative.leverArm_m;
    }
    SensorEstimate estimate;
    estimate.sensor = input.model.sensors[sensor].name;
    estimate.beta_rad_s = parameters[sensor].beta_rad_s;
    estimate.gyroBias_rad_s = parameters[sensor].gyroBias_rad_s;
    estimate.accBias_m_s2 = parameters[sensor].accBias_m_s2;
    Trajectory& trajectory = estimate.trajectory;
    trajectory.time_s = imu.time_s;
    trajectory.orientation.reserve(pass.orientation.size());
    for (const Eigen::Quaterniond& q : pass.orientation) {
      trajectory.orientation.push_back((heading * q).normalized());
    }
    const Eigen::Matrix3d turn = heading.toRotationMatrix();
    trajectory.position_m =
        (pass.navigation.position_m * turn.transpose()).rowwise() + offset_m.transpose();
    trajectory.velocity_m_s = pass.navigation.velocity_m_s * turn.transpose();
    result.push_back(std::move(estimate));
  }
  return result;
}

PipelineStatus statusOf(SqpStatus status) {
  switch (status) {
    case SqpStatus::Converged: return PipelineStatus::Ok;
    case SqpStatus::Stalled: return PipelineStatus::Stalled;
    case SqpStatus::MaxEvaluations: return PipelineStatus::MaxEvaluations;
    case SqpStatus::Infeasible: return PipelineStatus::Infeasible;
    case SqpStatus::Cancelled: return PipelineStatus::Cancelled;
    case SqpStatus::Failed: return PipelineStatus::Failed;
  }
  return PipelineStatus::Failed;
}

struct Solved {
  std::vector<SensorParameters<double>> parameters;
  SqpResult result;
  std::vector<ConstraintReport> constraints;
};

/// Minimises the stroke problem over the `free` parameters from `start`.
Solved solve(const EstimationInput& input, const PipelineSettings& settings,
             std::vector<SensorParameters<double>> start, FreeParameters free, bool constrained,
             const RunControl& control) {
  const StrokeProblem problem(input, settings, std::move(start), free, constrained);
  SmoothProblem smooth;
  smooth.start = problem.startPoint();
  smooth.lower = problem.lowerBounds();
  smooth.upper = problem.upperBounds();
  smooth.typicalScale = problem.typicalScale();
  smooth.constraintCount = static_cast<Eigen::Index>(problem.constraintCount());
  smooth.constraintGroups = problem.constraintGroups();
  smooth.groupCount = problem.constraintGroupCount();
  StrokeProblem::Evaluation evaluation;
  smooth.evaluate = [&problem, &evaluation](const Eigen::VectorXd& x, double& f,
                                            Eigen::VectorXd& gradient, Eigen::VectorXd& constraints,
                                            Eigen::MatrixXd& jacobian) {
    problem.evaluate(x, evaluation);
    f = evaluation.value;
    gradient = evaluation.gradient;
    constraints = evaluation.constraints;
    jacobian = evaluation.jacobian;  // same size every time: a copy, no allocation
  };
  Solved solved;
  solved.result = minimiseSqp(smooth, settings.optimiser, control);
  solved.parameters = problem.unpack(solved.result.x);
  if (constrained) solved.constraints = problem.report(solved.result.x);
  return solved;
}

/// The elastic merit (sqp_optimiser.h) of the proposed problem at `parameters`.
double proposedMerit(const EstimationInput& input, const PipelineSettings& settings,
                     const std::vector<SensorParameters<double>>& parameters) {
  const StrokeProblem problem(input, settings, parameters, FreeParameters{true, true, true}, true);
  const StrokeProblem::Evaluation evaluation = problem.evaluate(problem.startPoint());
  const std::vector<std::size_t> groups = problem.constraintGroups();
  std::vector<double> violation(problem.constraintGroupCount(), 0.0);
  for (Eigen::Index i = 0; i < evaluation.constraints.size(); ++i) {
    double& worst = violation[groups[static_cast<std::size_t>(i)]];
    worst = std::max(worst, evaluation.constraints[i]);
  }
  double merit = evaluation.value;
  for (double v : violation) merit += settings.optimiser.violationPenalty * v;
  return std::isfinite(merit) ? merit : std::numeric_limits<double>::infinity();
}

/// The proposed pipeline's starts from the orientation fit, best merit first: its
/// accelerometer biases fitted to the static windows, and zero (the fit assumes the drift
/// comes from b_a; a gyro bias error left by the orientation fit can make it worse).
std::vector<std::vector<SensorParameters<double>>> proposedStarts(
    const EstimationInput& input, const PipelineSettings& settings,
    const std::vector<SensorParameters<double>>& orientationFit) {
  std::vector<SensorParameters<double>> fitted =
      fitAccelerometerBiasesToStaticWindows(input, settings, orientationFit);
  if (proposedMerit(input, settings, fitted) < proposedMerit(input, settings, orientationFit)) {
    return {std::move(fitted), orientationFit};
  }
  return {orientationFit, std::move(fitted)};
}

/// J (deg^2) at `parameters`.
double relativeOrientation_deg2(const EstimationInput& input, const PipelineSettings& settings,
                                const std::vector<SensorParameters<double>>& parameters) {
  const StrokeProblem problem(input, settings, parameters, FreeParameters{false, false, false},
                              false);
  return problem.evaluate(Eigen::VectorXd()).relativeOrientation_deg2;
}

/// The proposed pipeline's constrained solve from the best start. Freeing b_a normally lowers
/// J below the orientation fit's; when the solve ends above it, it met the constraints by
/// tilting the filters (a local minimum its start led into), and the next start is tried too,
/// the lower merit kept.
Solved solveProposed(const EstimationInput& input, const PipelineSettings& settings,
                     const std::vector<SensorParameters<double>>& orientationFit,
                     const RunControl& control) {
  const double orientationFit_deg2 = relativeOrientation_deg2(input, settings, orientationFit);
  Solved best;
  double bestMerit = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  std::vector<std::vector<SensorParameters<double>>> starts =
      proposedStarts(input, settings, orientationFit);
  const double share = 1.0 / static_cast<double>(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    // Each start its share of the progress: the second runs only when the first tilted.
    const RunControl startControl =
        control.part(share * static_cast<double>(i), share * static_cast<double>(i + 1));
    Solved solved = solve(input, settings, std::move(starts[i]), FreeParameters{true, true, true},
                          true, startControl);
    evaluations += solved.result.evaluations;
    const SqpStatus status = solved.result.status;
    const double merit = proposedMerit(input, settings, solved.parameters);
    const bool first = evaluations == solved.result.evaluations;
    const bool tilted =
        relativeOrientation_deg2(input, settings, solved.parameters) > orientationFit_deg2;
    if (first || merit < bestMerit) {
      best = std::move(solved);
      bestMerit = merit;
    }
    if (!tilted || status == SqpStatus::Cancelled || status == SqpStatus::Failed) break;
  }
  best.result.evaluations = evaluations;
  return best;
}

/// The result at `parameters`: J and every sensor's trajectory filled in.
PipelineResult resultAt(const EstimationInput& input, const PipelineSettings& settings,
                        const std::vector<SensorParameters<double>>& parameters,
                        PipelineResult result) {
  const StrokeProblem atResult(input, settings, parameters, FreeParameters{false, false, false},
                               false);
  result.objective_deg2 = atResult.evaluate(Eigen::VectorXd()).relativeOrientation_deg2;
  result.sensors = estimates(input, settings, parameters);
  return result;
}

/// A solve's outcome as a pipeline result at its parameters.
PipelineResult resultOf(const EstimationInput& input, const PipelineSettings& settings,
                        Solved solved) {
  PipelineResult result;
  result.status = statusOf(solved.result.status);
  result.message = solved.result.message;
  result.evaluations = solved.result.evaluations;
  result.maxViolation = solved.result.maxViolation;
  result.constraints = std::move(solved.constraints);
  return resultAt(input, settings, solved.parameters, std::move(result));
}

/// The parameters a result was computed with (exactly: the same numbers).
std::vector<SensorParameters<double>> parametersOf(const PipelineResult& result) {
  std::vector<SensorParameters<double>> parameters;
  for (const SensorEstimate& sensor : result.sensors) {
    SensorParameters<double> p;
    p.beta_rad_s = sensor.beta_rad_s;
    p.gyroBias_rad_s = sensor.gyroBias_rad_s;
    p.accBias_m_s2 = sensor.accBias_m_s2;
    parameters.push_back(p);
  }
  return parameters;
}

PipelineResult runStandard(const EstimationInput& input, const PipelineSettings& settings,
                           const UpstreamResults& /*upstream*/, const RunControl& /*control*/) {
  PipelineResult result;
  result.status = PipelineStatus::Ok;
  result.message = "fixed parameters";
  return resultAt(input, settings, standardParameters(input, settings, nullptr), std::move(result));
}

/// The orientation fit: beta and the gyro biases, bounds only.
PipelineResult runPartial(const EstimationInput& input, const PipelineSettings& settings,
                          const UpstreamResults& /*upstream*/, const RunControl& control) {
  return resultOf(input, settings,
                  solve(input, settings, standardParameters(input, settings, &settings.bounds),
                        FreeParameters{true, true, false}, false, control));
}

/// From the orientation fit (partial), adds the accelerometer biases and the constraints: the
/// orientation fit is nearly independent of b_a, and from its point the constraints are
/// mostly met by b_a, rather than by tilting the filters. A stopped orientation fit is the
/// result as it is. `evaluations` counts the orientation fit's too.
PipelineResult runProposed(const EstimationInput& input, const PipelineSettings& settings,
                           const UpstreamResults& upstream, const RunControl& control) {
  const PipelineResult& orientationFit = *upstream.at(0);
  if (orientationFit.status == PipelineStatus::Cancelled ||
      orientationFit.status == PipelineStatus::Failed) {
    return orientationFit;
  }
  PipelineResult result = resultOf(
      input, settings, solveProposed(input, settings, parametersOf(orientationFit), control));
  result.evaluations += orientationFit.evaluations;
  return result;
}

PipelineResult runFused(const EstimationInput& input, const PipelineSettings& settings,
                        const UpstreamResults& upstream, const RunControl& control) {
  return runFusedSmoother(input, settings, *upstream.at(0), control);
}

/// One run of some pipelines: the plan (every pipeline needed, upstream first), each one's
/// share of the progress, and the results computed so far.
class PipelineRun {
 public:
  PipelineRun(const std::vector<std::string>& names, const EstimationInput& input,
              const PipelineSettings& settings, const RunControl& control,
              const std::vector<PipelineDefinition>& registry)
      : input_(input), settings_(settings), control_(control), registry_(registry) {
    for (const std::string& name : names) {
      std::vector<std::string> path;
      plan(name, path);
    }
    double total_ms = 0.0;
    for (const Step& step : steps_) total_ms += step.definition->expectedCost_ms;
    double done_ms = 0.0;
    for (Step& step : steps_) {
      step.begin = done_ms / total_ms;
      done_ms += step.definition->expectedCost_ms;
      step.end = done_ms / total_ms;
    }
    if (steps_.empty()) return;
    if (const std::string problem = findProblem(settings); !problem.empty()) {
      throw std::invalid_argument("pipeline settings: " + problem);
    }
    checkInput(input);
  }

  /// Pipeline `name`'s result (one of the names given), computed with its upstream ones on
  /// the first call.
  const PipelineResult& result(const std::string& name) { return compute(indexOf(name)); }

 private:
  struct Step {
    const PipelineDefinition* definition = nullptr;
    std::vector<std::size_t> upstream;  ///< indices into steps_
    double begin = 0.0;                 ///< progress fraction at its start
    double end = 0.0;
    std::optional<PipelineResult> result;
    double own_s = 0.0;  ///< its own runtime
  };

  std::size_t indexOf(const std::string& name) const {
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      if (steps_[i].definition->name == name) return i;
    }
    throw std::logic_error("pipeline run: '" + name + "' is not in the plan");
  }

  /// Adds `name` to the plan after its upstream pipelines; `path` are the pipelines that
  /// start from it (to refuse a cycle).
  std::size_t plan(const std::string& name, std::vector<std::string>& path) {
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      if (steps_[i].definition->name == name) return i;
    }
    if (std::find(path.begin(), path.end(), name) != path.end()) {
      throw std::invalid_argument("pipeline '" + name + "' starts from itself");
    }
    const PipelineDefinition& definition = findPipeline(name, registry_);
    if (!(definition.expectedCost_ms > 0.0)) {
      throw std::invalid_argument("pipeline '" + name + "': expected cost must be > 0");
    }
    path.push_back(name);
    Step step;
    step.definition = &definition;
    for (const std::string& upstream : definition.upstream) {
      step.upstream.push_back(plan(upstream, path));
    }
    path.pop_back();
    steps_.push_back(std::move(step));
    return steps_.size() - 1;
  }

  const PipelineResult& compute(std::size_t index) {
    if (steps_[index].result) return *steps_[index].result;
    UpstreamResults upstream;
    for (std::size_t u : steps_[index].upstream) upstream.push_back(&compute(u));
    Step& step = steps_[index];
    const std::string& name = step.definition->name;
    // Every report of the pipeline carries its name, whatever runs inside it.
    const RunControl control = control_.part(step.begin, step.end).named(name);
    // No report after a cancel request: the caller may be tearing down what it reports to.
    if (!control.cancelRequested()) control.report({name, 0.0});
    const auto started = std::chrono::steady_clock::now();
    PipelineResult result = step.definition->run(input_, settings_, upstream, control);
    step.own_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    result.pipeline = name;
    std::vector<bool> counted(steps_.size(), false);
    result.runtime_s = runtimeWithUpstream_s(index, counted);
    if (!control.cancelRequested()) control.report({name, 1.0});
    step.result = std::move(result);
    return *step.result;
  }

  /// The own runtimes of step `index` and of every step it starts from, each once.
  double runtimeWithUpstream_s(std::size_t index, std::vector<bool>& counted) const {
    if (counted[index]) return 0.0;
    counted[index] = true;
    double total_s = steps_[index].own_s;
    for (std::size_t u : steps_[index].upstream) total_s += runtimeWithUpstream_s(u, counted);
    return total_s;
  }

  const EstimationInput& input_;
  const PipelineSettings& settings_;
  const RunControl& control_;
  const std::vector<PipelineDefinition>& registry_;
  std::vector<Step> steps_;  ///< upstream before downstream
};

}  // namespace

void checkSensorCount(const model::PutterModel& model, std::size_t imuCount) {
  const std::size_t sensorCount = model.sensors.size();
  if (sensorCount < 2 || imuCount != sensorCount) {
    throw std::invalid_argument(std::to_string(imuCount) + " IMU recordings for a model with " +
                                std::to_string(sensorCount) +
                                " sensors (need one per sensor, at least two)");
  }
}

EstimationInput makeEstimationInput(const model::PutterModel& model, std::vector<ImuRecording> imus,
                                    const PhaseSegmentationSettings& settings) {
  checkSensorCount(model, imus.size());
  EstimationInput input;
  input.model = model;
  input.phases = segmentPhases(imus[0], imus[1], settings);
  input.imus = std::move(imus);
  return input;
}

const char* toString(PipelineStatus status) {
  switch (status) {
    case PipelineStatus::Ok: return "ok";
    case PipelineStatus::Stalled: return "stalled";
    case PipelineStatus::MaxEvaluations: return "max-evaluations";
    case PipelineStatus::Infeasible: return "infeasible";
    case PipelineStatus::Cancelled: return "cancelled";
    case PipelineStatus::Failed: return "failed";
  }
  return "failed";
}

const std::vector<PipelineDefinition>& pipelineRegistry() {
  // Expected costs: the median runtimes of docs/PIPELINES.md and docs/FUSED_SMOOTHER.md
  // ("Speed"), each without its upstream's.
  static const std::vector<PipelineDefinition> registry = {
      {"standard", {}, 4.0, runStandard},
      {"partial", {}, 45.0, runPartial},
      {"proposed", {"partial"}, 96.0, runProposed},
      {"fused", {"proposed"}, 117.0, runFused},
  };
  return registry;
}

const std::vector<std::string>& pipelineNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> result;
    for (const PipelineDefinition& definition : pipelineRegistry()) {
      result.push_back(definition.name);
    }
    return result;
  }();
  return names;
}

const PipelineDefinition& findPipeline(const std::string& name,
                                       const std::vector<PipelineDefinition>& registry) {
  std::string known;
  for (const PipelineDefinition& definition : registry) {
    if (definition.name == name) return definition;
    known += (known.empty() ? "" : ", ") + definition.name;
  }
  throw std::invalid_argument("unknown pipeline '" + name + "' (known: " + known + ")");
}

std::vector<PipelineResult> runPipelines(const std::vector<std::string>& names,
                                         const EstimationInput& input,
                                         const PipelineSettings& settings,
                                         const RunControl& control,
                                         const std::vector<PipelineDefinition>& registry) {
  PipelineRun run(names, input, settings, control, registry);
  std::vector<PipelineResult> results;
  for (const std::string& name : names) {
    if (control.cancelRequested()) break;
    results.push_back(run.result(name));
  }
  return results;
}

PipelineResult runPipeline(const std::string& name, const EstimationInput& input,
                           const PipelineSettings& settings, const RunControl& control) {
  PipelineRun run({name}, input, settings, control, pipelineRegistry());
  return run.result(name);
}

}  // namespace puttkin::estimation
