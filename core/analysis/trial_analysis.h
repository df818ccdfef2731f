#pragma once
// One trial end to end, as `puttkin-cli analyze` and the workstation run it: the IMU
// recordings aligned on their shared clock, the phases, every requested pipeline, and (with
// markers) the validation of each against the marker reference. Estimation runs first and
// never sees the markers; validation consumes its results.

#include <optional>
#include <string>
#include <vector>

#include "core/analysis/analysis_settings.h"
#include "core/common/run_control.h"
#include "core/data/imu_recording.h"
#include "core/data/marker_recording.h"
#include "core/estimation/pipeline.h"
#include "core/model/putter_model.h"
#include "core/validation/trial_validation.h"

namespace puttkin::analysis {

struct TrialAnalysis {
  std::string trialName;
  estimation::EstimationInput input;  ///< model (as used), aligned IMUs, phases
  std::vector<std::string> notes;     ///< for people: trimming, sync, alignment problems
  std::vector<estimation::PipelineResult> pipelines;
  /// With markers only: the reference and, parallel to `pipelines`, each one's validation.
  std::optional<validation::TrialReference> reference;
  std::vector<validation::PipelineValidation> validations;
};

/// Cuts recordings of one session (one per sensor) to the samples they share: by
/// SampleTimeFine when every recording has it (Xsens files of one Awinda recording share it:
/// docs/FILE_FORMATS.md), else they must already have the same sample count. time_s starts at 0
/// at the first shared sample. Returns notes on what was cut. Throws std::invalid_argument
/// when the recordings share no sample, their rates differ, or their clocks are not on one
/// grid.
std::vector<std::string> alignOnSharedClock(std::vector<ImuRecording>& imus,
                                            const std::vector<std::string>& names);

/// Runs `pipelines` (names from estimation::pipelineNames()) on the trial, with the pipelines
/// they start from, each once (estimation::runPipelines), then validates each requested one
/// against `markers` when given. TrialAnalysis::pipelines holds the requested ones only, in
/// the requested order. `imus` in model sensor order. The phases are those detected with
/// settings.estimation.phases, with the boundaries of `phaseOverride` moved by hand
/// (estimation::applyPhaseOverride; the clock is the aligned recordings'). Progress and cancel
/// as estimation::runPipelines(): the fraction runs from 0 to 1 over all the pipelines; after
/// a cancel request no further requested pipeline starts. Throws std::invalid_argument for
/// input that cannot be processed (sensor count, clocks, unknown pipeline, invalid settings,
/// an override out of order) and estimation::PhaseError when the recordings hold no stroke; a
/// pipeline that fails or is cancelled is a result with its status.
TrialAnalysis analyzeTrial(const std::string& trialName, const model::PutterModel& model,
                           std::vector<ImuRecording> imus, const MarkerRecording* markers,
                           const AnalysisSettings& settings,
                           const std::vector<std::string>& pipelines,
                           const RunControl& control = {},
                           const estimation::PhaseOverride& phaseOverride = {});

}  // namespace puttkin::analysis
