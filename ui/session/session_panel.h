#pragma once
// The session panel: one row per trial (status, the swing position RMSE of the shown pipeline
// per sensor, in mm), its files as child rows. Reads the SessionDocument; edits nothing.

#include <QString>
#include <QWidget>

class QTreeWidget;
class QTreeWidgetItem;

namespace puttkin::ui {

class SessionDocument;

class SessionPanel : public QWidget {
  Q_OBJECT
 public:
  SessionPanel(const SessionDocument* document, QWidget* parent = nullptr);

  /// The pipeline whose RMSE the rows show (default "proposed").
  void setShownPipeline(const QString& pipeline);
  /// -1 when no trial is selected.
  int currentTrial() const;
  void setCurrentTrial(int trial);
  /// Marks a trial as running (or not) in its status column.
  void setRunning(int trial, bool running);
  /// The status text of a trial row, as shown (for tests and the log).
  QString statusText(int trial) const;

 signals:
  void currentTrialChanged(int trial);

 private:
  void rebuild();
  void refreshTrial(int trial);

  const SessionDocument* document_;
  QTreeWidget* tree_ = nullptr;
  QString shownPipeline_ = QStringLiteral("proposed");
  int runningTrial_ = -1;
};

}  // namespace puttkin::ui
