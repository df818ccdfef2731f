#include "ui/plots/trial_plots.h"

#include <QComboBox>
#include <QGraphicsLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSet>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <set>

#include "core/analysis/trial_series.h"
#include "core/common/units.h"
#include "ui/common/plot_style.h"
#include "ui/plots/chart_view.h"

QT_CHARTS_USE_NAMESPACE

namespace puttkin::ui {

struct TrialPlots::Curve {
  QString name;  ///< legend text; series of one name share one legend marker
  QColor colour;
  Qt::PenStyle style = Qt::SolidLine;
  QVector<QPointF> points;  ///< (time s, value), non-finite values left out
  bool setsRange = true;    ///< whether the vertical axis must show all of it
};

struct TrialPlots::Area {
  QString name;
  QColor fill;
  QColor border;  ///< Qt::transparent: no border
  QVector<QPointF> upper;
  QVector<QPointF> lower;  ///< the same times as `upper`
  bool setsRange = true;
};

struct TrialPlots::ChartContent {
  std::vector<Area> areas;  ///< drawn first, under the curves
  std::vector<Curve> curves;
};

struct TrialPlots::Cache {
  // The Height and Speed curves of the shown sensor, for redrawing their bands alone.
  std::vector<Curve> heightCurves;
  std::vector<Curve> speedCurves;
  std::map<const ChartView*, ChartContent> contents;
  std::set<const ChartView*> stale;  ///< charts not yet showing their content
};

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const QString kPositionTab = QStringLiteral("Position");
const QString kHeightTab = QStringLiteral("Height");
const QString kSpeedTab = QStringLiteral("Speed");
const QString kOrientationErrorTab = QStringLiteral("Orientation error");
const QString kSignalsTab = QStringLiteral("Signals");

const QColor kAxisColours[3] = {QColor(0xD6, 0x27, 0x28), QColor(0x2C, 0xA0, 0x2C),
                                QColor(0x1F, 0x77, 0xB4)};
// Light enough that the signals stay readable through them.
const QColor kStaticShade(0xA5, 0xD6, 0xA7, 110);
const QColor kSwingShade(0xFF, 0xCC, 0x80, 110);
const QColor kTopColour(0x6A, 0x1B, 0x9A);
const QColor kImpactColour(0x21, 0x21, 0x21);
const QColor kHeightBandFill(0x60, 0x7D, 0x8B, 45);
const QColor kHeightBandBorder(0x60, 0x7D, 0x8B);
const QColor kSpeedBoundColour(0xB7, 0x1C, 0x1C);
constexpr qreal kLineWidth = 1.5;
// Vertical room above and below the data, as a fraction of its span (before rounding to
// ticks).
constexpr double kRangePadding = 0.05;

/// (time, value) of every sample whose value is finite; Qt Charts draws no gaps, so a run of
/// missing samples is bridged by a straight line.
QVector<QPointF> pointsOf(const std::vector<double>& time_s, const std::vector<double>& values) {
  QVector<QPointF> points;
  const std::size_t count = std::min(time_s.size(), values.size());
  points.reserve(static_cast<int>(count));
  for (std::size_t k = 0; k < count; ++k) {
    if (std::isfinite(values[k]) && std::isfinite(time_s[k])) points.append({time_s[k], values[k]});
  }
  return points;
}

/// Column `axis` of `matrix` times `scale`; NaN for the samples `valid` marks invalid (empty:
/// all valid, as Trajectory::valid).
std::vector<double> columnOf(const Eigen::MatrixX3d& matrix, int axis, double scale,
                             const std::vector<bool>& valid) {
  std::vector<double> values(static_cast<std::size_t>(matrix.rows()), kNaN);
  for (Eigen::Index k = 0; k < matrix.rows(); ++k) {
    const auto sample = static_cast<std::size_t>(k);
    if (valid.empty() || (sample < valid.size() && valid[sample])) {
      values[sample] = scale * matrix(k, axis);
    }
  }
  return values;
}

QValueAxis* valueAxisOf(const ChartView* view) {
  const QList<QAbstractAxis*> axes = view->chart()->axes(Qt::Vertical);
  return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(axes.first());
}

QValueAxis* timeAxisOf(const ChartView* view) {
  const QList<QAbstractAxis*> axes = view->chart()->axes(Qt::Horizontal);
  return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(axes.first());
}

QPen linePen(const QColor& colour, Qt::PenStyle style) {
  QPen pen(colour, kLineWidth);
  pen.setStyle(style);
  return pen;
}

/// Widens [low, high] to hold the values of `points`.
void extendRange(const QVector<QPointF>& points, double& low, double& high) {
  for (const QPointF& point : points) {
    low = std::min(low, point.y());
    high = std::max(high, point.y());
  }
}

}  // namespace

