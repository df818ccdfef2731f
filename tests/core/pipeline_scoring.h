#pragma once
// Helpers of the pipeline tests: the bundled putter, perfect rigid simulations, and a
// pipeline's estimate scored against the simulator's truth (estimators get only the IMU
// recordings and the model; the truth is read here, by the test).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/estimation/pipeline.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"
#include "core/validation/frame_alignment.h"
#include "core/validation/metrics.h"
#include "tests/test_support.h"

namespace puttkin::test {

inline const model::PutterModel& bladePutter() {
  static const model::PutterModel model = model::loadPutterModel(bundledPutterModelFile()).model;
  return model;
}

/// Perfect sensors on a rigid putter: no sensor errors, no ring of the head, no hand tremor
/// (the tremor's velocity at the first sample is not zero, and no pipeline can know it).
inline sim::TrialSimulationSettings perfectRigidSettings(std::uint64_t seed) {
  sim::TrialSimulationSettings settings;
  settings.imuErrors = sim::ImuErrorModel::perfect();
  settings.ring.accPerHeadSpeed_m_s2_per_m_s = 0.0;
  settings.ring.gyroPerHeadSpeed_rad_s_per_m_s = 0.0;
  sim::StrokeProfile profile = sim::randomStrokeProfile(seed);
  profile.tremorHeadSpeed_m_s = 0.0;
  settings.profile = profile;
  return settings;
}

struct Scored {
  estimation::PipelineResult result;
  std::vector<validation::ValidationMetrics> metrics;  ///< per sensor, window = swing
};

/// The truth of one sensor as a trajectory on the IMU clock (lab frame).
inline Trajectory truthTrajectory(const sim::SimulatedTrial& trial, std::size_t sensor) {
  Trajectory truth;
  truth.time_s = trial.truth.time_s;
  truth.orientation = trial.truth.sensors[sensor].orientation;
  truth.position_m = trial.truth.sensors[sensor].position_m;
  truth.velocity_m_s = trial.truth.sensors[sensor].velocity_m_s;
  return truth;
}

/// The truth of every sensor where `model` puts it on the putter the trial was simulated with
/// (`truePutter`): each sensor's true frame moved onto the model's mount and lever arm on the
/// same link. What a pipeline estimates (pipeline.h: trajectories at the model's frames).
inline std::vector<Trajectory> truthAtModelFrames(const sim::SimulatedTrial& trial,
                                                  const model::PutterModel& truePutter,
                                                  const model::PutterModel& model) {
  std::vector<Trajectory> truths;
  for (std::size_t s = 0; s < trial.imus.size(); ++s) {
    Trajectory truth = truthTrajectory(trial, s);
    const model::Sensor& real = truePutter.sensors[s];
    const model::Sensor& nominal = model.sensors[s];
    const Eigen::Vector3d shiftInLink_m = nominal.position_m - real.position_m;
    Eigen::MatrixX3d shift_m(truth.position_m.rows(), 3);
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const Eigen::Matrix3d linkToLab =
          truth.orientation[k].toRotationMatrix() * real.rotationSensorToLink.transpose();
      shift_m.row(static_cast<Eigen::Index>(k)) = (linkToLab * shiftInLink_m).transpose();
      truth.orientation[k] = Eigen::Quaterniond(linkToLab * nominal.rotationSensorToLink);
    }
    truth.position_m += shift_m;
    // The shift's velocity by central differences (one-sided at the ends).
    const Eigen::Index last = shift_m.rows() - 1;
    for (Eigen::Index k = 0; k <= last; ++k) {
      const Eigen::Index before = std::max<Eigen::Index>(k - 1, 0);
      const Eigen::Index after = std::min(k + 1, last);
      const double dt_s = truth.time_s[static_cast<std::size_t>(after)] -
                          truth.time_s[static_cast<std::size_t>(before)];
      truth.velocity_m_s.row(k) += (shift_m.row(after) - shift_m.row(before)) / dt_s;
    }
    truths.push_back(std::move(truth));
  }
  return truths;
}

/// Runs `pipeline` with `model` and scores it against `truths` (default: the simulator's truth
/// of each sensor's own frame), aligned (yaw + translation) from the first static window only,
/// as the validation does with markers.
inline Scored runAndScore(const std::string& pipeline, const sim::SimulatedTrial& trial,
                          const estimation::PipelineSettings& settings,
                          const model::PutterModel& model = bladePutter(),
                          std::vector<Trajectory> truths = {}) {
  const estimation::EstimationInput input =
      estimation::makeEstimationInput(model, trial.imus, settings.phases);
  Scored scored;
  scored.result = estimation::runPipeline(pipeline, input, settings);
  if (truths.empty()) {
    for (std::size_t s = 0; s < trial.imus.size(); ++s) truths.push_back(truthTrajectory(trial, s));
  }
  std::vector<validation::SensorTrajectories> pairs;
  for (std::size_t s = 0; s < truths.size(); ++s) {
    pairs.push_back({scored.result.sensors[s].trajectory, truths[s]});
  }
  const validation::FrameAlignment alignment = validation::alignFrames(
      pairs, {input.phases.staticBefore.begin_s, input.phases.staticBefore.end_s});
  EXPECT_TRUE(alignment.ok());
  for (std::size_t s = 0; s < truths.size(); ++s) {
    scored.metrics.push_back(validation::validationMetrics(
        truths[s],
        validation::toLabFrame(scored.result.sensors[s].trajectory, alignment.labFromNav),
        input.phases.swing.begin, input.phases.swing.end));
  }
  return scored;
}

/// The largest per-axis error of sensor `s`'s estimated gyro and accelerometer biases against
/// the trial's mean true biases, folded into the running worsts.
inline void trackBiasErrors(const estimation::PipelineResult& result,
                            const sim::SimulatedTrial& trial, std::size_t s,
                            double& worstGyroBiasError_rad_s, double& worstAccBiasError_m_s2) {
  const sim::SensorTruth& truth = trial.truth.sensors[s];
  const Eigen::Vector3d trueGyroBias = truth.gyroBias_rad_s.colwise().mean().transpose();
  const Eigen::Vector3d trueAccBias = truth.accBias_m_s2.colwise().mean().transpose();
  worstGyroBiasError_rad_s =
      std::max(worstGyroBiasError_rad_s,
               (result.sensors[s].gyroBias_rad_s - trueGyroBias).cwiseAbs().maxCoeff());
  worstAccBiasError_m_s2 = std::max(
      worstAccBiasError_m_s2, (result.sensors[s].accBias_m_s2 - trueAccBias).cwiseAbs().maxCoeff());
}

}  // namespace puttkin::test
