#pragma once
// One trial of a session file, read and analysed: what `puttkin-cli batch` and the
// workstation's worker both run for every trial, so that they read a trial alike.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/trial_analysis.h"
#include "core/io/imu_readers.h"
#include "core/session/session_file.h"

namespace puttkin::analysis {

/// The session's static capture made absolute, or nothing when the session has none.
std::optional<std::filesystem::path> staticCaptureOf(const io::Session& session);
/// The session's settings file made absolute, or nothing when it has none (the defaults).
std::optional<std::filesystem::path> settingsFileOf(const io::Session& session);

/// Reads trial `trialIndex` of `session` (its IMU files for every model sensor, its marker
/// file when it has one; paths resolved against session.folder) and runs analyzeTrial().
/// Throws std::out_of_range for a bad index, and whatever readTrialRecordings() and
/// analyzeTrial() throw (io::ReadError naming the file, std::invalid_argument,
/// estimation::PhaseError).
TrialAnalysis analyzeSessionTrial(const io::Session& session, std::size_t trialIndex,
                                  const model::PutterModel& model, const AnalysisSettings& settings,
                                  const std::vector<std::string>& pipelines,
                                  const io::ImuReadOptions& readOptions = {},
                                  const RunControl& control = {});

/// A session's mount correction: estimation::pooledMountCorrections() over the trials whose
/// fused pipeline converged (status ok; a trial that ran out of iterations, failed or was
/// cancelled is left out).
struct SessionMountCorrection {
  std::vector<estimation::MountCorrection> corrections;  ///< one per corrected sensor
  std::vector<std::string> trials;                       ///< the trials pooled
};

SessionMountCorrection sessionMountCorrection(const std::vector<const TrialAnalysis*>& trials);

}  // namespace puttkin::analysis