TrialPlots::TrialPlots(QWidget* parent)
    : QWidget(parent), cursorTime_s_(kNaN), cache_(std::make_unique<Cache>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  contentStack_ = new QStackedWidget(this);
  layout->addWidget(contentStack_);

  auto* placeholder = new QLabel(tr("Run a pipeline to see its trajectories"));
  placeholder->setAlignment(Qt::AlignCenter);
  contentStack_->addWidget(placeholder);

  auto* content = new QWidget;
  auto* contentLayout = new QVBoxLayout(content);
  contentLayout->setContentsMargins(0, 0, 0, 0);
  auto* sensorRow = new QHBoxLayout;
  auto* sensorLabel = new QLabel(tr("Sensor:"));
  sensorCombo_ = new QComboBox;
  sensorLabel->setBuddy(sensorCombo_);
  auto* hint = new QLabel(
      tr("Wheel: zoom time · Click or drag: cursor · Shift+drag or middle drag: pan · "
         "Double-click or Ctrl+0: whole trial · Drag a dotted line: move a phase boundary · "
         "Legend: show/hide"));
  hint->setEnabled(false);  // greyed: a reminder, not content
  sensorRow->addWidget(sensorLabel);
  sensorRow->addWidget(sensorCombo_);
  sensorRow->addStretch(1);
  sensorRow->addWidget(hint);
  contentLayout->addLayout(sensorRow);
  tabs_ = new QTabWidget;
  contentLayout->addWidget(tabs_, 1);
  contentStack_->addWidget(content);

  pages_.reserve(5);  // Page references stay valid while the pages are made
  Page& position = addPage(kPositionTab);
  for (int axis = 0; axis < 3; ++axis) positionViews_[axis] = addChart(position, axis == 2);
  tabs_->addTab(position.widget, position.name);

  Page& height = addPage(kHeightTab);
  heightView_ = addChart(height, true);
  tabs_->addTab(height.widget, height.name);

  Page& speed = addPage(kSpeedTab);
  speedView_ = addChart(speed, true);
  tabs_->addTab(speed.widget, speed.name);

  Page& error = addPage(kOrientationErrorTab);
  errorView_ = addChart(error, true);
  valueAxisOf(errorView_)->setTitleText(tr("orientation error (deg)"));
  errorStack_ = new QStackedWidget;
  errorStack_->addWidget(error.widget);
  auto* note = new QLabel(tr("No marker reference"));
  note->setAlignment(Qt::AlignCenter);
  errorStack_->addWidget(note);
  tabs_->addTab(errorStack_, error.name);

  Page& signalPage = addPage(kSignalsTab);
  gyroView_ = addChart(signalPage, false);
  accView_ = addChart(signalPage, true);
  valueAxisOf(gyroView_)->setTitleText(tr("angular rate (deg/s)"));
  valueAxisOf(accView_)->setTitleText(tr("specific force (m/s²)"));
  tabs_->addTab(signalPage.widget, signalPage.name);

  // A stack of charts shares the legend of its top one; a click there toggles them all.
  for (const Page& page : pages_) {
    for (int i = 1; i < page.views.size(); ++i) page.views[i]->chart()->legend()->hide();
    if (page.views.size() > 1) ChartView::alignPlotAreas(page.views);
  }
  linkViews();
  connect(sensorCombo_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { showSensor(); });
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int index) {
    if (index >= 0 && index < static_cast<int>(pages_.size())) {
      drawPage(pages_[static_cast<std::size_t>(index)]);
    }
  });
  contentStack_->setCurrentIndex(0);
}

