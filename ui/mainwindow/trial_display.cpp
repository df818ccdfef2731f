#include "ui/mainwindow/trial_display.h"

#include <QColor>

#include <utility>

#include "core/session/analysis_writer.h"
#include "ui/common/plot_style.h"
#include "ui/plots/chart_view.h"
#include "ui/plots/trial_plots.h"
#include "ui/view3d/playback_bar.h"
#include "ui/view3d/putter_view.h"

namespace puttkin::ui {
namespace {

/// The 3D scene of `analysis`: every pipeline's paths (the putter posed along
/// `posePipeline`'s first sensor) and, when validated, the reference's with the ghost.
PlaybackScene playbackScene(const analysis::TrialAnalysis& analysis, const QString& posePipeline,
                            const model::PutterModel& model) {
  PlaybackScene scene;
  for (std::size_t p = 0; p < analysis.pipelines.size(); ++p) {
    const estimation::PipelineResult& pipeline = analysis.pipelines[p];
    for (std::size_t s = 0; s < pipeline.sensors.size(); ++s) {
      const Trajectory& trajectory = io::outputTrajectory(analysis, p, s);
      scene.paths.push_back(
          {QStringLiteral("%1 %2").arg(QString::fromStdString(pipeline.pipeline),
                                       QString::fromStdString(pipeline.sensors[s].sensor)),
           pipelineColour(QString::fromStdString(pipeline.pipeline), static_cast<int>(p))
               .lighter(s == 0 ? 100 : 130),
           trajectory});
      if (s == 0 && QString::fromStdString(pipeline.pipeline) == posePipeline)
        scene.poseFrom = trajectory;
    }
  }
  if (analysis.reference) {
    const auto& reference = analysis.reference->onImuClock;
    for (std::size_t s = 0; s < reference.size(); ++s) {
      scene.paths.push_back(
          {TrialDisplay::tr("reference %1").arg(QString::fromStdString(model.sensors.at(s).name)),
           QColor(240, 240, 240), reference[s]});  // light on the dark background
    }
    if (!reference.empty()) scene.ghostFrom = reference[0];
  }
  return scene;
}

}  // namespace

TrialDisplay::TrialDisplay(TrialPlots* plots, PutterView* view, PlaybackBar* playback,
                           QObject* parent)
    : QObject(parent), plots_(plots), view_(view), playback_(playback) {
  connect(playback_, &PlaybackBar::timeChanged, this, [this](double time_s) {
    view_->setTime(time_s);
    plots_->setCursorTime(time_s);
  });
  connect(plots_, &TrialPlots::cursorMoved, this, [this](double time_s) {
    playback_->setTime(time_s);
    view_->setTime(time_s);
  });
}

void TrialDisplay::forgetDrawn() {
  drawnTrial_ = -1;
  drawnAnalysis_.reset();
}

void TrialDisplay::show(int trial, std::shared_ptr<const analysis::TrialAnalysis> analysis,
                        const estimation::PhaseOverride& phases, const QString& posePipeline,
                        const model::PutterModel& model, bool deferRedraw) {
  if (deferRedraw && trial == drawnTrial_) {
    redrawPending_ = true;
    return;
  }
  if (trial == drawnTrial_ && analysis == drawnAnalysis_) {
    // The same results: keeps the plots' zoom and the camera where the user left them.
    if (analysis) plots_->setPhaseOverride(phases);
    return;
  }
  drawnTrial_ = trial;
  drawnAnalysis_ = analysis;
  redrawPending_ = false;
  plots_->setAnalysis(analysis, phases);
  view_->setScene(analysis ? playbackScene(*analysis, posePipeline, model) : PlaybackScene{});
  view_->resetView();
  const auto [begin_s, end_s] = view_->timeRange();
  playback_->setRange(begin_s, end_s);
  if (analysis) {
    const double address_s = analysis->input.phases.staticBefore.end_s;
    playback_->setTime(address_s);
    view_->setTime(address_s);
  }
}

}  // namespace puttkin::ui
