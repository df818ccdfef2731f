#include "core/estimation/fused_smoother.h"

#include <ceres/ceres.h>
#include <ceres/manifold.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/common/statistics.h"
#include "core/common/units.h"
#include "core/estimation/strapdown.h"

namespace puttkin::estimation {
namespace {

/// The kinematic ties define velocity and position from the accelerations; they measure
/// nothing. Their sigmas are the accelerometer's contribution to one step divided by this:
/// stiff enough that their violation stays far below a millimetre, soft enough that the
/// normal equations stay well conditioned (every factor of stiffness squared costs digits in
/// the Cholesky factor).
constexpr double kKinematicStiffness = 10.0;
/// The heading gauge (fused_smoother.h): heading is unobservable, so this only fixes the
/// navigation frame and never competes with a measurement.
constexpr double kHeadingGaugeSigma_rad = 1e-4;
/// Levenberg-Marquardt's first trust region (see runFusedSmoother).
constexpr double kInitialTrustRegionRadius = 1e12;

/// Every estimated number, in the blocks Ceres sees. Quaternions are w, x, y, z.
struct States {
  std::vector<std::array<double, 4>> orientation;  ///< reference sensor to navigation
  std::vector<Eigen::Vector3d> position_m;         ///< reference sensor origin, navigation
  std::vector<Eigen::Vector3d> velocity_m_s;
  std::vector<Eigen::Vector3d> acceleration_m_s2;  ///< gravity-free
  std::vector<Eigen::Vector3d> gyroBias_rad_s;     ///< per sensor
  std::vector<Eigen::Vector3d> accBias_m_s2;       ///< per sensor
  std::vector<Eigen::Vector3d> mount_rad;          ///< per sensor; the reference's stays zero
  std::vector<Eigen::Vector3d> leverArm_m;         ///< per sensor; the reference's stays zero
  std::vector<Eigen::Vector3d> gyroAxes_rad;       ///< per sensor, in its housing
  std::vector<Eigen::Vector3d> accAxes_rad;        ///< per sensor; the reference's stays zero
};

Eigen::Quaterniond quaternionOf(const std::array<double, 4>& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
}

/// The start: the proposed pipeline's reference-sensor trajectory and every sensor's biases;
/// the accelerations are its strapdown's (the kinematic ties then hold exactly).
States startFrom(const EstimationInput& input, const PipelineResult& proposed) {
  const std::size_t sensorCount = input.imus.size();
  const SensorEstimate& reference = proposed.sensors.at(0);
  const Trajectory& trajectory = reference.trajectory;
  const ImuRecording& imu = input.imus[0];
  States states;
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const Eigen::Quaterniond& q = trajectory.orientation[k];
    states.orientation.push_back({q.w(), q.x(), q.y(), q.z()});
    states.position_m.push_back(trajectory.position_m.row(static_cast<Eigen::Index>(k)));
    states.velocity_m_s.push_back(trajectory.velocity_m_s.row(static_cast<Eigen::Index>(k)));
    const Eigen::Vector3d force_m_s2 =
        imu.acc_m_s2.row(static_cast<Eigen::Index>(k)).transpose() - reference.accBias_m_s2;
    states.acceleration_m_s2.push_back(q * force_m_s2 -
                                       Eigen::Vector3d(0.0, 0.0, kNavigationGravity_m_s2));
  }
  for (std::size_t s = 0; s < sensorCount; ++s) {
    states.gyroBias_rad_s.push_back(proposed.sensors.at(s).gyroBias_rad_s);
    states.accBias_m_s2.push_back(proposed.sensors.at(s).accBias_m_s2);
  }
  states.mount_rad.assign(sensorCount, Eigen::Vector3d::Zero());
  states.leverArm_m.assign(sensorCount, Eigen::Vector3d::Zero());
  states.gyroAxes_rad.assign(sensorCount, Eigen::Vector3d::Zero());
  states.accAxes_rad.assign(sensorCount, Eigen::Vector3d::Zero());
  return states;
}

/// The model's pose of every sensor relative to the reference (identity and zero for it).
struct ModelMounts {
  std::vector<Eigen::Quaterniond> rotation;
  std::vector<Eigen::Vector3d> leverArm_m;
};

ModelMounts modelMounts(const model::PutterModel& model) {
  ModelMounts mounts;
  for (const model::Sensor& sensor : model.sensors) {
    const model::RelativePose relative =
        model::relativeSensorPose(model, model.sensors[0].name, sensor.name);
    mounts.rotation.emplace_back(Eigen::Quaterniond(relative.rotation).normalized());
    mounts.leverArm_m.push_back(relative.leverArm_m);
  }
  return mounts;
}

/// Reports every iteration and stops the solve on a cancel request.
class ProgressCallback final : public ceres::IterationCallback {
 public:
  ProgressCallback(const RunControl& control, int maxIterations)
      : control_(control), maxIterations_(maxIterations) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    const double budgetUsed =
        std::min(1.0, static_cast<double>(summary.iteration) / maxIterations_);
    control_.report({{}, budgetUsed, summary.iteration, summary.cost, 0.0});
    return control_.cancelRequested() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const RunControl& control_;
  int maxIterations_;
};

bool inRange(std::size_t k, const SampleRange& range) {
  return k >= range.begin && k < range.end;
}

/// Builds the least-squares problem over `states` (fused_smoother.h lists the residuals).
void buildProblem(const EstimationInput& input, const PipelineSettings& settings,
                  const ModelMounts& mounts, States& states, ceres::Problem& problem) {
  const FusedSettings& fused = settings.fused;
  const PhaseSegmentation& phases = input.phases;
  const std::size_t sensorCount = input.imus.size();
  const std::size_t count = states.orientation.size();
  const double rate_hz = input.imus[0].rate_hz;
  const double dt_s = 1.0 / rate_hz;
  const double gyroNoise_rad_s = fused.gyroNoiseDensity_rad_s_rtHz * std::sqrt(rate_hz);
  const double accSigma_m_s2 = fused.accNoiseDensity_m_s2_rtHz * std::sqrt(rate_hz);
  // Noise and scale error of one measurement: the scale error grows with what it measures.
  const auto sigmaOf = [](double noise, double scaleError, const Eigen::Vector3d& measured) {
    return std::hypot(noise, scaleError * measured.norm());
  };
  const double tieVelocity_m_s = accSigma_m_s2 * dt_s / kKinematicStiffness;
  const double tiePosition_m = tieVelocity_m_s * dt_s;

  for (auto& q : states.orientation) {
    problem.AddParameterBlock(q.data(), 4, new ceres::QuaternionManifold);
  }
  // The reference's mount (and its accelerometer's axes) is the frame the others are in.
  problem.AddParameterBlock(states.mount_rad[0].data(), 3);
  problem.SetParameterBlockConstant(states.mount_rad[0].data());
  problem.AddParameterBlock(states.accAxes_rad[0].data(), 3);
  problem.SetParameterBlockConstant(states.accAxes_rad[0].data());
  for (std::size_t s = 0; s < sensorCount; ++s) {
    problem.AddParameterBlock(states.leverArm_m[s].data(), 3);
    if (s == 0 || fused.leverArmPriorSigma_m == 0.0) {
      problem.SetParameterBlockConstant(states.leverArm_m[s].data());
    }
  }

  // The impact's samples: measured, but not rigid motion of the putter.
  const auto impactBegin = phases.impact.sample > 0 ? phases.impact.sample - 1 : 0;
  const auto impactEnd =
      phases.impact.sample + static_cast<std::size_t>(std::ceil(fused.impactWindow_s * rate_hz));
  ceres::LossFunction* impactLoss = new ceres::HuberLoss(fused.impactHuberScale);
  bool impactLossUsed = false;
  const auto lossAt = [&](std::size_t k) -> ceres::LossFunction* {
    if (k < impactBegin || k > impactEnd) return nullptr;
    impactLossUsed = true;
    return impactLoss;
  };

  for (std::size_t s = 0; s < sensorCount; ++s) {
    const ImuRecording& imu = input.imus[s];
    for (std::size_t k = 1; k < count; ++k) {
      const auto row = static_cast<Eigen::Index>(k);
      const Eigen::Vector3d latest = imu.gyro_rad_s.row(row).transpose();
      const Eigen::Vector3d measured =
          settings.gyroIntegration == GyroIntegration::IntervalMean
              ? Eigen::Vector3d(0.5 * (imu.gyro_rad_s.row(row - 1).transpose() + latest))
              : latest;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<fused::GyroResidual, 3, 4, 4, 3, 3, 3>(
              new fused::GyroResidual{measured, mounts.rotation[s], dt_s,
                                      sigmaOf(gyroNoise_rad_s, fused.gyroScaleError, measured)}),
          lossAt(k), states.orientation[k - 1].data(), states.orientation[k].data(),
          states.gyroBias_rad_s[s].data(), states.mount_rad[s].data(),
          states.gyroAxes_rad[s].data());
    }
    for (std::size_t k = 0; k < count; ++k) {
      const Eigen::Vector3d measured = imu.acc_m_s2.row(static_cast<Eigen::Index>(k)).transpose();
      const double sigma_m_s2 = sigmaOf(accSigma_m_s2, fused.accScaleError, measured);
      if (s == 0) {
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<fused::ReferenceForceResidual, 3, 4, 3, 3>(
                new fused::ReferenceForceResidual{measured, kNavigationGravity_m_s2, sigma_m_s2}),
            lossAt(k), states.orientation[k].data(), states.acceleration_m_s2[k].data(),
            states.accBias_m_s2[s].data());
      } else if (k > 0 && k + 1 < count) {
        // The rigid-body terms need the body rate on both sides of the sample.
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<fused::MountedForceResidual, 3, 4, 4, 4, 3, 3, 3, 3, 3>(
                new fused::MountedForceResidual{measured, mounts.rotation[s], mounts.leverArm_m[s],
                                                kNavigationGravity_m_s2, dt_s, sigma_m_s2}),
            lossAt(k), states.orientation[k - 1].data(), states.orientation[k].data(),
            states.orientation[k + 1].data(), states.acceleration_m_s2[k].data(),
            states.accBias_m_s2[s].data(), states.mount_rad[s].data(), states.accAxes_rad[s].data(),
            states.leverArm_m[s].data());
      }
    }
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<fused::VectorPrior, 3, 3>(
            new fused::VectorPrior{Eigen::Vector3d::Zero(), fused.accBiasPriorSigma_m_s2}),
        nullptr, states.accBias_m_s2[s].data());
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<fused::VectorPrior, 3, 3>(
            new fused::VectorPrior{Eigen::Vector3d::Zero(), fused.axisAlignmentSigma_rad}),
        nullptr, states.gyroAxes_rad[s].data());
    if (s > 0) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<fused::VectorPrior, 3, 3>(
              new fused::VectorPrior{Eigen::Vector3d::Zero(), fused.axisAlignmentSigma_rad}),
          nullptr, states.accAxes_rad[s].data());
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<fused::VectorPrior, 3, 3>(
              new fused::VectorPrior{Eigen::Vector3d::Zero(), fused.mountRotationPriorSigma_rad}),
          nullptr, states.mount_rad[s].data());
      if (fused.leverArmPriorSigma_m > 0.0) {
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<fused::VectorPrior, 3, 3>(
                new fused::VectorPrior{Eigen::Vector3d::Zero(), fused.leverArmPriorSigma_m}),
            nullptr, states.leverArm_m[s].data());
      }
    }
  }
  if (!impactLossUsed) delete impactLoss;

  for (std::size_t k = 1; k < count; ++k) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<fused::KinematicResidual, 6, 3, 3, 3, 3, 3, 3>(
            new fused::KinematicResidual{dt_s, tieVelocity_m_s, tiePosition_m}),
        nullptr, states.position_m[k - 1].data(), states.velocity_m_s[k - 1].data(),
        states.acceleration_m_s2[k - 1].data(), states.position_m[k].data(),
        states.velocity_m_s[k].data(), states.acceleration_m_s2[k].data());
    const bool still = (inRange(k - 1, phases.staticBefore) && inRange(k, phases.staticBefore)) ||
                       (inRange(k - 1, phases.staticAfter) && inRange(k, phases.staticAfter));
    if (still) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<fused::StillResidual, 6, 4, 4, 3>(
                                   new fused::StillResidual{dt_s, fused.staticRateSigma_rad_s,
                                                            fused.staticVelocitySigma_m_s}),
                               nullptr, states.orientation[k - 1].data(),
                               states.orientation[k].data(), states.velocity_m_s[k].data());
    }
  }

  const BandConstraint& height = settings.swing.height_m;
  if (height.enabled) {
    const std::optional<std::size_t> sensor = input.model.findSensor(settings.swing.sensor);
    if (!sensor) {
      throw std::invalid_argument("fused: the swing sensor '" + settings.swing.sensor +
                                  "' is not a model sensor");
    }
    const std::size_t reference = phases.staticBefore.end - 1;
    for (std::size_t k = phases.swing.begin; k < phases.swing.end && k < count; ++k) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<fused::HeightBandResidual, 1, 4, 3, 4, 3, 3>(
              new fused::HeightBandResidual{mounts.leverArm_m[*sensor], height.lower, height.upper,
                                            fused.heightBandSigma_m}),
          nullptr, states.orientation[k].data(), states.position_m[k].data(),
          states.orientation[reference].data(), states.position_m[reference].data(),
          states.leverArm_m[*sensor].data());
    }
  }

  // The gauge: the start's heading and position at the first sample of the first static
  // window, where the other pipelines put their navigation frame.
  const std::size_t gauge = phases.staticBefore.begin;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<fused::HeadingPrior, 1, 4>(
          new fused::HeadingPrior{quaternionOf(states.orientation[gauge]), kHeadingGaugeSigma_rad}),
      nullptr, states.orientation[gauge].data());
  problem.SetParameterBlockConstant(states.position_m[gauge].data());
}

