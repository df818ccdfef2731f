#include "ui/plots/chart_view.h"

#include <QBoxLayout>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsLineItem>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPixmap>
#include <QSet>
#include <QSvgGenerator>
#include <QTimer>
#include <QWheelEvent>
#include <QtCharts/QAbstractSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>
#include <memory>

#include "ui/common/plot_style.h"

QT_CHARTS_USE_NAMESPACE

namespace puttkin::ui {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// One wheel notch shows 80 % of the range: a few notches reach the swing, a dozen a single
// sample's neighbourhood, with no notch so coarse that the feature under the pointer is lost.
constexpr double kZoomPerNotch = 0.8;
// Deeper than this the time axis shows less than one 100 Hz sample of a 6 s trial.
constexpr double kDeepestZoom = 1e-3;
// PNG exports at twice the view's pixels: sharp on a slide or a high-density screen.
constexpr int kExportScale = 2;
const QSize kHiddenViewExportSize(900, 360);
const QColor kCursorColour(0xC2, 0x18, 0x5B);
const QColor kHandleColour(0x30, 0x30, 0x30);
/// How near (px) to a time handle a press grabs it.
constexpr double kHandleGrab_px = 4.0;
// Above every series and the legend (Qt Charts stacks its own items below 10).
constexpr qreal kCursorZ = 100.0;
// How a hidden series' legend marker is dimmed.
constexpr qreal kHiddenMarkerAlpha = 0.35;

void setAlpha(QLegendMarker* marker, qreal alpha) {
  QBrush labelBrush = marker->labelBrush();
  QColor labelColour = labelBrush.color();
  labelColour.setAlphaF(alpha);
  labelBrush.setColor(labelColour);
  marker->setLabelBrush(labelBrush);
  QBrush brush = marker->brush();
  QColor colour = brush.color();
  colour.setAlphaF(alpha);
  brush.setColor(colour);
  marker->setBrush(brush);
  QPen pen = marker->pen();
  QColor penColour = pen.color();
  penColour.setAlphaF(alpha);
  pen.setColor(penColour);
  marker->setPen(pen);
}

// Room per tick interval, px: a time label ("12.5") with space around it; a value label's
// height with a gap, below which Qt Charts elides the labels to "...".
constexpr double kTimeTickSpacing_px = 90.0;
constexpr double kValueTickSpacing_px = 40.0;
// Intervals when the plot area is not laid out yet.
constexpr int kDefaultIntervals = 5;

/// How many tick intervals fit `length_px` of axis.
int intervalsFor(double length_px, double spacing_px) {
  if (!(length_px > 0.0)) return kDefaultIntervals;
  return std::clamp(static_cast<int>(length_px / spacing_px), 2, 12);
}

// Qt Charts places dynamic ticks by adding the step again and again, so the tick at zero can
// come out as -1e-17 and read "-0.0". Anchoring the ticks this fraction of a step above the
// multiples keeps it positive, far below any digit shown; a home range's top is raised by
// twice as much so that its last tick stays inside.
constexpr double kTickNudge = 1e-9;

/// Ticks every `step` on multiples of it (dynamic ticks anchored at 0, nudged), so that they
/// stay round whatever the range.
void setRoundTicks(QValueAxis* axis, double step) {
  // Each setter re-lays the whole chart out (axis labels are measured as rich text), even for
  // an unchanged value: set only what changes.
  if (axis->tickType() != QValueAxis::TicksDynamic) axis->setTickType(QValueAxis::TicksDynamic);
  if (axis->tickAnchor() != kTickNudge * step) axis->setTickAnchor(kTickNudge * step);
  if (axis->tickInterval() != step) axis->setTickInterval(step);
  const QString format = QStringLiteral("%.%1f").arg(tickDecimals(step));
  if (axis->labelFormat() != format) axis->setLabelFormat(format);
}

bool isBarMarker(QLegendMarker* marker) {
  return marker->type() == QLegendMarker::LegendMarkerTypeBar;
}

}  // namespace

