#include "core/estimation/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/estimation/fused_smoother.h"
#include "core/estimation/sensor_pass.h"
#include "core/estimation/sqp_optimiser.h"
#include "core/estimation/strapdown.h"
#include "core/estimation/stroke_problem.h"

namespace puttkin::estimation {
namespace {

void checkInput(const EstimationInput& input) {
  const std::size_t sensorCount = input.model.sensors.size();
  if (sensorCount < 2 || input.imus.size() != sensorCount) {
    throw std::invalid_argument("pipeline: " + std::to_string(input.imus.size()) +
                                " IMU recordings for a model with " + std::to_string(sensorCount) +
                                " sensors (need one per sensor, at least two)");
  }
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

struct Solved {
  std::vector<SensorParameters<double>> parameters;
  SqpResult result;
  std::vector<ConstraintReport> constraints;
};

/// Minimises the stroke problem over the `free` parameters from `start`.
Solved solve(const EstimationInput& input, const PipelineSettings& settings,
             std::vector<SensorParameters<double>> start, FreeParameters free, bool constrained,
             const RunControl& control, const std::string& stage) {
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
  solved.result = minimiseSqp(smooth, settings.optimiser, control, stage);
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
  for (std::vector<SensorParameters<double>>& start :
       proposedStarts(input, settings, orientationFit)) {
    Solved solved = solve(input, settings, std::move(start), FreeParameters{true, true, true}, true,
                          control, "proposed");
    evaluations += solved.result.evaluations;
    const PipelineStatus status = solved.result.status;
    const double merit = proposedMerit(input, settings, solved.parameters);
    const bool first = evaluations == solved.result.evaluations;
    const bool tilted =
        relativeOrientation_deg2(input, settings, solved.parameters) > orientationFit_deg2;
    if (first || merit < bestMerit) {
      best = std::move(solved);
      bestMerit = merit;
    }
    if (!tilted || status == PipelineStatus::Cancelled || status == PipelineStatus::Failed) break;
  }
  best.result.evaluations = evaluations;
  return best;
}

}  // namespace

EstimationInput makeEstimationInput(const model::PutterModel& model, std::vector<ImuRecording> imus,
                                    const PhaseSegmentationSettings& settings) {
  if (imus.size() != model.sensors.size() || imus.size() < 2) {
    throw std::invalid_argument("pipeline: " + std::to_string(imus.size()) +
                                " IMU recordings for a model with " +
                                std::to_string(model.sensors.size()) + " sensors");
  }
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

const std::vector<std::string>& pipelineNames() {
  static const std::vector<std::string> names = {"standard", "partial", "proposed", "fused"};
  return names;
}

PipelineResult runPipeline(const std::string& name, const EstimationInput& input,
                           const PipelineSettings& settings, const RunControl& control) {
  const auto started = std::chrono::steady_clock::now();
  if (const std::string problem = findProblem(settings); !problem.empty()) {
    throw std::invalid_argument("pipeline settings: " + problem);
  }
  checkInput(input);
  if (name == "fused") return runFusedSmoother(input, settings, control);
  PipelineResult result;
  result.pipeline = name;
  std::vector<SensorParameters<double>> parameters;
  if (name == "standard") {
    parameters = standardParameters(input, settings, nullptr);
    result.status = PipelineStatus::Ok;
    result.message = "fixed parameters";
  } else if (name == "partial" || name == "proposed") {
    // Partial: the orientation fit. Proposed starts from it and adds the accelerometer biases
    // and the constraints: the orientation fit is nearly independent of b_a, and from its
    // point the constraints are mostly met by b_a, rather than by tilting the filters.
    Solved solved = solve(input, settings, standardParameters(input, settings, &settings.bounds),
                          FreeParameters{true, true, false}, false, control, name);
    if (name == "proposed" && solved.result.status != PipelineStatus::Cancelled &&
        solved.result.status != PipelineStatus::Failed) {
      const int orientationEvaluations = solved.result.evaluations;
      solved = solveProposed(input, settings, solved.parameters, control);
      solved.result.evaluations += orientationEvaluations;
    }
    parameters = solved.parameters;
    result.status = solved.result.status;
    result.message = solved.result.message;
    result.evaluations = solved.result.evaluations;
    result.maxViolation = solved.result.maxViolation;
    result.constraints = std::move(solved.constraints);
  } else {
    throw std::invalid_argument("unknown pipeline '" + name +
                                "' (known: standard, partial, proposed, fused)");
  }
  const StrokeProblem atResult(input, settings, parameters, FreeParameters{false, false, false},
                               false);
  result.objective_deg2 = atResult.evaluate(Eigen::VectorXd()).relativeOrientation_deg2;
  result.sensors = estimates(input, settings, parameters);
  result.runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace puttkin::estimation