/// The reference sensor's body rate at every sample (reference frame, rad/s): the mean of the
/// rates over the intervals on either side (one side at the ends).
std::vector<Eigen::Vector3d> sampleRates(const States& states, double dt_s) {
  const std::size_t count = states.orientation.size();
  std::vector<Eigen::Vector3d> intervals;  // interval k - 1 -> k at index k - 1
  for (std::size_t k = 1; k < count; ++k) {
    intervals.push_back(
        fused::bodyRate(states.orientation[k - 1].data(), states.orientation[k].data(), dt_s));
  }
  std::vector<Eigen::Vector3d> rates(count, Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < count && !intervals.empty(); ++k) {
    if (k == 0) {
      rates[k] = intervals.front();
    } else if (k + 1 == count) {
      rates[k] = intervals.back();
    } else {
      rates[k] = 0.5 * (intervals[k - 1] + intervals[k]);
    }
  }
  return rates;
}

/// Every sensor's estimate from the states: the rigid body carries the others along, each
/// to where the model puts that sensor (its mount and lever arm, not the corrected ones): the
/// frames a marker reference and the stroke metrics build from the same model. Sensor s's own
/// frame is this turned by its correction (runFusedSmoother's doc).
std::vector<SensorEstimate> estimatesFrom(const EstimationInput& input, const ModelMounts& mounts,
                                          const States& states) {
  const std::size_t count = states.orientation.size();
  const auto rows = static_cast<Eigen::Index>(count);
  const std::vector<Eigen::Vector3d> rates = sampleRates(states, 1.0 / input.imus[0].rate_hz);
  std::vector<SensorEstimate> estimates;
  for (std::size_t s = 0; s < input.imus.size(); ++s) {
    const Eigen::Quaterniond& mount = mounts.rotation[s];
    const Eigen::Vector3d& lever_m = mounts.leverArm_m[s];
    SensorEstimate estimate;
    estimate.sensor = input.model.sensors[s].name;
    estimate.beta_rad_s = 0.0;
    estimate.gyroBias_rad_s = states.gyroBias_rad_s[s];
    estimate.accBias_m_s2 = states.accBias_m_s2[s];
    Trajectory& trajectory = estimate.trajectory;
    trajectory.time_s = input.imus[s].time_s;
    trajectory.position_m.resize(rows, 3);
    trajectory.velocity_m_s.resize(rows, 3);
    for (std::size_t k = 0; k < count; ++k) {
      const Eigen::Quaterniond q = quaternionOf(states.orientation[k]);
      const auto row = static_cast<Eigen::Index>(k);
      trajectory.orientation.push_back((q * mount).normalized());
      trajectory.position_m.row(row) = (states.position_m[k] + q * lever_m).transpose();
      trajectory.velocity_m_s.row(row) =
          (states.velocity_m_s[k] + q * rates[k].cross(lever_m)).transpose();
    }
    estimates.push_back(std::move(estimate));
  }
  return estimates;
}