ChartView::ChartView(QChart* chart, QWidget* parent) : QChartView(chart, parent) {
  setRenderHint(QPainter::Antialiasing);
  setRubberBand(QChartView::NoRubberBand);
  setFocusPolicy(Qt::ClickFocus);
  chart->setAnimationOptions(QChart::NoAnimation);
  cursorLine_ = new QGraphicsLineItem(chart);
  QPen cursorPen(kCursorColour, 1.5);
  cursorPen.setCosmetic(true);
  cursorLine_->setPen(cursorPen);
  cursorLine_->setZValue(kCursorZ);
  cursorLine_->hide();
  setMouseTracking(true);  // the pointer's shape shows where a handle can be grabbed
  connect(chart, &QChart::plotAreaChanged, this, [this] {
    updateTickSteps();
    updateTimeLines();
  });
}

ChartView::~ChartView() = default;

QValueAxis* ChartView::timeAxis() const {
  const QList<QAbstractAxis*> axes = chart()->axes(Qt::Horizontal);
  return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(axes.first());
}

QValueAxis* ChartView::valueAxis() const {
  const QList<QAbstractAxis*> axes = chart()->axes(Qt::Vertical);
  return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(axes.first());
}

void ChartView::setHomeValueRange(double low, double high) {
  QValueAxis* axis = valueAxis();
  if (!axis || !std::isfinite(low) || !std::isfinite(high) || low > high) return;
  if (high - low <= 1e-12 * std::max(1.0, std::abs(high))) {
    const double halfSpan = std::max(1e-3, 0.1 * std::abs(high));
    low -= halfSpan;
    high += halfSpan;
  }
  const double step =
      roundTickStep(high - low, intervalsFor(chart()->plotArea().height(), kValueTickSpacing_px));
  homeLow_ = std::floor(low / step + 1e-9) * step;
  homeHigh_ = std::ceil(high / step - 1e-9) * step + 2.0 * kTickNudge * step;
  hasValueHome_ = true;
  setRoundTicks(axis, step);
  axis->setRange(homeLow_, homeHigh_);
}

void ChartView::zoomValues(double notches, const QPoint& viewportPosition) {
  QValueAxis* axis = valueAxis();
  const QRectF plot = chart()->plotArea();
  if (!axis || plot.height() <= 0.0 || !hasValueHome_) return;
  const QPointF position = chart()->mapFromScene(mapToScene(viewportPosition));
  const double fraction = std::clamp((plot.bottom() - position.y()) / plot.height(), 0.0, 1.0);
  const double anchor = axis->min() + fraction * (axis->max() - axis->min());
  const double span = axis->max() - axis->min();
  const double homeSpan = homeHigh_ - homeLow_;
  const double factor =
      std::clamp(std::pow(kZoomPerNotch, notches), kDeepestZoom * homeSpan / span, homeSpan / span);
  const double low = anchor - (anchor - axis->min()) * factor;
  const double high = anchor + (axis->max() - anchor) * factor;
  setRoundTicks(axis, roundTickStep(high - low, intervalsFor(plot.height(), kValueTickSpacing_px)));
  axis->setRange(low, high);
}

void ChartView::setHomeTimeRange(double begin_s, double end_s) {
  if (!(begin_s < end_s)) return;
  homeBegin_s_ = begin_s;
  homeEnd_s_ = end_s;
  hasHome_ = true;
  if (QValueAxis* axis = timeAxis()) {
    connect(axis, &QValueAxis::rangeChanged, this, &ChartView::updateTimeLines,
            Qt::UniqueConnection);
  }
  applyTimeRange(begin_s, end_s);
}

void ChartView::setTimeRange(double begin_s, double end_s) {
  applyTimeRange(begin_s, end_s);
}

void ChartView::resetZoom() {
  if (hasValueHome_) {
    if (QValueAxis* axis = valueAxis()) {
      setRoundTicks(
          axis, roundTickStep(homeHigh_ - homeLow_,
                              intervalsFor(chart()->plotArea().height(), kValueTickSpacing_px)));
      axis->setRange(homeLow_, homeHigh_);
    }
  }
  if (!hasHome_) return;
  applyTimeRange(homeBegin_s_, homeEnd_s_);
  emit timeRangeChanged(homeBegin_s_, homeEnd_s_);
}

