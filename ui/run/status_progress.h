#pragma once
// The status bar's view of work in a worker (a run of the pipelines, the report's export): a
// label and a determinate bar, shown while any such work goes. Both keep a fixed size: a
// widget whose size may change asks its layout to redo the status bar, and the window with
// its docked charts, on every progress report (about 30 ms on the GUI thread each time).
// Determinate, never the busy indicator: that repaints (and, with the OpenGL view in the
// window, recomposes the window) at animation rate. GUI thread only.

#include <QObject>
#include <QString>

class QLabel;
class QProgressBar;
class QStatusBar;

namespace puttkin::ui {

class StatusProgress : public QObject {
  Q_OBJECT
 public:
  /// Adds the label and the (hidden) bar to `statusBar` as permanent widgets.
  explicit StatusProgress(QStatusBar* statusBar);

  /// A work starts: the bar shows 0 of `steps` (>= 0), the label `text`.
  void begin(int steps, const QString& text);
  /// The bar at `done` of `steps`; the label keeps its text.
  void setProgress(int done, int steps);
  void setText(const QString& text);
  /// A work ended: the label says `text`; the bar hides when no other work still goes.
  void end(const QString& text);
  /// A transient message in the status bar for `timeout_ms`.
  void notify(const QString& text, int timeout_ms);

 private:
  QStatusBar* statusBar_;
  QLabel* label_;
  QProgressBar* bar_;
  int running_ = 0;  ///< works begun and not ended
};

}  // namespace puttkin::ui