bool allFinite(const States& states) {
  const auto finite = [](const std::vector<Eigen::Vector3d>& vectors) {
    return std::all_of(vectors.begin(), vectors.end(),
                       [](const Eigen::Vector3d& v) { return v.allFinite(); });
  };
  const bool orientationsFinite = std::all_of(
      states.orientation.begin(), states.orientation.end(), [](const std::array<double, 4>& q) {
        return std::all_of(q.begin(), q.end(), [](double c) { return std::isfinite(c); });
      });
  return orientationsFinite && finite(states.position_m) && finite(states.velocity_m_s) &&
         finite(states.acceleration_m_s2) && finite(states.gyroBias_rad_s) &&
         finite(states.accBias_m_s2) && finite(states.mount_rad) && finite(states.leverArm_m) &&
         finite(states.gyroAxes_rad) && finite(states.accAxes_rad);
}

void requireFinite(const EstimationInput& input) {
  for (std::size_t s = 0; s < input.imus.size(); ++s) {
    if (!input.imus[s].gyro_rad_s.allFinite() || !input.imus[s].acc_m_s2.allFinite()) {
      throw std::invalid_argument("fused: the '" + input.model.sensors[s].name +
                                  "' recording holds a non-finite value");
    }
  }
}

}  // namespace

PipelineResult runFusedSmoother(const EstimationInput& input, const PipelineSettings& settings,
                                const PipelineResult& proposed, const RunControl& control) {
  if (proposed.status == PipelineStatus::Cancelled || proposed.status == PipelineStatus::Failed) {
    PipelineResult stopped = proposed;
    stopped.message = "the proposed start stopped: " + proposed.message;
    return stopped;
  }
  requireFinite(input);

  const ModelMounts mounts = modelMounts(input.model);
  States states = startFrom(input, proposed);
  ceres::Problem problem;
  buildProblem(input, settings, mounts, states, problem);

  ProgressCallback progress(control, settings.fused.maxIterations);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = settings.fused.maxIterations;
  options.function_tolerance = settings.fused.functionTolerance;
  options.num_threads = 1;  // batch runs put one trial on each core
  options.logging_type = ceres::SILENT;
  options.callbacks.push_back(&progress);
  // The start (the proposed result) is close: a wide first trust region lets the first steps
  // be nearly Gauss-Newton. On simulated trials 8 iterations instead of Ceres' default's 20,
  // to the same cost.
  options.initial_trust_region_radius = kInitialTrustRegionRadius;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  PipelineResult result;
  result.evaluations = static_cast<int>(summary.iterations.size());
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS: result.status = PipelineStatus::Ok; break;
    case ceres::NO_CONVERGENCE: result.status = PipelineStatus::MaxEvaluations; break;
    case ceres::USER_FAILURE:
      result.status =
          control.cancelRequested() ? PipelineStatus::Cancelled : PipelineStatus::Failed;
      break;
    case ceres::FAILURE: result.status = PipelineStatus::Failed; break;
  }
  if (!allFinite(states) ||
      (result.status == PipelineStatus::Failed && !(summary.final_cost < summary.initial_cost))) {
    PipelineResult kept = proposed;
    kept.status = PipelineStatus::Failed;
    kept.message = "the smoother failed (" + summary.message + "); the proposed start kept";
    kept.evaluations = result.evaluations;
    return kept;
  }
  result.message = (result.status == PipelineStatus::Cancelled ? "cancelled: " : "") +
                   summary.message + " (cost " + std::to_string(summary.initial_cost) + " -> " +
                   std::to_string(summary.final_cost) + ")";
  result.sensors = estimatesFrom(input, mounts, states);
  double angleSquared_deg2 = 0.0;
  for (std::size_t s = 1; s < input.imus.size(); ++s) {
    MountCorrection correction;
    correction.sensor = input.model.sensors[s].name;
    correction.rotation_deg = kRadToDeg * states.mount_rad[s];
    correction.leverArm_m = states.leverArm_m[s];
    angleSquared_deg2 += correction.rotation_deg.squaredNorm();
    result.mountCorrections.push_back(std::move(correction));
  }
  // J of pipeline.h on a rigid body: every sample's relative orientation is the corrected
  // mount, so J is the mean squared angle between it and the model's.
  result.objective_deg2 = angleSquared_deg2 / static_cast<double>(input.imus.size() - 1);
  return result;
}