bool ChartView::applyTimeRange(double begin_s, double end_s) {
  QValueAxis* axis = timeAxis();
  if (!axis || !(begin_s < end_s)) return false;
  if (hasHome_) {
    // Keep the span while shifting the range back inside home, so that a pan stopped by an
    // end of the trial does not also zoom.
    const double span_s = std::min(end_s - begin_s, homeEnd_s_ - homeBegin_s_);
    if (begin_s < homeBegin_s_) {
      begin_s = homeBegin_s_;
      end_s = begin_s + span_s;
    }
    if (end_s > homeEnd_s_) {
      end_s = homeEnd_s_;
      begin_s = end_s - span_s;
    }
  }
  if (begin_s == axis->min() && end_s == axis->max()) return false;
  // The step first: a zoom out with the old, finer step would lay out thousands of ticks.
  setRoundTicks(axis, roundTickStep(end_s - begin_s, intervalsFor(chart()->plotArea().width(),
                                                                  kTimeTickSpacing_px)));
  axis->setRange(begin_s, end_s);
  updateTimeLines();
  return true;
}

void ChartView::updateTickSteps() {
  const QRectF plot = chart()->plotArea();
  if (QValueAxis* axis = timeAxis(); axis && axis->max() > axis->min()) {
    setRoundTicks(axis, roundTickStep(axis->max() - axis->min(),
                                      intervalsFor(plot.width(), kTimeTickSpacing_px)));
  }
  if (QValueAxis* axis = valueAxis(); axis && hasValueHome_ && axis->max() > axis->min()) {
    setRoundTicks(axis, roundTickStep(axis->max() - axis->min(),
                                      intervalsFor(plot.height(), kValueTickSpacing_px)));
  }
}

void ChartView::setCursorTime(double time_s) {
  cursorTime_s_ = time_s;
  updateTimeLines();
}

void ChartView::updateTimeLines() {
  const QValueAxis* axis = timeAxis();
  const QRectF plot = chart()->plotArea();
  const bool usable = axis && axis->max() > axis->min() && !plot.isEmpty();
  const auto place = [&](QGraphicsLineItem* line, double time_s) {
    if (!usable || !std::isfinite(time_s) || time_s < axis->min() || time_s > axis->max()) {
      line->hide();
      return;
    }
    const double x =
        plot.left() + (time_s - axis->min()) / (axis->max() - axis->min()) * plot.width();
    line->setLine(x, plot.top(), x, plot.bottom());
    line->show();
  };
  place(cursorLine_, cursorTime_s_);
  for (int i = 0; i < handles_.size(); ++i) place(handleLines_[i], handles_[i].time_s);
}

void ChartView::setTimeHandles(const QVector<TimeHandle>& handles) {
  if (draggedHandle_ >= 0) finishHandleDrag(false);
  while (handleLines_.size() > handles.size()) delete handleLines_.takeLast();
  QPen pen(kHandleColour, 1.0, Qt::DotLine);
  pen.setCosmetic(true);
  while (handleLines_.size() < handles.size()) {
    auto* line = new QGraphicsLineItem(chart());
    line->setPen(pen);
    line->setZValue(kCursorZ - 1.0);
    handleLines_.push_back(line);
  }
  handles_ = handles;
  updateTimeLines();
}

QVector<double> ChartView::timeHandleTimes() const {
  QVector<double> times;
  for (const TimeHandle& handle : handles_) times.push_back(handle.time_s);
  return times;
}

QPoint ChartView::viewportPositionOf(double time_s) const {
  const QValueAxis* axis = timeAxis();
  const QRectF plot = chart()->plotArea();
  if (!axis || axis->max() <= axis->min()) return {};
  const double x =
      plot.left() + (time_s - axis->min()) / (axis->max() - axis->min()) * plot.width();
  return mapFromScene(chart()->mapToScene(QPointF(x, plot.center().y())));
}

int ChartView::handleAt(const QPoint& viewportPosition) const {
  const QPointF position = chart()->mapFromScene(mapToScene(viewportPosition));
  int nearest = -1;
  double nearest_px = kHandleGrab_px;
  for (int i = 0; i < handleLines_.size(); ++i) {
    if (!handleLines_[i]->isVisible()) continue;
    const double distance_px = std::abs(handleLines_[i]->line().x1() - position.x());
    if (distance_px <= nearest_px) {
      nearest = i;
      nearest_px = distance_px;
    }
  }
  return nearest;
}

void ChartView::finishHandleDrag(bool commit) {
  const int index = draggedHandle_;
  draggedHandle_ = -1;
  drag_ = Drag::None;
  unsetCursor();
  if (index < 0 || index >= handles_.size()) return;
  if (!commit || handles_[index].time_s == draggedFrom_s_) {
    handles_[index].time_s = draggedFrom_s_;
    updateTimeLines();
    return;
  }
  emit timeHandleMoved(index, handles_[index].time_s);
}

