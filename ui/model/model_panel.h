#pragma once
// The putter-model panel: the DH rows of the current model, edited through the undo stack,
// and the calibration of the model's free values from a static marker capture. The fit runs
// on a worker thread; its result is shown (parameters, marker residuals, notes) for the user
// to accept, as one undo command, or to revert. Displays mm and degrees; the model stays SI.
// GUI thread only.

#include <QFutureWatcher>
#include <QPointer>
#include <QString>
#include <QWidget>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/common/run_control.h"
#include "core/model/putter_model.h"
#include "ui/model/calibration_worker.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTableWidgetItem;
class QUndoStack;

namespace puttkin::ui {

class ModelPanel : public QWidget {
  Q_OBJECT
 public:
  /// `undoStack` (not owned) receives one command per edit and per accepted calibration; it
  /// may hold other panels' commands too. The commands outlive the panel safely (they do
  /// nothing once it is gone). With a null stack edits apply without undo.
  explicit ModelPanel(QUndoStack* undoStack, QWidget* parent = nullptr);
  /// Cancels a running calibration and waits for its worker (one solver iteration, or the
  /// rest of the capture file being read).
  ~ModelPanel() override;

  /// Shows `model` (e.g. one just loaded), with no undo entry; the caller decides whether to
  /// clear the undo stack, whose commands would bring back models edited before. Discards a
  /// calibration result on show and cancels one that is running. Emits modelChanged. Throws
  /// std::invalid_argument with model::findProblem()'s text when `model` is not valid; the
  /// panel then keeps its model.
  void setModel(const model::PutterModel& model);
  /// Replaces the model by `model` as one undoable edit named `what` (e.g. the fused
  /// smoother's mount correction applied). Throws std::invalid_argument with
  /// model::findProblem()'s text when `model` is not valid; the panel then keeps its model.
  void replaceModel(const model::PutterModel& model, const QString& what);
  /// The current model, always valid once setModel() has been called (empty before).
  const model::PutterModel& model() const { return model_; }

  /// The static capture calibrate() reads (any marker format the readers detect). Not read
  /// until then.
  void setStaticCapture(const QString& path);
  QString staticCapture() const { return capturePath_; }

  /// Starts the calibration of the current model from the static capture on a worker thread,
  /// as the button does; asks for the capture with a file dialog when none is set (and does
  /// nothing when that is cancelled) and says so in message() when there is no model. Does
  /// nothing while a calibration runs. A result on show is discarded first. A run that starts
  /// ends with calibrationFinished(), in a later turn of the event loop.
  void calibrate();
  /// True from calibrate() until calibrationFinished() is emitted.
  bool isCalibrating() const { return job_ != nullptr; }
  /// Asks the running calibration to stop after its current iteration; it then ends with
  /// calibrationFinished(false) and the model unchanged. Does nothing when none runs.
  void cancelCalibration();

  /// True while a calibration result is shown and neither accepted nor reverted.
  bool hasPendingCalibration() const;
  /// Replaces the model with the calibrated one (one undo command). Only a usable result can
  /// be accepted; does nothing without one. Its tables stay on show until the model changes.
  void acceptCalibration();
  /// Discards the pending calibration result (the model was never changed by it) and emits
  /// markerResidualsChanged with an empty vector. Does nothing without one; an accepted
  /// calibration is taken back through the undo stack.
  void revertCalibration();

  /// Sets one DH value of `row` (0-based) as a cell edit does: `displayValue` in mm for d and
  /// a, degrees for theta and alpha. Pushes one undo command and returns true; returns false,
  /// with the reason in the panel's red label and in message(), when the row is out of range,
  /// a calibration runs, or the value would make the model invalid (model::findProblem()).
  /// Setting the value the row already has is accepted and pushes nothing.
  bool setRowValue(int row, model::DhParameter parameter, double displayValue);

 signals:
  /// After every change of the model: setModel, edits, undo/redo, accepted calibrations.
  void modelChanged(const model::PutterModel& model);
  /// Once per calibrate() that started a run: true only for a usable result on show. False
  /// after a read error, a refusal, a cancellation or an unusable fit.
  void calibrationFinished(bool usable);
  /// The residual of every marker (m) in model().markers order, NaN for markers the fit did
  /// not use, when a calibration result is shown; an empty vector when it is discarded.
  void markerResidualsChanged(const std::vector<double>& residual_m);
  /// A sentence for the log panel.
  void message(const QString& text);

 private:
  /// Shown calibration result, and whether it has been accepted already.
  struct ShownCalibration {
    StaticCalibrationOutcome outcome;
    bool accepted = false;
  };
  /// One worker run. The token is shared with the worker, which polls it every iteration.
  struct CalibrationJob {
    std::shared_ptr<CancelToken> cancel;
    std::uint64_t modelRevision = 0;  ///< of the model it started from
  };

  void buildLayout();
  /// The one way the model changes: stores it, refreshes the table and emits modelChanged.
  /// Used by the undo commands (redo and undo) and setModel.
  void applyModel(const model::PutterModel& model);
  void pushModelCommand(const QString& text, const model::PutterModel& after);
  void refreshRowTable();
  void refreshCalibrationControls();
  void onRowCellChanged(QTableWidgetItem* item);
  void refuseEdit(const QString& reason);
  void clearEditError();

  void onCalibrationProgress(int iteration);
  void onCalibrationFinished();
  void showCalibration(StaticCalibrationOutcome outcome);
  void clearShownCalibration();
  void fillParameterTable(const model::CalibrationResult& result);
  void fillMarkerTable(const StaticCalibrationOutcome& outcome);
  bool chooseStaticCapture();

  QPointer<QUndoStack> undoStack_;
  model::PutterModel model_;
  /// Counts the model's changes, so that a result computed from an older model is not shown.
  std::uint64_t modelRevision_ = 0;
  QString capturePath_;

  std::unique_ptr<CalibrationJob> job_;
  QFutureWatcher<std::shared_ptr<const StaticCalibrationOutcome>> watcher_;
  std::optional<ShownCalibration> shown_;
  /// Set while the accept command is being pushed: that model change keeps the result shown.
  bool acceptingCalibration_ = false;

  QLabel* modelNameLabel_ = nullptr;
  QTableWidget* rowTable_ = nullptr;
  QLabel* editErrorLabel_ = nullptr;
  QLabel* captureLabel_ = nullptr;
  QPushButton* chooseCaptureButton_ = nullptr;
  QPushButton* calibrateButton_ = nullptr;
  QProgressBar* busyBar_ = nullptr;
  QLabel* calibrationStatusLabel_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QWidget* resultBox_ = nullptr;
  QLabel* resultSummaryLabel_ = nullptr;
  QTableWidget* parameterTable_ = nullptr;
  QTableWidget* markerTable_ = nullptr;
  QLabel* notesLabel_ = nullptr;
  QPushButton* acceptButton_ = nullptr;
  QPushButton* revertButton_ = nullptr;
};

}  // namespace puttkin::ui
