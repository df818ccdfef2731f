#pragma once
// The estimation pipelines (docs/PIPELINES.md): from the IMU recordings of one trial and the
// putter model, each sensor's orientation, velocity and position in one navigation frame, and
// the parameters that produced them. Each is an entry of pipelineRegistry(), naming the
// pipelines whose results it starts from, so that a run computes every one once.
//
//  - "standard": a fixed beta for every IMU, gyro bias = mean gyro over the static window
//    before the swing, no accelerometer bias, no optimisation.
//  - "partial": beta and gyro bias per IMU (4 each) minimising the relative-orientation
//    objective, bounds only.
//  - "proposed": from partial's result, beta, gyro and accelerometer bias per IMU (7 each, 14
//    for two IMUs), the same objective, bounds and the thesis' constraints
//    (pipeline_settings.h), by SQP.
//  - "fused": not a filter but a batch smoother of the whole trial over all IMUs on one rigid
//    putter, with the biases and the mount of every sensor relative to the first, by Ceres
//    from proposed's result (fused_smoother.h).
//
// Objective: J = mean over samples of angle(R_1 R_1k, R_k)^2 for every IMU k > 1, with R_1k
// the model's rotation of sensor k into sensor 1 (the first model sensor), reported in deg^2.
// Every IMU's heading is tied to the first's at the end of the first static window
// (strapdown.h), and every sensor's position starts at the first sensor's position plus the
// model's lever arm, so that all sensors share one navigation frame.
//
// A pipeline never throws its work away: a solve that does not converge, cannot meet its
// constraints or is cancelled returns its best point with a status and a reason. Exceptions
// are for input that cannot be processed at all (std::invalid_argument: wrong sensor count,
// misaligned recordings, invalid settings).
//
// Estimators never see the answer: nothing here reads markers or simulator truth.

#include <Eigen/Core>

#include <cstddef>
#include <functional>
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
/// input. Throws std::invalid_argument as checkSensorCount() or segmentPhases(); PhaseError
/// when there is no stroke.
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
  /// Objective + gradient evaluations (proposed: the orientation fit's included; fused: its
  /// own iterations).
  int evaluations = 0;
  /// From the checked input to this result, its upstream pipelines' time included, s.
  double runtime_s = 0.0;
  /// Fused only (empty for the others): every sensor after the first, model order.
  std::vector<MountCorrection> mountCorrections;
};

/// The results a pipeline starts from, parallel to its PipelineDefinition::upstream: each
/// points at that upstream pipeline's finished result.
using UpstreamResults = std::vector<const PipelineResult*>;

/// One entry of the pipeline registry.
struct PipelineDefinition {
  std::string name;  ///< as in summary.json and on the command line, e.g. "proposed"
  /// The pipelines whose results this one starts from; they run first, each once per run.
  std::vector<std::string> upstream;
  /// Its own share of a run's work (its upstream not included), in milliseconds on a 6 s
  /// trial (docs/PIPELINES.md, "Speed"): only the progress fractions depend on it. > 0.
  double expectedCost_ms = 1.0;
  /// Computes the pipeline from checked input and settings and its upstream results.
  /// Progress goes to `control` as fractions of this pipeline's own work. The registry's
  /// runner sets `pipeline` and `runtime_s` of the returned result.
  std::function<PipelineResult(const EstimationInput& input, const PipelineSettings& settings,
                               const UpstreamResults& upstream, const RunControl& control)>
      run;
};

/// The pipelines this build offers, in the order they are usually run (every entry after its
/// upstream ones): "standard", "partial", "proposed" (from partial), "fused" (from proposed).
const std::vector<PipelineDefinition>& pipelineRegistry();

/// The names of pipelineRegistry(), in its order.
const std::vector<std::string>& pipelineNames();

/// The entry named `name` in `registry`. Throws std::invalid_argument for an unknown name,
/// listing the registry's names.
const PipelineDefinition& findPipeline(
    const std::string& name, const std::vector<PipelineDefinition>& registry = pipelineRegistry());

/// Throws std::invalid_argument unless there are as many IMU recordings as the model has
/// sensors, and at least two (the pipelines tie every sensor to the first).
void checkSensorCount(const model::PutterModel& model, std::size_t imuCount);

/// Runs the pipelines `names` on `input`, and the pipelines they start from, in dependency
/// order (upstream first, otherwise in the order of `names`), each once, and hands each its
/// upstream results. Returns the results of `names` only, in that order; a name given twice
/// gets two copies of one result. Every result's runtime_s is the time from the input to it,
/// its upstream pipelines' time included, and its `evaluations` as that pipeline documents.
///
/// Progress goes to control.progress on this thread: one report as each pipeline starts
/// (fraction at its start) and ends, and its optimiser's reports in between, the fraction
/// over the whole run (each pipeline weighted by its expectedCost_ms), from 0 to 1, never
/// decreasing. A cancel request stops the running pipeline within one evaluation
/// (milliseconds; fused: within one Ceres iteration, tens of milliseconds) with status
/// Cancelled, and no further pipeline of `names` starts: the result then holds the first
/// results of `names` only. Throws std::invalid_argument for an unknown name (before any
/// work), invalid settings (findProblem) or input (counts, alignment, phases), when `names`
/// is not empty.
std::vector<PipelineResult> runPipelines(
    const std::vector<std::string>& names, const EstimationInput& input,
    const PipelineSettings& settings, const RunControl& control = {},
    const std::vector<PipelineDefinition>& registry = pipelineRegistry());

/// Runs pipeline `name` on `input`, after the pipelines it starts from, as runPipelines():
/// progress, cancel and exceptions as there, except that a cancel request made before the
/// call still returns a result (status Cancelled, or Ok for a pipeline that does not poll).
PipelineResult runPipeline(const std::string& name, const EstimationInput& input,
                           const PipelineSettings& settings, const RunControl& control = {});

}  // namespace puttkin::estimation