double ChartView::timeAt(const QPoint& viewportPosition, bool clamp) const {
  const QValueAxis* axis = timeAxis();
  const QRectF plot = chart()->plotArea();
  if (!axis || plot.width() <= 0.0) return kNaN;
  const QPointF position = chart()->mapFromScene(mapToScene(viewportPosition));
  double fraction = (position.x() - plot.left()) / plot.width();
  if (clamp) {
    fraction = std::clamp(fraction, 0.0, 1.0);
  } else if (fraction < 0.0 || fraction > 1.0) {
    return kNaN;
  }
  return axis->min() + fraction * (axis->max() - axis->min());
}

bool ChartView::inPlotArea(const QPoint& viewportPosition) const {
  return chart()->plotArea().contains(chart()->mapFromScene(mapToScene(viewportPosition)));
}

void ChartView::wheelEvent(QWheelEvent* event) {
  QValueAxis* axis = timeAxis();
  const double notches = event->angleDelta().y() / 120.0;
  if (!axis || notches == 0.0) {
    QChartView::wheelEvent(event);
    return;
  }
  if (event->modifiers() & Qt::ControlModifier) {
    zoomValues(notches, event->position().toPoint());
    event->accept();
    return;
  }
  double anchor_s = timeAt(event->position().toPoint(), false);
  if (!std::isfinite(anchor_s)) anchor_s = 0.5 * (axis->min() + axis->max());
  double factor = std::pow(kZoomPerNotch, notches);
  const double span_s = axis->max() - axis->min();
  if (hasHome_) {
    const double homeSpan_s = homeEnd_s_ - homeBegin_s_;
    factor = std::clamp(factor, kDeepestZoom * homeSpan_s / span_s, homeSpan_s / span_s);
  }
  const double begin_s = anchor_s - (anchor_s - axis->min()) * factor;
  const double end_s = anchor_s + (axis->max() - anchor_s) * factor;
  if (applyTimeRange(begin_s, end_s)) emit timeRangeChanged(axis->min(), axis->max());
  event->accept();
}

void ChartView::mousePressEvent(QMouseEvent* event) {
  const bool pan = event->button() == Qt::MiddleButton ||
                   (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
  if (!timeAxis() || !inPlotArea(event->pos()) || (event->button() != Qt::LeftButton && !pan)) {
    QChartView::mousePressEvent(event);
    return;
  }
  if (const int handle = pan ? -1 : handleAt(event->pos()); handle >= 0) {
    drag_ = Drag::Handle;
    draggedHandle_ = handle;
    draggedFrom_s_ = handles_[handle].time_s;
  } else if (pan) {
    drag_ = Drag::Pan;
    lastDragPosition_ = event->pos();
    setCursor(Qt::ClosedHandCursor);
  } else {
    drag_ = Drag::Cursor;
    const double time_s = timeAt(event->pos(), true);
    setCursorTime(time_s);
    emit cursorMoved(time_s);
  }
  event->accept();
}

void ChartView::mouseMoveEvent(QMouseEvent* event) {
  QValueAxis* axis = timeAxis();
  if (drag_ == Drag::None || !axis) {
    // Hovering: the pointer and the tooltip say when a press would grab a handle.
    const int handle = axis && inPlotArea(event->pos()) ? handleAt(event->pos()) : -1;
    if (handle >= 0) {
      setCursor(Qt::SizeHorCursor);
      setToolTip(tr("%1: drag to move it (Esc cancels)").arg(handles_[handle].name));
    } else if (!toolTip().isEmpty()) {
      unsetCursor();
      setToolTip(QString());
    }
    QChartView::mouseMoveEvent(event);
    return;
  }
  if (drag_ == Drag::Handle) {
    handles_[draggedHandle_].time_s = timeAt(event->pos(), true);
    updateTimeLines();
  } else if (drag_ == Drag::Cursor) {
    const double time_s = timeAt(event->pos(), true);
    if (time_s != cursorTime_s_) {
      setCursorTime(time_s);
      emit cursorMoved(time_s);
    }
  } else {
    const double width_px = chart()->plotArea().width();
    if (width_px > 0.0) {
      const double shift_s =
          -(event->pos().x() - lastDragPosition_.x()) / width_px * (axis->max() - axis->min());
      if (applyTimeRange(axis->min() + shift_s, axis->max() + shift_s)) {
        emit timeRangeChanged(axis->min(), axis->max());
      }
    }
    lastDragPosition_ = event->pos();
  }
  event->accept();
}

void ChartView::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) {
    QChartView::mouseReleaseEvent(event);
    return;
  }
  if (drag_ == Drag::Handle) {
    finishHandleDrag(true);
  } else {
    if (drag_ == Drag::Pan) unsetCursor();
    drag_ = Drag::None;
  }
  event->accept();
}

