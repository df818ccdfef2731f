#pragma once
// The estimation pipelines (METHOD section 6, thesis section 5): from the IMU recordings of
// one trial and the putter model, each sensor's orientation, velocity and position in one
// navigation frame, and the parameters that produced them.
//
//  - "standard": a fixed beta for every IMU, gyro bias = mean gyro over the static window
//    before the swing, no accelerometer bias, no optimisation.
//  - "partial": beta and gyro bias per IMU (4 each) minimising the relative-orientation
//    objective, bounds only.
//  - "proposed": beta, gyro and accelerometer bias per IMU (7 each, 14 for two IMUs), the
//    same objective, bounds and the thesis' constraints (pipeline_settings.h), by SQP.
//  - "fused": not a filter but a batch smoother of the whole trial over all IMUs on one rigid
//    putter, with the biases and the mount of every sensor relative to the first, by Ceres
//    from the proposed result (fused_smoother.h).
//
// Objective (thesis section 3.3.2): J = mean over samples of angle(R_1 R_1k, R_k)^2 for every
// IMU k > 1, with R_1k the model's rotation of sensor k into sensor 1 (the first model
// sensor), reported in deg^2. Every IMU's heading is tied to the first's at the end of the
// first static window (strapdown.h), and every sensor's position starts at the first sensor's
// position plus the model's lever arm, so that all sensors share one navigation frame.
//
// A pipeline never throws its work away: a solve that does not converge, cannot meet its
// constraints or is cancelled returns its best point with a status and a reason. Exceptions
// are for input that cannot be processed at all (std::invalid_argument: wrong sensor count,
// misaligned recordings, invalid settings).
//
// Estimators never see the answer: nothing here reads markers or simulator truth.

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

#include "core/common/run_control.h"
#include "core/data/imu_recording.h"
#include "core/data/trajectory.h"
#include "core/estimation/phase_segmentation.h"
#include "core/estimation/pipeline_settings.h"
#include "core/model/putter_model.h"

namespace puttkin::estimation {

/// One trial as the pipelines see it. `imus` are in model.sensors order, sample-aligned (the
/// same clock, rate and count); `phases` come from segmentPhases() on them.
struct EstimationInput {
  model::PutterModel model;
  std::vector<ImuRecording> imus;
  PhaseSegmentation phases;
};

/// Segments the phases of `imus` (the first two model sensors: shaft, head) and returns the
/// input. Throws std::invalid_argument when the IMU count differs from the model's sensor
/// count, or as segmentPhases(); PhaseError when there is no stroke.
EstimationInput makeEstimationInput(const model::PutterModel& model, std::vector<ImuRecording> imus,
                                    const PhaseSegmentationSettings& settings = {});

enum class PipelineStatus {
  Ok,              ///< no optimisation (standard), or it converged with every constraint met
  Stalled,         ///< the solver could not improve further (round-off); best point kept
  MaxEvaluations,  ///< the evaluation budget ran out; best point kept
  Infeasible,      ///< some constraint could not be met; best point and violations kept
  Cancelled,       ///< stopped on request; best point so far kept
  Failed,          ///< the solver failed; start point (or best point) kept, reason given
};
/// "ok", "stalled", "max-evaluations", "infeasible", "cancelled", "failed" (the summary.json
/// strings).
const char* toString(PipelineStatus status);

/// How far one group of constraints (e.g. "head.staticAfter.speed_m_s") is from its band,
/// in the group's unit: the extreme values over its samples and the largest violation.
struct ConstraintReport {
  std::string name;
  double lower = 0.0;
  double upper = 0.0;
  double minimum = 0.0;
  double maximum = 0.0;
  double violation = 0.0;  ///< max(0, maximum - upper, lower - minimum)
};

/// One sensor's estimate.
struct SensorEstimate {
  std::string sensor;
  double beta_rad_s = 0.0;
  Eigen::Vector3d gyroBias_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accBias_m_s2 = Eigen::Vector3d::Zero();
  /// IMU clock (the recording's time_s), navigation frame shared by all sensors.
  Trajectory trajectory;
};

/// How far one sensor's mount on the putter is from the model's, relative to the first model
/// sensor (whose own mount no IMU data can see): what the fused smoother estimates.
struct MountCorrection {
  std::string sensor;
  /// Rotation vector d, deg, in the sensor's frame: R_sensorToLink' = R_sensorToLink Exp(d).
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();
  /// Change of the sensor's origin, m, in the first model sensor's frame.
  Eigen::Vector3d leverArm_m = Eigen::Vector3d::Zero();
};

struct PipelineResult {
  std::string pipeline;
  PipelineStatus status = PipelineStatus::Failed;
  std::string message;                        ///< for people: why it stopped
  std::vector<SensorEstimate> sensors;        ///< model order
  double objective_deg2 = 0.0;                ///< J at the returned parameters
  std::vector<ConstraintReport> constraints;  ///< enabled constraint groups (proposed only)
  double maxViolation = 0.0;  ///< largest violation as a fraction of its band's width
  int evaluations = 0;        ///< objective + gradient evaluations (fused: iterations)
  double runtime_s = 0.0;
  /// Fused only (empty for the others): every sensor after the first, model order.
  std::vector<MountCorrection> mountCorrections;
};

/// The pipelines this build offers, in the order they are usually run: "standard",
/// "partial", "proposed", "fused".
const std::vector<std::string>& pipelineNames();

/// Runs pipeline `name` on `input`. Progress goes to control.progress on this thread; a
/// cancel request stops it within one evaluation (milliseconds; fused: within one Ceres
/// iteration, tens of milliseconds). Throws std::invalid_argument
/// for an unknown name, invalid settings (findProblem) or input (counts, alignment).
PipelineResult runPipeline(const std::string& name, const EstimationInput& input,
                           const PipelineSettings& settings, const RunControl& control = {});

}  // namespace puttkin::estimation