TrialPlots::~TrialPlots() = default;

TrialPlots::Page& TrialPlots::addPage(const QString& name) {
  Page page;
  page.name = name;
  page.widget = new QWidget;
  auto* layout = new QVBoxLayout(page.widget);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  pages_.push_back(page);
  return pages_.back();
}

ChartView* TrialPlots::addChart(Page& page, bool showTimeTitle) {
  auto* chart = new QChart;
  chart->setBackgroundRoundness(0);
  chart->setMargins(QMargins(4, 2, 8, 2));
  chart->legend()->setAlignment(Qt::AlignTop);
  auto* time = new QValueAxis;
  if (showTimeTitle) time->setTitleText(tr("time (s)"));
  chart->addAxis(time, Qt::AlignBottom);
  chart->addAxis(new QValueAxis, Qt::AlignLeft);
  auto* view = new ChartView(chart);
  view->setMinimumHeight(120);
  page.widget->layout()->addWidget(view);
  page.views.push_back(view);
  allViews_.push_back(view);
  return view;
}

const TrialPlots::Page* TrialPlots::findPage(const QString& name) const {
  for (const Page& page : pages_) {
    if (page.name == name) return &page;
  }
  return nullptr;
}

void TrialPlots::linkViews() {
  for (const Page& page : pages_) {
    const QVector<ChartView*> siblings = page.views;
    for (ChartView* view : siblings) {
      connect(view, &ChartView::cursorMoved, this, [this](double time_s) {
        cursorTime_s_ = time_s;
        for (ChartView* other : allViews_) other->setCursorTime(time_s);
        emit cursorMoved(time_s);
      });
      connect(view, &ChartView::timeRangeChanged, this, [this, view](double begin_s, double end_s) {
        for (ChartView* other : allViews_) {
          if (other != view) other->setTimeRange(begin_s, end_s);
        }
      });
      connect(view, &ChartView::timeHandleMoved, this, [this](int index, double time_s) {
        emit phaseBoundaryMoved(static_cast<estimation::PhaseBoundary>(index), time_s);
      });
      connect(view, &ChartView::seriesVisibilityToggled, this,
              [view, siblings](const QString& name, bool visible) {
                for (ChartView* other : siblings) {
                  if (other != view) other->setSeriesVisible(name, visible);
                }
              });
    }
  }
}

void TrialPlots::setAnalysis(std::shared_ptr<const analysis::TrialAnalysis> analysis,
                             const estimation::PhaseOverride& phaseOverride) {
  analysis_ = std::move(analysis);
  phaseOverride_ = phaseOverride;
  if (!analysis_) {
    {
      const QSignalBlocker blocker(sensorCombo_);
      sensorCombo_->clear();
    }
    clearCharts();
    contentStack_->setCurrentIndex(0);
    return;
  }
  {
    const QSignalBlocker blocker(sensorCombo_);
    const QString previous = sensorCombo_->currentText();
    sensorCombo_->clear();
    for (const model::Sensor& sensor : analysis_->input.model.sensors) {
      sensorCombo_->addItem(QString::fromStdString(sensor.name));
    }
    sensorCombo_->setCurrentIndex(std::max(0, sensorCombo_->findText(previous)));
  }
  contentStack_->setCurrentIndex(1);
  detectPhases();
  // The whole trial first, so that the charts are drawn once, at their final range.
  if (!analysis_->input.imus.empty() && analysis_->input.imus.front().size() >= 2) {
    const std::vector<double>& time_s = analysis_->input.imus.front().time_s;
    for (ChartView* view : allViews_) view->setHomeTimeRange(time_s.front(), time_s.back());
  }
  showSensor();
}

