#include "ui/session/session_document.h"

#include <QFileInfo>
#include <QUndoCommand>

#include <filesystem>
#include <functional>
#include <utility>

#include "core/estimation/phase_segmentation.h"
#include "core/io/putter_model_json.h"
#include "core/session/session_analysis.h"
#include "core/session/trial_files.h"
#include "ui/session/snapshot_command.h"

namespace puttkin::ui {
SessionDocument::SessionDocument(QObject* parent) : QObject(parent) {}

void SessionDocument::open(const QString& path) {
  // Everything is read into locals first: a failure leaves the document as it was.
  io::Session session = io::loadSession(path.toStdString());
  const analysis::PreparedModel prepared = analysis::prepareModel(
      session.resolve(session.modelFile), analysis::staticCaptureOf(session));
  analysis::AnalysisSettings settings;
  if (const auto settingsFile = analysis::settingsFileOf(session)) {
    settings = io::loadSettings(*settingsFile);
  }
  session_ = std::move(session);
  filePath_ = QFileInfo(path).absoluteFilePath();
  model_ = prepared.model;
  modelNotes_.clear();
  for (const std::string& note : prepared.notes) modelNotes_ << QString::fromStdString(note);
  settings_ = settings;
  trials_.assign(session_.trials.size(), TrialState{});
  renewAllGenerations();
  modified_ = false;
  emit sessionReplaced();
  emit modifiedChanged(false);
}

void SessionDocument::reset(const QString& modelFile) {
  model::PutterModel model = model::loadPutterModel(modelFile.toStdString()).model;
  session_ = io::Session{};
  session_.name = tr("New session").toStdString();
  session_.modelFile = std::filesystem::absolute(modelFile.toStdString());
  filePath_.clear();
  model_ = std::move(model);
  modelNotes_.clear();
  settings_ = analysis::AnalysisSettings{};
  trials_.clear();
  modified_ = false;
  emit sessionReplaced();
  emit modifiedChanged(false);
}

void SessionDocument::saveAs(const QString& path) {
  const std::filesystem::path target = QFileInfo(path).absoluteFilePath().toStdString();
  io::Session session = session_;
  // Paths stay valid when the file moves: make them absolute, then relative to the new folder.
  for (std::filesystem::path* file :
       {&session.modelFile, &session.staticCaptureFile, &session.settingsFile}) {
    *file = session.resolve(*file);
  }
  for (io::SessionTrial& trial : session.trials) {
    for (auto& [sensor, file] : trial.imuFiles) file = session.resolve(file);
    trial.markerFile = session.resolve(trial.markerFile);
    trial.truthFile = session.resolve(trial.truthFile);
  }
  session.folder = target.parent_path();
  const bool defaultSettings =
      io::formatSettings(settings_) == io::formatSettings(analysis::AnalysisSettings{});
  if (!defaultSettings || !session.settingsFile.empty()) {
    if (session.settingsFile.empty()) {
      session.settingsFile = target.parent_path() / (target.stem().string() + ".settings.json");
    }
    io::saveSettings(session.settingsFile, settings_);
  }
  io::saveSession(target, session);
  session_ = std::move(session);
  filePath_ = QString::fromStdString(target.string());
  setModified(false);
  emit structureChanged();
}

QString SessionDocument::displayName() const {
  if (!filePath_.isEmpty()) return QFileInfo(filePath_).fileName();
  return tr("untitled session");
}

const estimation::PipelineResult* SessionDocument::freshFusedResult(int trial) const {
  if (trial < 0 || static_cast<std::size_t>(trial) >= trials_.size()) return nullptr;
  const TrialState& state = trials_[static_cast<std::size_t>(trial)];
  if (state.stale || !state.analysis) return nullptr;
  const estimation::PipelineResult* fused = nullptr;
  for (const estimation::PipelineResult& result : state.analysis->pipelines) {
    if (!result.mountCorrections.empty()) fused = &result;
  }
  return fused;
}

analysis::SessionMountCorrection SessionDocument::sessionMountCorrection() const {
  std::vector<const analysis::TrialAnalysis*> fresh;
  for (const TrialState& trial : trials_) {
    if (trial.analysis && !trial.stale) fresh.push_back(trial.analysis.get());
  }
  return analysis::sessionMountCorrection(fresh);
}

void SessionDocument::checkTrialPhases(std::size_t trial,
                                       const estimation::PhaseOverride& phases) const {
  if (trial >= trials_.size() || !trials_[trial].analysis) return;
  const estimation::EstimationInput& input = trials_[trial].analysis->input;
  if (input.imus.size() < 2) return;
  (void)estimation::applyPhaseOverride(
      estimation::segmentPhases(input.imus[0], input.imus[1], settings_.estimation.phases), phases,
      input.imus[0]);
}

void SessionDocument::renewAllGenerations() {
  for (TrialState& state : trials_) state.inputsGeneration = ++lastGeneration_;
}

std::uint64_t SessionDocument::inputsGeneration(std::size_t trial) const {
  return trial < trials_.size() ? trials_[trial].inputsGeneration : 0;
}

void SessionDocument::markAllStale() {
  renewAllGenerations();
  for (std::size_t t = 0; t < trials_.size(); ++t) {
    if (trials_[t].stale) continue;
    trials_[t].stale = true;
    emit trialChanged(static_cast<int>(t));
  }
}

void SessionDocument::setSettings(const analysis::AnalysisSettings& settings) {
  settings_ = settings;
  markAllStale();
  setModified(true);
  emit settingsChanged();
}

void SessionDocument::setModel(const model::PutterModel& model) {
  model_ = model;
  markAllStale();
  setModified(true);
  emit modelChanged();
}

void SessionDocument::setTrialResult(std::size_t trial,
                                     std::shared_ptr<const analysis::TrialAnalysis> result,
                                     std::uint64_t inputsGeneration) {
  if (trial >= trials_.size()) return;
  trials_[trial].analysis = std::move(result);
  trials_[trial].stale = trials_[trial].inputsGeneration != inputsGeneration;
  trials_[trial].error.clear();
  emit trialChanged(static_cast<int>(trial));
}

void SessionDocument::setTrialPhases(std::size_t trial, const estimation::PhaseOverride& phases) {
  if (trial >= trials_.size()) return;
  session_.trials[trial].phases = phases;
  trials_[trial].stale = true;
  trials_[trial].inputsGeneration = ++lastGeneration_;
  setModified(true);
  emit trialChanged(static_cast<int>(trial));
}

void SessionDocument::setTrialError(std::size_t trial, const QString& error) {
  if (trial >= trials_.size()) return;
  trials_[trial].error = error;
  emit trialChanged(static_cast<int>(trial));
}

std::unique_ptr<QUndoCommand> SessionDocument::trialPhasesEdit(
    std::size_t trial, const estimation::PhaseOverride& phases, const QString& text) {
  return editCommand(text, [this, trial, phases] { setTrialPhases(trial, phases); });
}

std::unique_ptr<QUndoCommand> SessionDocument::editCommand(const QString& text,
                                                           std::function<void()> edit) {
  return std::make_unique<SnapshotCommand<SessionSnapshot>>(
      text, [this] { return snapshot(); }, std::move(edit),
      [this](const SessionSnapshot& state) { restore(state); });
}

std::unique_ptr<QUndoCommand> SessionDocument::snapshotEdit(
    const QString& text, std::function<void(SessionSnapshot&)> change) {
  return editCommand(text, [this, change = std::move(change)] {
    SessionSnapshot after = snapshot();
    change(after);
    restore(after);
  });
}

std::unique_ptr<QUndoCommand> SessionDocument::recordingEdit(const std::filesystem::path& file,
                                                             bool imu,
                                                             const ImportPlacement& placement,
                                                             const QString& text) {
  return snapshotEdit(text, [file, imu, placement](SessionSnapshot& after) {
    auto index = static_cast<std::size_t>(placement.trial);
    if (placement.trial < 0) {
      io::SessionTrial trial;
      trial.name = placement.newTrialName.toStdString();
      after.session.trials.push_back(trial);
      after.trials.emplace_back();
      index = after.session.trials.size() - 1;
    }
    io::SessionTrial& trial = after.session.trials.at(index);
    if (imu) {
      trial.imuFiles[placement.sensor] = file;
    } else {
      trial.markerFile = file;
    }
    after.trials.at(index).stale = true;
  });
}

std::unique_ptr<QUndoCommand> SessionDocument::staticCaptureEdit(const std::filesystem::path& file,
                                                                 const QString& text) {
  return snapshotEdit(text,
                      [file](SessionSnapshot& after) { after.session.staticCaptureFile = file; });
}

std::unique_ptr<QUndoCommand> SessionDocument::modelFileEdit(const std::filesystem::path& file,
                                                             const QString& text) {
  return snapshotEdit(text, [file](SessionSnapshot& after) { after.session.modelFile = file; });
}

SessionSnapshot SessionDocument::snapshot() const {
  return {session_, trials_};
}

void SessionDocument::restore(const SessionSnapshot& snapshot) {
  session_ = snapshot.session;
  trials_ = snapshot.trials;
  renewAllGenerations();  // the restored inputs are not those a running job copied
  setModified(true);
  emit structureChanged();
}

void SessionDocument::setModified(bool modified) {
  if (modified_ == modified) return;
  modified_ = modified;
  emit modifiedChanged(modified);
}

}  // namespace puttkin::ui
