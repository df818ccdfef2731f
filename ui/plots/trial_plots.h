#pragma once
// The plots of one analysed trial, one tab each: Position, Height, Speed, Orientation error,
// Signals. Each pipeline is one series in a fixed colour (pipelineColour, ui/common/plot_style.h),
// the marker reference a black dashed one. With markers the estimates are shown as validated, in
// the lab frame (estimateInLab) next to the reference; without, in the pipelines' navigation
// frame; the axis titles say which. Bands show the constraints of the settings: the swing's
// head-height band and the static phases' stationarity bound.
//
// Every chart follows one time range (zoom in one, all follow) and one time cursor.
// Interactions are ChartView's (chart_view.h).
//
// Threads: GUI thread only. The analysis is an immutable snapshot shared with whoever made
// it; the plots keep it alive while they show it.

#include <QStringList>
#include <QVector>
#include <QWidget>
#include <QtCharts/QChartGlobal>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/analysis/trial_analysis.h"
#include "core/session/settings_file.h"

class QComboBox;
class QPointF;
class QStackedWidget;
class QTabWidget;

QT_CHARTS_BEGIN_NAMESPACE
class QXYSeries;
QT_CHARTS_END_NAMESPACE

namespace puttkin::ui {

class ChartView;

class TrialPlots : public QWidget {
  Q_OBJECT
 public:
  explicit TrialPlots(QWidget* parent = nullptr);
  ~TrialPlots() override;

  /// Shows `analysis` (the sensor selection is kept when the new trial has the same sensor);
  /// nullptr clears the plots and shows "Run a pipeline to see its trajectories". Resets the
  /// zoom to the whole trial; keeps the series the user hid by name.
  /// `phaseOverride`: the boundaries set by hand for the trial (setPhaseOverride).
  void setAnalysis(std::shared_ptr<const analysis::TrialAnalysis> analysis,
                   const estimation::PhaseOverride& phaseOverride = {});
  /// The bands follow `settings` (height band, stationarity bound); redraws the Height and
  /// Speed charts from the series already computed.
  void setSettings(const analysis::AnalysisSettings& settings);
  /// Moves the time cursor (IMU clock, s) on every chart without emitting cursorMoved; NaN
  /// hides it.
  void setCursorTime(double time_s);
  /// Writes the current tab's chart(s), stacked, as .png (twice the pixels shown) or .svg by
  /// the suffix of `path`. False for another suffix, nothing to export or a write failure.
  bool exportCurrentChart(const QString& path);

  /// Series in the charts of tab `tabName` (bands and phase shading included); 0 for a tab
  /// that does not exist or shows a note instead of a chart.
  int seriesCount(const QString& tabName) const;
  /// "Position", "Height", "Speed", "Orientation error", "Signals".
  QStringList tabNames() const;
  /// The boundaries set by hand for the trial shown (the session file's), applied over the
  /// detected phases; the phases and their handles are redrawn at once.
  void setPhaseOverride(const estimation::PhaseOverride& phaseOverride);
  /// The phases drawn: those the current phase-detection settings find on the trial with the
  /// boundaries set by hand moved (updated at once when either changes), else the last
  /// run's. Requires an analysis.
  const estimation::PhaseSegmentation& shownPhases() const;
  /// The charts whose phase boundaries can be dragged (Signals, Height, Speed; for tests).
  QVector<ChartView*> phaseHandleViews() const;

 signals:
  /// The user put the time cursor at time_s (IMU clock, s) on one of the charts.
  void cursorMoved(double time_s);
  /// The user dragged phase boundary `boundary` to time_s (IMU clock, s) on one of the
  /// charts. The plots do not apply it themselves: the owner of the session stores it and
  /// gives it back through setPhaseOverride().
  void phaseBoundaryMoved(estimation::PhaseBoundary boundary, double time_s);

 private:
  struct Curve;         // one line of a chart
  struct Area;          // a shaded region of a chart
  struct ChartContent;  // a chart's lines and shaded areas
  struct Cache;         // what the charts show, drawn or due
  /// A tab: its charts, top to bottom.
  struct Page {
    QString name;
    QWidget* widget = nullptr;
    QVector<ChartView*> views;
  };

  Page& addPage(const QString& name);
  ChartView* addChart(Page& page, bool showTimeTitle);
  const Page* findPage(const QString& name) const;
  void linkViews();
  /// Recomputes every series of the selected sensor; draws the charts of the tab shown (the
  /// others when they are shown: drawing is what costs).
  void showSensor();
  void clearCharts();
  /// The Height and Speed charts from the kept curves and the bands of settings_.
  void setBandContents();
  void setSignalContents(const ImuRecording& imu);
  /// What `view` is to show; drawn at once when its tab is the current one.
  void setContent(ChartView* view, ChartContent content);
  /// Draws the charts of `page` whose content changed since they were drawn. Const because
  /// it only brings the charts up to date with what the plots already hold.
  void drawPage(const Page& page) const;
  /// Gives `view` the series, styles and ranges of `content` with no points yet, keeping its
  /// time range and the series the user hid; the vertical range fits what `content` marks as
  /// setting it. Reuses the series when their kinds match (no legend rebuild). Returns the
  /// points each series is to get, pointing into `content`.
  static std::vector<std::pair<QtCharts::QXYSeries*, const QVector<QPointF>*>> prepareChart(
      ChartView* view, const ChartContent& content);
  void updateTitles();
  /// Re-detects the phases with the current settings and override into livePhases_ and
  /// moves the boundary handles there.
  void detectPhases();
  /// detectPhases(), then the charts that show phases or bands redrawn.
  void refreshPhases();

  std::string selectedSensor() const;
  /// Whether the estimates are shown validated, in the lab frame, with the reference.
  bool showsLabFrame() const;

  QStackedWidget* contentStack_ = nullptr;  ///< placeholder or the tabs
  QComboBox* sensorCombo_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QStackedWidget* errorStack_ = nullptr;  ///< the orientation-error chart or its note
  std::vector<Page> pages_;
  std::vector<ChartView*> allViews_;
  ChartView* positionViews_[3] = {nullptr, nullptr, nullptr};
  ChartView* heightView_ = nullptr;
  ChartView* speedView_ = nullptr;
  ChartView* errorView_ = nullptr;
  ChartView* gyroView_ = nullptr;
  ChartView* accView_ = nullptr;

  std::shared_ptr<const analysis::TrialAnalysis> analysis_;
  std::optional<estimation::PhaseSegmentation> livePhases_;
  QString phaseProblem_;  ///< why the current settings find no phases (empty when they do)
  analysis::AnalysisSettings settings_;
  estimation::PhaseOverride phaseOverride_;
  double cursorTime_s_;  ///< NaN: no cursor
  std::unique_ptr<Cache> cache_;
};

}  // namespace puttkin::ui