void TrialPlots::setSettings(const analysis::AnalysisSettings& settings) {
  settings_ = settings;
  refreshPhases();
}

void TrialPlots::setPhaseOverride(const estimation::PhaseOverride& phaseOverride) {
  phaseOverride_ = phaseOverride;
  refreshPhases();
}

void TrialPlots::refreshPhases() {
  if (!analysis_) return;
  detectPhases();
  setBandContents();
  const int sensor = sensorCombo_->currentIndex();
  if (sensor >= 0 && static_cast<std::size_t>(sensor) < analysis_->input.imus.size()) {
    setSignalContents(analysis_->input.imus[static_cast<std::size_t>(sensor)]);
  }
  drawPage(pages_[static_cast<std::size_t>(std::max(0, tabs_->currentIndex()))]);
}

void TrialPlots::detectPhases() {
  // Cheap (a few ms): the phases the current phase-detection settings find, shown at once,
  // before any re-run. A recording they cannot segment keeps the run's phases, and says so.
  livePhases_.reset();
  phaseProblem_.clear();
  const estimation::EstimationInput& input = analysis_->input;
  if (input.imus.size() < 2) return;
  try {
    livePhases_ = estimation::applyPhaseOverride(
        estimation::segmentPhases(input.imus[0], input.imus[1], settings_.estimation.phases),
        phaseOverride_, input.imus[0]);
  } catch (const std::exception& error) {  // PhaseError, settings or an override refused
    phaseProblem_ = QString::fromStdString(error.what());
  }
  QVector<ChartView::TimeHandle> handles;
  for (int b = 0; b <= static_cast<int>(estimation::PhaseBoundary::FinishEnd); ++b) {
    const auto boundary = static_cast<estimation::PhaseBoundary>(b);
    handles.push_back({QString::fromLatin1(estimation::toString(boundary)),
                       estimation::boundaryTime(shownPhases(), boundary)});
  }
  for (ChartView* view : phaseHandleViews()) view->setTimeHandles(handles);
  updateTitles();
}

QVector<ChartView*> TrialPlots::phaseHandleViews() const {
  return {heightView_, speedView_, gyroView_, accView_};
}

const estimation::PhaseSegmentation& TrialPlots::shownPhases() const {
  return livePhases_ ? *livePhases_ : analysis_->input.phases;
}

void TrialPlots::setCursorTime(double time_s) {
  cursorTime_s_ = time_s;
  for (ChartView* view : allViews_) view->setCursorTime(time_s);
}

bool TrialPlots::exportCurrentChart(const QString& path) {
  if (!analysis_) return false;
  const int index = tabs_->currentIndex();
  if (index < 0 || index >= static_cast<int>(pages_.size())) return false;
  const Page& page = pages_[static_cast<std::size_t>(index)];
  if (page.name == kOrientationErrorTab && errorStack_->currentIndex() != 0) return false;
  drawPage(page);
  return exportChartViews(page.views, path);
}

int TrialPlots::seriesCount(const QString& tabName) const {
  const Page* page = findPage(tabName);
  if (!page) return 0;
  drawPage(*page);
  int count = 0;
  for (const ChartView* view : page->views) count += view->chart()->series().size();
  return count;
}

QStringList TrialPlots::tabNames() const {
  QStringList names;
  for (const Page& page : pages_) names << page.name;
  return names;
}

std::string TrialPlots::selectedSensor() const {
  if (!analysis_) return {};
  const int index = sensorCombo_->currentIndex();
  const std::vector<model::Sensor>& sensors = analysis_->input.model.sensors;
  if (index < 0 || index >= static_cast<int>(sensors.size())) return {};
  return sensors[static_cast<std::size_t>(index)].name;
}

bool TrialPlots::showsLabFrame() const {
  return analysis_ && analysis_->reference.has_value() &&
         analysis_->validations.size() == analysis_->pipelines.size();
}

