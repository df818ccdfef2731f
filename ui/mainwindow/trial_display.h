#pragma once
// What the main window shows of one trial: its plots, its 3D scene (every pipeline's paths,
// the reference's and its ghost, the putter posed along one pipeline) and the playback bar
// over them, with one time cursor shared by the three. It remembers what it drew, so that the
// same results are not drawn again (only the phase boundaries set by hand can have moved).
// GUI thread only.

#include <QObject>
#include <QString>

#include <memory>

#include "core/analysis/trial_analysis.h"
#include "core/estimation/phase_segmentation.h"
#include "core/model/putter_model.h"

namespace puttkin::ui {

class PlaybackBar;
class PutterView;
class TrialPlots;

class TrialDisplay : public QObject {
  Q_OBJECT
 public:
  TrialDisplay(TrialPlots* plots, PutterView* view, PlaybackBar* playback,
               QObject* parent = nullptr);

  /// Shows trial `trial` (-1: none) with its results `analysis` (null: not run) and the
  /// boundaries set by hand `phases`, the putter posed along `posePipeline` and the reference
  /// named after `model`'s sensors. With `deferRedraw` (a run goes) the trial on show is not
  /// redrawn but marked for redrawPending(): plots and 3D scene cost 30-50 ms and one or two
  /// renders (0.1-0.3 s on software OpenGL), which would stall the window when a result lands.
  void show(int trial, std::shared_ptr<const analysis::TrialAnalysis> analysis,
            const estimation::PhaseOverride& phases, const QString& posePipeline,
            const model::PutterModel& model, bool deferRedraw);
  /// A redraw was deferred: show the trial again once the run has ended.
  bool redrawPending() const { return redrawPending_; }
  /// The next show() draws anew, whatever was drawn (a new session, another model).
  void forgetDrawn();

 private:
  TrialPlots* plots_;
  PutterView* view_;
  PlaybackBar* playback_;
  int drawnTrial_ = -1;
  std::shared_ptr<const analysis::TrialAnalysis> drawnAnalysis_;  ///< the results drawn
  bool redrawPending_ = false;
};

}  // namespace puttkin::ui
