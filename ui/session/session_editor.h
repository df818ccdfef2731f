#pragma once
// The user's edits of the open session that need more than one widget: importing files (read
// first, so that an unreadable one changes nothing), phase boundaries set by hand (checked
// against the phases the next run detects), and the fused smoother's mount corrections turned
// into a new putter model. Each edit goes onto the undo stack as a SessionDocument command;
// what cannot be done is said through `problem`, what was done through `message`. The window
// wires widgets to it. GUI thread only.

#include <QObject>
#include <QString>

#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "core/estimation/phase_segmentation.h"
#include "core/estimation/pipeline.h"
#include "core/model/putter_model.h"

class QUndoStack;
class QWidget;

namespace puttkin::ui {

class SessionDocument;

class SessionEditor : public QObject {
  Q_OBJECT
 public:
  SessionEditor(SessionDocument* document, QUndoStack* undoStack, QObject* parent = nullptr);

  /// Reads the recording at `path`, shows it in the import dialog (over `dialogParent`,
  /// suggesting trial `suggestedTrial`) and, on accept, adds it (undoable). With `askUser`
  /// false the dialog's suggestion is taken. The trial it went into, or -1 (unreadable,
  /// declined, no name for a new trial).
  int importRecording(const QString& path, bool askUser, int suggestedTrial, QWidget* dialogParent);
  /// Sets the session's static capture (undoable) after reading it. False when unreadable.
  bool importStaticCapture(const QString& path);
  /// Reads the model file and sets it as the session's (undoable); the model, for the model
  /// panel to make current. Empty when unreadable.
  std::optional<model::PutterModel> importPutterModel(const QString& path);

  /// Moves `boundary` of trial `trial` to time_s (IMU clock, s), undoable; the trial's results
  /// become stale. False, with the reason, when the trial has no results yet or the phases
  /// would be out of order.
  bool setPhaseBoundary(int trial, estimation::PhaseBoundary boundary, double time_s);
  /// Trial `trial`'s phases back to the detected ones (undoable); nothing when none was set.
  void resetPhaseBoundaries(int trial);

  /// Makes `model` the current putter model as the undo step `text` (the model panel does);
  /// may throw std::invalid_argument for an invalid model.
  using ModelReplacer = std::function<void(const model::PutterModel& model, const QString& text)>;
  void setModelReplacer(ModelReplacer replacer) { replaceModel_ = std::move(replacer); }
  /// Replaces the model by the current one with trial `trial`'s fused mount corrections
  /// applied (undoable; every trial becomes stale). False, with the reason, when the trial
  /// has no fused result or a stale one (from another model: applying it would turn the
  /// mounts twice).
  bool applyFusedMountCorrection(int trial);
  /// The same with the session's correction (SessionDocument::sessionMountCorrection).
  bool applySessionMountCorrection();

 signals:
  void message(const QString& text);
  void problem(const QString& title, const QString& text);
  /// setPhaseBoundary refused trial `trial`'s new phases as out of order (after `problem`):
  /// whatever shows them goes back to the session's.
  void phasesRefused(int trial);

 private:
  /// `corrections` applied through the replacer, `origin` naming where they come from.
  bool applyMountCorrections(const std::vector<estimation::MountCorrection>& corrections,
                             const QString& origin);

  SessionDocument* document_;
  QUndoStack* undoStack_;
  ModelReplacer replaceModel_;
};

}  // namespace puttkin::ui