void TrialPlots::clearCharts() {
  *cache_ = Cache();
  for (ChartView* view : allViews_) {
    view->chart()->removeAllSeries();
    view->chart()->setTitle(QString());
  }
}

void TrialPlots::updateTitles() {
  const bool inLab = showsLabFrame();
  // Short enough for the top chart, which also holds the title and the legend (at 950 px
  // "lab x (m)" was cut to "l..."); the chart title spells the frame out.
  const char* const axisNames[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    valueAxisOf(positionViews_[axis])
        ->setTitleText(tr("%1 (m)").arg(QLatin1String(axisNames[axis])));
  }
  const QString frame = inLab ? tr("lab frame") : tr("navigation frame");
  valueAxisOf(heightView_)->setTitleText(tr("height above address, %1 (m)").arg(frame));
  valueAxisOf(speedView_)->setTitleText(tr("speed |v|, %1 (m/s)").arg(frame));
  const QString trial = QString::fromStdString(analysis_->trialName);
  const QString sensor = QString::fromStdString(selectedSensor());
  for (const Page& page : pages_) {
    // The signals are the sensor's own, in no frame but its own.
    QString title = page.name == kSignalsTab
                        ? QStringLiteral("%1 · %2 (sensor frame)").arg(trial, sensor)
                        : QStringLiteral("%1 · %2 · %3").arg(trial, sensor, frame);
    if (!phaseOverride_.empty()) title += tr(" · phase boundaries set by hand");
    if (!phaseProblem_.isEmpty()) {
      title += tr(" · phases of the last run: the current settings and boundaries find none (%1)")
                   .arg(phaseProblem_);
    }
    page.views.front()->chart()->setTitle(title);
  }
}