std::vector<MountCorrection> pooledMountCorrections(
    const std::vector<std::vector<MountCorrection>>& trials) {
  std::vector<std::string> sensors;
  for (const std::vector<MountCorrection>& trial : trials) {
    for (const MountCorrection& correction : trial) {
      if (std::find(sensors.begin(), sensors.end(), correction.sensor) == sensors.end()) {
        sensors.push_back(correction.sensor);
      }
    }
  }
  std::vector<MountCorrection> pooled;
  for (const std::string& sensor : sensors) {
    std::array<std::vector<double>, 6> components;  // rotation x, y, z, lever arm x, y, z
    for (const std::vector<MountCorrection>& trial : trials) {
      for (const MountCorrection& correction : trial) {
        if (correction.sensor != sensor) continue;
        for (std::size_t i = 0; i < 3; ++i) {
          const auto axis = static_cast<Eigen::Index>(i);
          components[i].push_back(correction.rotation_deg[axis]);
          components[3 + i].push_back(correction.leverArm_m[axis]);
        }
      }
    }
    MountCorrection correction;
    correction.sensor = sensor;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto axis = static_cast<Eigen::Index>(i);
      correction.rotation_deg[axis] = median(components[i]);
      correction.leverArm_m[axis] = median(components[3 + i]);
    }
    pooled.push_back(std::move(correction));
  }
  return pooled;
}

model::PutterModel applyMountCorrections(const model::PutterModel& model,
                                         const std::vector<MountCorrection>& corrections) {
  model::PutterModel corrected = model;
  const model::PutterFrames frames = model::forwardKinematics(model, model::zeroPose(model));
  for (const MountCorrection& correction : corrections) {
    const std::optional<std::size_t> index = model.findSensor(correction.sensor);
    if (!index) {
      throw std::invalid_argument("mount correction: the model has no sensor '" +
                                  correction.sensor + "'");
    }
    model::Sensor& sensor = corrected.sensors[*index];
    const Eigen::Vector3d rotation_rad = correction.rotation_deg / kRadToDeg;
    sensor.rotationSensorToLink =
        sensor.rotationSensorToLink * quaternionFromRotationVector(rotation_rad).toRotationMatrix();
    const Eigen::Matrix3d linkToWorld = frames.links.at(sensor.link).linear();
    const Eigen::Matrix3d referenceToWorld = frames.sensors.at(0).linear();
    sensor.position_m += linkToWorld.transpose() * referenceToWorld * correction.leverArm_m;
  }
  return corrected;
}

}  // namespace puttkin::estimation
