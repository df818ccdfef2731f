#pragma once
// The one wrapper of Qt Charts that every plot of the workstation goes through: a QChartView
// with the interactions and the export the trial and session plots share. GUI thread only.

#include <QString>
#include <QVector>
#include <QtCharts/QChartGlobal>
#include <QtCharts/QChartView>

#include <limits>

class QGraphicsLineItem;

QT_CHARTS_BEGIN_NAMESPACE
class QValueAxis;
QT_CHARTS_END_NAMESPACE

namespace puttkin::ui {

/// A chart whose first horizontal axis is a QValueAxis is read as a chart over time (s) and
/// gets every interaction below; any other (a bar chart over categories) gets only the legend
/// toggles and the export.
///  - wheel: zooms the time axis about the pointer; Ctrl + wheel the value axis;
///  - left press or drag in the plot area: puts the time cursor there and emits cursorMoved;
///  - middle-button drag, or Shift + left drag: pans in time;
///  - double-click or Ctrl+0: back to the home ranges (setHomeTimeRange, setHomeValueRange);
///  - left drag of a time handle (setTimeHandles; the pointer becomes a horizontal-resize
///    arrow within a few pixels of one): moves it, emits timeHandleMoved on release; Esc
///    during the drag puts it back;
///  - click on a legend marker: shows or hides its series, and every series of the chart with
///    the same name (a band drawn as two series shows one marker; the later ones of a name
///    have their markers hidden).
/// Animations are off: a redraw must never lag the cursor.
class ChartView : public QtCharts::QChartView {
  Q_OBJECT
 public:
  /// Takes ownership of `chart`.
  explicit ChartView(QtCharts::QChart* chart, QWidget* parent = nullptr);
  ~ChartView() override;

  /// The time range shown unzoomed, s (begin_s < end_s, else ignored), also shown at once.
  /// Zoom and pan stay within it. Does not emit timeRangeChanged.
  void setHomeTimeRange(double begin_s, double end_s);
  /// Shows [begin_s, end_s] of time, clipped to the home range, without emitting
  /// timeRangeChanged (for views that follow another's zoom).
  void setTimeRange(double begin_s, double end_s);
  /// Back to the home ranges; emits timeRangeChanged.
  void resetZoom();
  /// Shows [low, high] on the first vertical QValueAxis, widened to round tick steps, and
  /// makes that its home (where Ctrl+0 returns). Ignored unless low <= high, both finite; a
  /// single value gets a range around it.
  void setHomeValueRange(double low, double high);

  /// Moves the cursor line to time_s (NaN hides it) without emitting cursorMoved.
  void setCursorTime(double time_s);
  /// NaN when the cursor is hidden.
  double cursorTime_s() const { return cursorTime_s_; }

  /// Shows or hides every series named `name` without emitting seriesVisibilityToggled; a
  /// hidden series keeps its legend marker, dimmed, so that it can be shown again.
  void setSeriesVisible(const QString& name, bool visible);

  /// A draggable vertical line at a time (a phase boundary): its name (shown as the
  /// tooltip) and time, s.
  struct TimeHandle {
    QString name;
    double time_s = 0.0;
  };
  /// Replaces the time handles (empty: none). Index i of timeHandleMoved is handles[i].
  void setTimeHandles(const QVector<TimeHandle>& handles);
  /// The handles' times as shown, s (a dragged handle where it is being dragged).
  QVector<double> timeHandleTimes() const;
  /// The viewport position of time_s at the plot area's vertical middle (where a user
  /// would grab a line at that time).
  QPoint viewportPositionOf(double time_s) const;

  /// Call after adding or removing series: connects the legend markers to the toggles and
  /// hides the markers of repeated names.
  void connectLegendMarkers();

  /// Keeps the plot areas of `views` (a stack of charts over one time axis) left-aligned, so
  /// that one time is one x on all of them: whenever a layout changes, the charts with
  /// narrower value labels get a wider left margin.
  static void alignPlotAreas(const QVector<ChartView*>& views);
  /// One alignment pass of `views` now, their layouts brought up to date first (an export
  /// of charts never shown cannot wait for the event loop).
  static void alignPlotAreasNow(const QVector<ChartView*>& views);
  /// When `views` are stacked in one vertical box layout: stretch factors that give their plot
  /// areas one height whatever each one's title and legend take (alignPlotAreas calls it
  /// 150 ms after a layout change).
  static void equalisePlotHeights(const QVector<ChartView*>& views);

 signals:
  /// The user put the cursor at time_s (s).
  void cursorMoved(double time_s);
  /// The user zoomed or panned to [begin_s, end_s] (s).
  void timeRangeChanged(double begin_s, double end_s);
  /// The user showed or hid the series named `name` with its legend marker.
  void seriesVisibilityToggled(const QString& name, bool visible);
  /// The user dragged time handle `index` to time_s (s, within the home range) and let go.
  void timeHandleMoved(int index, double time_s);

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  /// Takes Esc from the window's shortcuts (Cancel run) while a handle is dragged.
  bool event(QEvent* event) override;

 private:
  enum class Drag { None, Cursor, Pan, Handle };

  QtCharts::QValueAxis* timeAxis() const;
  QtCharts::QValueAxis* valueAxis() const;
  void zoomValues(double notches, const QPoint& viewportPosition);
  /// The time under a viewport position, s; NaN off the plot area's width or without a time
  /// axis. With `clamp`, positions beside the plot area give its edge times.
  double timeAt(const QPoint& viewportPosition, bool clamp) const;
  bool inPlotArea(const QPoint& viewportPosition) const;
  /// Applies [begin_s, end_s], clipped to the home range; true when it changed the axis.
  bool applyTimeRange(double begin_s, double end_s);
  /// Places the cursor line and the handle lines at their times on the current range.
  void updateTimeLines();
  /// The handle within grabbing distance of a viewport position, -1 when none.
  int handleAt(const QPoint& viewportPosition) const;
  /// Ends a handle drag: emits timeHandleMoved when `commit`, else puts the handle back.
  void finishHandleDrag(bool commit);
  /// Round tick steps for the current ranges and plot size (few enough not to be elided).
  void updateTickSteps();
  void toggleSeriesOfMarker();

  QGraphicsLineItem* cursorLine_ = nullptr;
  QVector<TimeHandle> handles_;
  QVector<QGraphicsLineItem*> handleLines_;
  int draggedHandle_ = -1;
  double draggedFrom_s_ = 0.0;  ///< where the dragged handle was when the drag began
  double cursorTime_s_ = std::numeric_limits<double>::quiet_NaN();
  double homeBegin_s_ = 0.0;
  double homeEnd_s_ = 0.0;
  bool hasHome_ = false;
  double homeLow_ = 0.0;
  double homeHigh_ = 1.0;
  bool hasValueHome_ = false;
  int alignmentPadding_px_ = 0;  ///< added to the chart's left margin by alignPlotAreas
  Drag drag_ = Drag::None;
  QPoint lastDragPosition_;
};

/// Renders `views` stacked top to bottom, each at its current size (a view that is not shown
/// at a default size of 900 x 360), into `path`: a PNG at twice the pixel size when the suffix
/// is .png, a vector SVG when it is .svg (case-insensitive). Returns false for any other
/// suffix, no views, or a file that cannot be written.
bool exportChartViews(const QVector<ChartView*>& views, const QString& path);

}  // namespace puttkin::ui