void TrialPlots::showSensor() {
  const std::string sensor = selectedSensor();
  if (sensor.empty()) {
    clearCharts();
    return;
  }
  const analysis::TrialAnalysis& trial = *analysis_;
  const auto sensorIndex = static_cast<std::size_t>(sensorCombo_->currentIndex());
  const bool inLab = showsLabFrame();
  updateTitles();

  // What each pipeline shows for this sensor: its estimate (validated when markers exist)
  // and, with markers, its per-sample errors.
  struct Shown {
    QString name;
    QColor colour;
    const Trajectory* trajectory = nullptr;
    const validation::ErrorSeries* errors = nullptr;
  };
  std::vector<Shown> shown;
  for (std::size_t p = 0; p < trial.pipelines.size(); ++p) {
    const estimation::PipelineResult& result = trial.pipelines[p];
    Shown entry;
    entry.name = QString::fromStdString(result.pipeline);
    entry.colour = pipelineColour(entry.name, static_cast<int>(p));
    if (result.status != estimation::PipelineStatus::Ok) {
      entry.name += QStringLiteral(" (%1)").arg(QLatin1String(estimation::toString(result.status)));
    }
    if (inLab) {
      for (const validation::SensorValidation& validated : trial.validations[p].sensors) {
        if (validated.sensor != sensor) continue;
        entry.trajectory = &validated.estimateInLab;
        entry.errors = &validated.metrics.series;
      }
    } else {
      for (const estimation::SensorEstimate& estimate : result.sensors) {
        if (estimate.sensor == sensor) entry.trajectory = &estimate.trajectory;
      }
    }
    if (entry.trajectory) shown.push_back(entry);
  }
  const Trajectory* reference = inLab && sensorIndex < trial.reference->onImuClock.size()
                                    ? &trial.reference->onImuClock[sensorIndex]
                                    : nullptr;
  std::vector<std::pair<Curve, const Trajectory*>> sources;  // the curve's style, its data
  for (const Shown& entry : shown) {
    sources.push_back({Curve{entry.name, entry.colour, Qt::SolidLine, {}, true}, entry.trajectory});
  }
  if (reference) {
    sources.push_back(
        {Curve{tr("reference"), referenceColour(), Qt::DashLine, {}, true}, reference});
  }

  for (int axis = 0; axis < 3; ++axis) {
    ChartContent content;
    for (const auto& [style, trajectory] : sources) {
      Curve curve = style;
      curve.points = pointsOf(trajectory->time_s,
                              columnOf(trajectory->position_m, axis, 1.0, trajectory->valid));
      content.curves.push_back(std::move(curve));
    }
    setContent(positionViews_[axis], std::move(content));
  }

  cache_->heightCurves.clear();
  cache_->speedCurves.clear();
  const estimation::SampleRange& address = trial.input.phases.staticBefore;
  for (const auto& [style, trajectory] : sources) {
    Curve height = style;
    // A failed pipeline may hold no samples; it has no height to show then.
    if (trajectory->size() >= address.end && trajectory->size() > 0) {
      height.points =
          pointsOf(trajectory->time_s, analysis::heightAboveAddress_m(*trajectory, address));
    }
    cache_->heightCurves.push_back(std::move(height));
    Curve speed = style;
    speed.points = pointsOf(trajectory->time_s, analysis::speed_m_s(*trajectory));
    cache_->speedCurves.push_back(std::move(speed));
  }
  setBandContents();

  if (inLab) {
    ChartContent content;
    for (const Shown& entry : shown) {
      if (!entry.errors) continue;
      std::vector<double> error_deg(entry.errors->orientation_rad);
      for (double& value : error_deg) value *= kRadToDeg;
      content.curves.push_back(Curve{entry.name, entry.colour, Qt::SolidLine,
                                     pointsOf(entry.trajectory->time_s, error_deg), true});
    }
    setContent(errorView_, std::move(content));
    errorStack_->setCurrentIndex(0);
  } else {
    setContent(errorView_, {});
    errorStack_->setCurrentIndex(1);
  }

  if (sensorIndex < trial.input.imus.size()) {
    setSignalContents(trial.input.imus[sensorIndex]);
  } else {
    setContent(gyroView_, {});
    setContent(accView_, {});
  }
  drawPage(pages_[static_cast<std::size_t>(std::max(0, tabs_->currentIndex()))]);
}

void TrialPlots::setContent(ChartView* view, ChartContent content) {
  cache_->contents[view] = std::move(content);
  cache_->stale.insert(view);
}

void TrialPlots::drawPage(const Page& page) const {
  // What costs is the geometry Qt Charts recomputes for every series of a chart whenever its
  // plot area or ranges change (about 1 ms for 600 points), and new ranges change the label
  // widths, hence the plot areas, hence (in a stack) the alignment. So: ranges first, then
  // the layouts and the alignment settled at once, and only then the points, each series'
  // geometry computed once.
  static const ChartContent kNothing;
  std::vector<std::pair<QXYSeries*, const QVector<QPointF>*>> fills;
  bool changed = false;
  for (ChartView* view : page.views) {
    if (cache_->stale.erase(view) == 0) continue;
    const auto found = cache_->contents.find(view);
    auto viewFills = prepareChart(view, found == cache_->contents.end() ? kNothing : found->second);
    fills.insert(fills.end(), viewFills.begin(), viewFills.end());
    changed = true;
  }
  if (!changed) return;
  for (ChartView* view : page.views) {
    if (QGraphicsLayout* layout = view->chart()->layout()) layout->activate();
  }
  if (page.views.size() > 1) ChartView::alignPlotAreasNow(page.views);
  for (const auto& [series, points] : fills) series->replace(*points);
}

