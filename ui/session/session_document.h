#pragma once
// The open session as the workstation holds it: the session file's content, the putter
// model in use (calibrated from the session's static capture), the analysis settings, and
// per trial its last results and whether they are stale (computed with other settings or
// another model than the current ones). Data only: no widgets; every change emits a signal.
// The edits a user undoes come as QUndoCommands (the ...Edit functions) for the window's undo
// stack. GUI thread only.

#include <QObject>
#include <QString>
#include <QStringList>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/analysis/trial_analysis.h"
#include "core/model/putter_model.h"
#include "core/session/session_analysis.h"
#include "core/session/session_file.h"
#include "core/session/settings_file.h"

class QUndoCommand;

namespace puttkin::ui {

struct TrialState {
  std::shared_ptr<const analysis::TrialAnalysis> analysis;  ///< null until run
  bool stale = true;  ///< no result, or one computed with other settings or model
  QString error;      ///< why the last run of this trial failed; empty after a success
  /// Changes whenever the trial's inputs (its files, phases, the settings, the model) may have
  /// changed: a run captures it at its start (SessionDocument::inputsGeneration).
  std::uint64_t inputsGeneration = 0;
};

/// What an undoable session edit restores: the session file's content and the trials' state.
struct SessionSnapshot {
  io::Session session;
  std::vector<TrialState> trials;
};

/// Where an imported recording goes.
struct ImportPlacement {
  int trial = -1;        ///< index into the session's trials; -1 for a new trial
  QString newTrialName;  ///< when trial == -1
  std::string sensor;    ///< IMU files: the model sensor
};

class SessionDocument : public QObject {
  Q_OBJECT
 public:
  explicit SessionDocument(QObject* parent = nullptr);

  /// Reads `path` (the session, its model calibrated from its static capture when it has
  /// one, its settings file when it names one) and replaces the document with it. Throws
  /// (io::ReadError naming file and line, model::CalibrationError, std::invalid_argument)
  /// and leaves the document unchanged when anything fails.
  void open(const QString& path);
  /// An empty session with the bundled putter model (`modelFile`).
  void reset(const QString& modelFile);
  /// Writes the session atomically to `path` (and the settings beside it as
  /// "<name>.settings.json" when they differ from the defaults or the session already names
  /// a settings file). Throws io::WriteError; the document stays modified then.
  void saveAs(const QString& path);

  const io::Session& session() const { return session_; }
  QString filePath() const { return filePath_; }
  QString displayName() const;
  bool isModified() const { return modified_; }
  const model::PutterModel& model() const { return model_; }
  /// Notes from preparing the model (the calibration residual, dropped markers).
  const QStringList& modelNotes() const { return modelNotes_; }
  const analysis::AnalysisSettings& settings() const { return settings_; }
  const std::vector<TrialState>& trials() const { return trials_; }
  std::size_t trialCount() const { return trials_.size(); }

  /// Trial `trial`'s fused result (its last pipeline with mount corrections) when its results
  /// are not stale, so that the corrections are relative to the current model (a stale one's
  /// are relative to another: applying them would turn the mounts twice). Null otherwise.
  const estimation::PipelineResult* freshFusedResult(int trial) const;
  /// analysis::sessionMountCorrection over the trials whose results are not stale.
  analysis::SessionMountCorrection sessionMountCorrection() const;
  /// Throws std::invalid_argument (with the reason) when `phases`, set by hand on trial
  /// `trial`, would put its boundaries out of order with those its next run detects (with
  /// the current settings, on the IMUs of its last results). Nothing to check without results.
  void checkTrialPhases(std::size_t trial, const estimation::PhaseOverride& phases) const;

  void setSettings(const analysis::AnalysisSettings& settings);  ///< every trial becomes stale
  void setModel(const model::PutterModel& model);                ///< every trial becomes stale
  /// What setTrialResult compares: trial `trial`'s inputs generation now (0 out of range).
  std::uint64_t inputsGeneration(std::size_t trial) const;
  /// The result of a run that started when the trial's inputs generation was
  /// `inputsGeneration`: fresh when they are unchanged since, else stale (the settings or the
  /// model were edited, or an edit undone, while the run went).
  void setTrialResult(std::size_t trial, std::shared_ptr<const analysis::TrialAnalysis> result,
                      std::uint64_t inputsGeneration);
  void setTrialError(std::size_t trial, const QString& error);
  /// The trial's phase boundaries set by hand (the session file's "phases"); its results
  /// become stale.
  void setTrialPhases(std::size_t trial, const estimation::PhaseOverride& phases);

  // Undoable edits. Each returns a command for an undo stack: pushing it applies the edit,
  // undo restores the session and the trials' states from before it, redo those after it.
  // `text` names the edit in the Edit menu.

  /// Trial `trial`'s phase boundaries set by hand (as setTrialPhases).
  std::unique_ptr<QUndoCommand> trialPhasesEdit(std::size_t trial,
                                                const estimation::PhaseOverride& phases,
                                                const QString& text);
  /// Recording `file` into the trial `placement` names (or a new one at the end): as the IMU
  /// file of `placement.sensor` when `imu`, else as the trial's marker file. That trial's
  /// results become stale.
  std::unique_ptr<QUndoCommand> recordingEdit(const std::filesystem::path& file, bool imu,
                                              const ImportPlacement& placement,
                                              const QString& text);
  /// `file` as the session's static capture (the model is calibrated from it apart).
  std::unique_ptr<QUndoCommand> staticCaptureEdit(const std::filesystem::path& file,
                                                  const QString& text);
  /// `file` as the session's putter model file (the model itself changes through setModel).
  std::unique_ptr<QUndoCommand> modelFileEdit(const std::filesystem::path& file,
                                              const QString& text);

  SessionSnapshot snapshot() const;
  /// Replaces session and trial states (an undoable edit or its undo). Marks modified.
  void restore(const SessionSnapshot& snapshot);
  void setModified(bool modified);

 signals:
  void sessionReplaced();        ///< a new session was opened or created
  void structureChanged();       ///< trials or files changed
  void trialChanged(int trial);  ///< one trial's results or status changed
  void settingsChanged();
  void modelChanged();
  void modifiedChanged(bool modified);

 private:
  void markAllStale();
  /// Every trial's inputs generation to a new value: results of runs going now come stale.
  void renewAllGenerations();
  /// A command whose first redo runs `edit`; undo and later redos restore the states from
  /// before and after it.
  std::unique_ptr<QUndoCommand> editCommand(const QString& text, std::function<void()> edit);
  /// An edit that applies `change` to the current state (a restore).
  std::unique_ptr<QUndoCommand> snapshotEdit(const QString& text,
                                             std::function<void(SessionSnapshot&)> change);

  io::Session session_;
  QString filePath_;
  model::PutterModel model_;
  QStringList modelNotes_;
  analysis::AnalysisSettings settings_;
  std::vector<TrialState> trials_;
  bool modified_ = false;
  std::uint64_t lastGeneration_ = 0;  ///< the last inputs generation handed out
};

}  // namespace puttkin::ui
