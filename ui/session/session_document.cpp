#include "ui/session/session_document.h"

#include <QFileInfo>

#include <filesystem>
#include <utility>

#include "core/analysis/session_analysis.h"
#include "core/analysis/trial_files.h"
#include "core/model/putter_model_json.h"

namespace puttkin::ui {

SessionDocument::SessionDocument(QObject* parent) : QObject(parent) {}

void SessionDocument::open(const QString& path) {
  // Everything is read into locals first: a failure leaves the document as it was.
  io::Session session = io::loadSession(path.toStdString());
  const analysis::PreparedModel prepared = analysis::prepareModel(
      session.resolve(session.modelFile), analysis::staticCaptureOf(session));
  io::AnalysisSettings settings;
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
  settings_ = io::AnalysisSettings{};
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
      io::formatSettings(settings_) == io::formatSettings(io::AnalysisSettings{});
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

void SessionDocument::markAllStale() {
  for (std::size_t t = 0; t < trials_.size(); ++t) {
    if (trials_[t].stale) continue;
    trials_[t].stale = true;
    emit trialChanged(static_cast<int>(t));
  }
}

void SessionDocument::setSettings(const io::AnalysisSettings& settings) {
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
                                     std::shared_ptr<const analysis::TrialAnalysis> result) {
  if (trial >= trials_.size()) return;
  trials_[trial].analysis = std::move(result);
  trials_[trial].stale = false;
  trials_[trial].error.clear();
  emit trialChanged(static_cast<int>(trial));
}

void SessionDocument::setTrialPhases(std::size_t trial, const estimation::PhaseOverride& phases) {
  if (trial >= trials_.size()) return;
  session_.trials[trial].phases = phases;
  trials_[trial].stale = true;
  setModified(true);
  emit trialChanged(static_cast<int>(trial));
}

void SessionDocument::setTrialError(std::size_t trial, const QString& error) {
  if (trial >= trials_.size()) return;
  trials_[trial].error = error;
  emit trialChanged(static_cast<int>(trial));
}

SessionSnapshot SessionDocument::snapshot() const {
  return {session_, trials_};
}

void SessionDocument::restore(const SessionSnapshot& snapshot) {
  session_ = snapshot.session;
  trials_ = snapshot.trials;
  setModified(true);
  emit structureChanged();
}

void SessionDocument::setModified(bool modified) {
  if (modified_ == modified) return;
  modified_ = modified;
  emit modifiedChanged(modified);
}

}  // namespace puttkin::ui