void TrialPlots::setBandContents() {
  const estimation::PhaseSegmentation& phases = shownPhases();

  ChartContent height;
  height.curves = cache_->heightCurves;
  const estimation::BandConstraint& heightBand = settings_.estimation.swing.height_m;
  // The band constrains one sensor only (the head by default); on another it would mislead.
  if (heightBand.enabled && selectedSensor() == settings_.estimation.swing.sensor) {
    Area band;
    band.name = tr("height band");
    band.fill = kHeightBandFill;
    band.border = kHeightBandBorder;
    band.upper = {{phases.swing.begin_s, heightBand.upper}, {phases.swing.end_s, heightBand.upper}};
    band.lower = {{phases.swing.begin_s, heightBand.lower}, {phases.swing.end_s, heightBand.lower}};
    height.areas.push_back(band);
  }
  setContent(heightView_, std::move(height));

  ChartContent speed;
  speed.curves = cache_->speedCurves;
  const estimation::BandConstraint& speedBand = settings_.estimation.staticPhases.speed_m_s;
  // Only the upper bound binds (a speed is never below 0), so only it is drawn.
  if (speedBand.enabled) {
    for (const estimation::SampleRange* window : {&phases.staticBefore, &phases.staticAfter}) {
      speed.curves.push_back(
          Curve{tr("stationarity bound"),
                kSpeedBoundColour,
                Qt::DashLine,
                {{window->begin_s, speedBand.upper}, {window->end_s, speedBand.upper}},
                true});
    }
  }
  setContent(speedView_, std::move(speed));
}

void TrialPlots::setSignalContents(const ImuRecording& imu) {
  const char* const axisNames[3] = {"x", "y", "z"};
  const estimation::PhaseSegmentation& phases = shownPhases();
  const std::vector<bool> allValid;
  const auto drawOne = [&](ChartView* view, const Eigen::MatrixX3d& values, double scale,
                           bool present) {
    ChartContent content;
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    if (present && values.rows() == static_cast<Eigen::Index>(imu.size())) {
      for (int axis = 0; axis < 3; ++axis) {
        Curve curve{QLatin1String(axisNames[axis]), kAxisColours[axis], Qt::SolidLine,
                    pointsOf(imu.time_s, columnOf(values, axis, scale, allValid)), true};
        extendRange(curve.points, low, high);
        content.curves.push_back(std::move(curve));
      }
    }
    if (!(low <= high)) {
      low = 0.0;
      high = 1.0;
    }
    // The shading and the event lines reach well past the data, so that they fill the plot
    // whatever nice range the axis rounds to; the plot area clips them.
    const double reach = std::max(high - low, 1.0);
    const double bottom = low - reach;
    const double top = high + reach;
    Area still{tr("static"), kStaticShade, Qt::transparent, {}, {}, false};
    // Both static windows in one area: up, across and down over each window, flat between.
    for (const estimation::SampleRange* window : {&phases.staticBefore, &phases.staticAfter}) {
      still.upper << QPointF(window->begin_s, bottom) << QPointF(window->begin_s, top)
                  << QPointF(window->end_s, top) << QPointF(window->end_s, bottom);
      still.lower << QPointF(window->begin_s, bottom) << QPointF(window->begin_s, bottom)
                  << QPointF(window->end_s, bottom) << QPointF(window->end_s, bottom);
    }
    content.areas.push_back(still);
    content.areas.push_back(Area{tr("swing"),
                                 kSwingShade,
                                 Qt::transparent,
                                 {{phases.swing.begin_s, top}, {phases.swing.end_s, top}},
                                 {{phases.swing.begin_s, bottom}, {phases.swing.end_s, bottom}},
                                 false});
    content.curves.push_back(Curve{tr("top"),
                                   kTopColour,
                                   Qt::DashLine,
                                   {{phases.top.time_s, bottom}, {phases.top.time_s, top}},
                                   false});
    content.curves.push_back(Curve{tr("impact"),
                                   kImpactColour,
                                   Qt::DashDotLine,
                                   {{phases.impact.time_s, bottom}, {phases.impact.time_s, top}},
                                   false});
    setContent(view, std::move(content));
  };
  drawOne(gyroView_, imu.gyro_rad_s, kRadToDeg, imu.hasGyro);
  drawOne(accView_, imu.acc_m_s2, 1.0, imu.hasAcc);
}

