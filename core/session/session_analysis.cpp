#include "core/session/session_analysis.h"

#include <map>
#include <stdexcept>

#include "core/estimation/fused_smoother.h"
#include "core/session/trial_files.h"

namespace puttkin::analysis {

std::optional<std::filesystem::path> staticCaptureOf(const io::Session& session) {
  if (session.staticCaptureFile.empty()) return std::nullopt;
  return session.resolve(session.staticCaptureFile);
}

std::optional<std::filesystem::path> settingsFileOf(const io::Session& session) {
  if (session.settingsFile.empty()) return std::nullopt;
  return session.resolve(session.settingsFile);
}

TrialAnalysis analyzeSessionTrial(const io::Session& session, std::size_t trialIndex,
                                  const model::PutterModel& model, const AnalysisSettings& settings,
                                  const std::vector<std::string>& pipelines,
                                  const io::ImuReadOptions& readOptions,
                                  const RunControl& control) {
  if (trialIndex >= session.trials.size()) {
    throw std::out_of_range("session '" + session.name + "' has no trial " +
                            std::to_string(trialIndex + 1));
  }
  const io::SessionTrial& trial = session.trials[trialIndex];
  std::map<std::string, std::filesystem::path> imuFiles;
  for (const auto& [sensor, file] : trial.imuFiles) imuFiles[sensor] = session.resolve(file);
  const std::optional<std::filesystem::path> markerFile =
      trial.markerFile.empty()
          ? std::nullopt
          : std::optional<std::filesystem::path>(session.resolve(trial.markerFile));
  TrialRecordings recordings = readTrialRecordings(model, imuFiles, markerFile, readOptions);
  return analyzeTrial(trial.name, model, std::move(recordings.imus),
                      recordings.markers ? &*recordings.markers : nullptr, settings, pipelines,
                      control, trial.phases);
}

SessionMountCorrection sessionMountCorrection(const std::vector<const TrialAnalysis*>& trials) {
  SessionMountCorrection session;
  std::vector<std::vector<estimation::MountCorrection>> converged;
  for (const TrialAnalysis* trial : trials) {
    for (const estimation::PipelineResult& result : trial->pipelines) {
      if (result.mountCorrections.empty() || result.status != estimation::PipelineStatus::Ok) {
        continue;
      }
      converged.push_back(result.mountCorrections);
      session.trials.push_back(trial->trialName);
    }
  }
  session.corrections = estimation::pooledMountCorrections(converged);
  return session;
}

}  // namespace puttkin::analysis