void ChartView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (!timeAxis() || !inPlotArea(event->pos())) {
    QChartView::mouseDoubleClickEvent(event);
    return;
  }
  resetZoom();
  event->accept();
}

bool ChartView::event(QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride && drag_ == Drag::Handle &&
      static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    event->accept();  // delivered as a key press instead of triggering the shortcut
    return true;
  }
  return QChartView::event(event);
}

void ChartView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape && drag_ == Drag::Handle) {
    finishHandleDrag(false);
    event->accept();
    return;
  }
  if (event->key() == Qt::Key_0 && (event->modifiers() & Qt::ControlModifier) && timeAxis()) {
    resetZoom();
    event->accept();
    return;
  }
  QChartView::keyPressEvent(event);
}

void ChartView::connectLegendMarkers() {
  QSet<QString> named;
  for (QLegendMarker* marker : chart()->legend()->markers()) {
    if (isBarMarker(marker)) continue;  // a bar set cannot be hidden on its own
    disconnect(marker, &QLegendMarker::clicked, this, nullptr);
    connect(marker, &QLegendMarker::clicked, this, &ChartView::toggleSeriesOfMarker);
    const QString name = marker->series()->name();
    marker->setVisible(!named.contains(name));
    named.insert(name);
  }
}

void ChartView::toggleSeriesOfMarker() {
  auto* marker = qobject_cast<QLegendMarker*>(sender());
  if (!marker) return;
  const QString name = marker->series()->name();
  const bool visible = !marker->series()->isVisible();
  setSeriesVisible(name, visible);
  emit seriesVisibilityToggled(name, visible);
}

void ChartView::setSeriesVisible(const QString& name, bool visible) {
  for (QAbstractSeries* series : chart()->series()) {
    if (series->name() == name) series->setVisible(visible);
  }
  // Hiding a series hides its marker too; keep the first marker of the name, dimmed, so that
  // a second click can bring the series back.
  bool first = true;
  for (QLegendMarker* marker : chart()->legend()->markers()) {
    if (isBarMarker(marker) || marker->series()->name() != name) continue;
    marker->setVisible(first);
    setAlpha(marker, visible ? 1.0 : kHiddenMarkerAlpha);
    first = false;
  }
}

void ChartView::alignPlotAreasNow(const QVector<ChartView*>& views) {
  // Every layout is brought up to date synchronously, so that each plot area read reflects
  // the margins set: reading stale ones made the margins chase each other.
  const auto activate = [](ChartView* view) {
    if (QGraphicsLayout* layout = view->chart()->layout()) layout->activate();
  };
  double widestLeft = -std::numeric_limits<double>::infinity();
  for (ChartView* view : views) {
    activate(view);
    const QRectF plot = view->chart()->plotArea();
    if (!plot.isEmpty())
      widestLeft = std::max(widestLeft, plot.left() - view->alignmentPadding_px_);
  }
  for (ChartView* view : views) {
    const QRectF plot = view->chart()->plotArea();
    if (plot.isEmpty() || !std::isfinite(widestLeft)) continue;
    const int padding_px =
        static_cast<int>(std::lround(widestLeft - (plot.left() - view->alignmentPadding_px_)));
    if (padding_px == view->alignmentPadding_px_) continue;
    QMargins margins = view->chart()->margins();
    margins.setLeft(margins.left() - view->alignmentPadding_px_ + padding_px);
    view->alignmentPadding_px_ = padding_px;
    view->chart()->setMargins(margins);
    activate(view);
  }
}