std::vector<std::pair<QXYSeries*, const QVector<QPointF>*>> TrialPlots::prepareChart(
    ChartView* view, const ChartContent& content) {
  QChart* chart = view->chart();
  QValueAxis* time = timeAxisOf(view);
  QValueAxis* value = valueAxisOf(view);
  QSet<QString> hidden;
  for (const QAbstractSeries* series : chart->series()) {
    if (!series->isVisible()) hidden.insert(series->name());
  }

  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const Area& area : content.areas) {
    if (!area.setsRange) continue;
    extendRange(area.upper, low, high);
    extendRange(area.lower, low, high);
  }
  for (const Curve& curve : content.curves) {
    if (curve.setsRange) extendRange(curve.points, low, high);
  }
  if (!(low <= high)) {
    low = 0.0;
    high = 1.0;
  }
  // Room above and below, but a quantity that is never negative (a speed, an error angle)
  // keeps its axis at zero.
  const double padding = kRangePadding * (high - low);
  const double bottom = low >= 0.0 ? std::max(0.0, low - padding) : low - padding;
  const double top = high <= 0.0 ? std::min(0.0, high + padding) : high + padding;

  // Series coming and going rebuild the legend and re-lay the chart out; reuse them when
  // their kinds match.
  QList<QAbstractSeries*> existing = chart->series();
  bool reusable = existing.size() == static_cast<int>(content.areas.size() + content.curves.size());
  for (int i = 0; reusable && i < existing.size(); ++i) {
    const QAbstractSeries::SeriesType wanted = i < static_cast<int>(content.areas.size())
                                                   ? QAbstractSeries::SeriesTypeArea
                                                   : QAbstractSeries::SeriesTypeLine;
    reusable = existing[i]->type() == wanted;
  }
  if (!reusable) {
    // Adding a series re-fits the axes to its data; the time range is the user's, keep it.
    const double begin_s = time->min();
    const double end_s = time->max();
    chart->removeAllSeries();
    for (std::size_t i = 0; i < content.areas.size(); ++i) {
      auto* series = new QAreaSeries;
      series->setUpperSeries(new QLineSeries(series));  // owned by the area, the area by the chart
      series->setLowerSeries(new QLineSeries(series));
      chart->addSeries(series);
      series->attachAxis(time);
      series->attachAxis(value);
    }
    for (std::size_t i = 0; i < content.curves.size(); ++i) {
      auto* series = new QLineSeries;
      chart->addSeries(series);
      series->attachAxis(time);
      series->attachAxis(value);
    }
    if (begin_s < end_s) view->setTimeRange(begin_s, end_s);
    existing = chart->series();
  }
  // The old points go first: every range or layout change until the new ones arrive would
  // recompute their geometry.
  std::vector<std::pair<QXYSeries*, const QVector<QPointF>*>> fills;
  int index = 0;
  for (const Area& area : content.areas) {
    auto* series = static_cast<QAreaSeries*>(existing[index++]);
    series->setName(area.name);
    series->setBrush(area.fill);
    series->setPen(area.border == Qt::transparent ? QPen(Qt::NoPen)
                                                  : linePen(area.border, Qt::DashLine));
    series->upperSeries()->clear();
    series->lowerSeries()->clear();
    series->setVisible(!hidden.contains(area.name));
    fills.push_back({series->upperSeries(), &area.upper});
    fills.push_back({series->lowerSeries(), &area.lower});
  }
  for (const Curve& curve : content.curves) {
    auto* series = static_cast<QLineSeries*>(existing[index++]);
    series->setName(curve.name);
    series->setPen(linePen(curve.colour, curve.style));
    series->clear();
    series->setVisible(!hidden.contains(curve.name));
    fills.push_back({series, &curve.points});
  }
  view->setHomeValueRange(bottom, top);

  view->connectLegendMarkers();
  for (const QString& name : hidden) view->setSeriesVisible(name, false);
  return fills;
}

}  // namespace puttkin::ui