void ChartView::equalisePlotHeights(const QVector<ChartView*>& views) {
  // Stacked in one box layout, each view's stretch is its chrome (title, legend, axis labels:
  // its height less its plot area's) plus a common plot height, so that the space left after
  // the chrome is shared equally (the top chart alone carries the title and the legend).
  // Changes of a few pixels are left alone: each one re-lays out every chart of the stack.
  constexpr int kToleranceStretch = 3;
  QWidget* parent = views.isEmpty() ? nullptr : views.front()->parentWidget();
  auto* box = parent ? qobject_cast<QBoxLayout*>(parent->layout()) : nullptr;
  if (!box || box->direction() != QBoxLayout::TopToBottom) return;
  int total_px = 0;
  int chrome_px = 0;
  QVector<int> chromes;
  for (ChartView* view : views) {
    if (view->parentWidget() != parent || view->chart()->plotArea().isEmpty()) return;
    chromes.push_back(view->height() -
                      static_cast<int>(std::lround(view->chart()->plotArea().height())));
    total_px += view->height();
    chrome_px += chromes.back();
  }
  const int plot_px = (total_px - chrome_px) / static_cast<int>(views.size());
  if (plot_px <= 0) return;
  for (int i = 0; i < views.size(); ++i) {
    const int stretch = std::max(1, chromes[i] + plot_px);
    if (std::abs(box->stretch(box->indexOf(views[i])) - stretch) > kToleranceStretch) {
      box->setStretchFactor(views[i], stretch);
    }
  }
}

void ChartView::alignPlotAreas(const QVector<ChartView*>& views) {
  struct Alignment {
    bool scheduled = false;
    bool aligning = false;
    bool heightsScheduled = false;
  };
  // The heights a while later than the margins: re-laying out a stack right after it was
  // filled would add that relayout to the fill's stall (measured 54 ms against 34 while a
  // session runs).
  constexpr int kHeightsDelayMs = 150;
  auto alignment = std::make_shared<Alignment>();
  // One pass after the layouts that reported a change are done: a chart must not be re-laid
  // out from inside its own layout.
  const auto align = [alignment, views] {
    alignment->scheduled = false;
    alignment->aligning = true;
    alignPlotAreasNow(views);
    alignment->aligning = false;
  };
  const auto equalise = [alignment, views] {
    alignment->heightsScheduled = false;
    equalisePlotHeights(views);
  };
  for (ChartView* view : views) {
    connect(view->chart(), &QChart::plotAreaChanged, view, [alignment, align, equalise, view] {
      if (!alignment->heightsScheduled) {
        alignment->heightsScheduled = true;
        QTimer::singleShot(kHeightsDelayMs, view, equalise);
      }
      if (alignment->aligning || alignment->scheduled) return;
      alignment->scheduled = true;
      QTimer::singleShot(0, view, align);
    });
  }
}

bool exportChartViews(const QVector<ChartView*>& views, const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (views.isEmpty() || (suffix != QLatin1String("png") && suffix != QLatin1String("svg"))) {
    return false;
  }
  QVector<QRectF> sources;
  QSize total(0, 0);
  for (ChartView* view : views) {
    if (!view->isVisible()) {
      // A view never shown has no size of its own; lay its chart out at a readable one now
      // rather than waiting for a resize event that will not come.
      view->chart()->resize(kHiddenViewExportSize);
      if (QGraphicsLayout* layout = view->chart()->layout()) layout->activate();
    }
    sources.push_back(view->chart()->geometry());
  }
  // Hidden views were laid out just now, after their stack's last alignment.
  ChartView::alignPlotAreasNow(views);
  for (const QRectF& source : sources) {
    total.setWidth(std::max(total.width(), static_cast<int>(std::ceil(source.width()))));
    total.setHeight(total.height() + static_cast<int>(std::ceil(source.height())));
  }
  if (total.isEmpty()) return false;
  const auto paint = [&](QPainter& painter) {
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    double top = 0.0;
    for (int i = 0; i < views.size(); ++i) {
      const QRectF target(0.0, top, sources[i].width(), sources[i].height());
      views[i]->scene()->render(&painter, target, sources[i]);
      top += std::ceil(sources[i].height());
    }
  };
  if (suffix == QLatin1String("png")) {
    QPixmap pixmap(total * kExportScale);
    pixmap.setDevicePixelRatio(kExportScale);
    pixmap.fill(Qt::white);
    QPainter painter(&pixmap);
    paint(painter);
    painter.end();
    return pixmap.save(path, "PNG");
  }
  QSvgGenerator generator;
  generator.setFileName(path);
  generator.setSize(total);
  generator.setViewBox(QRect(QPoint(0, 0), total));
  generator.setTitle(QStringLiteral("Puttkin chart"));
  QPainter painter;
  if (!painter.begin(&generator)) return false;
  paint(painter);
  return painter.end();
}

}  // namespace puttkin::ui
