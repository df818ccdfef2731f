#pragma once
// The plots of a session's trials side by side (the thesis' Figures 5.1/5.2 and Tables
// 5.1-5.3): a bar chart of one RMSE per trial, one bar set per pipeline, for the sensor,
// metric and phase chosen above it; and under it the table of every RMSE's mean ± standard
// deviation and median over the trials, as core's analysis::rmseTable() computes them.
// Ctrl+C or the context menu's "Copy" copies the selected cells (the whole table when none
// is selected) as tab-separated text.
//
// Threads: GUI thread only. The analyses are immutable snapshots shared with whoever made
// them.

#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

#include "core/analysis/trial_analysis.h"

class QComboBox;
class QTableWidget;

namespace puttkin::ui {

class ChartView;

class SessionPlots : public QWidget {
  Q_OBJECT
 public:
  explicit SessionPlots(QWidget* parent = nullptr);
  ~SessionPlots() override;

  /// Shows `trials` (nullptr entries ignored). A trial without validated results (no
  /// markers, or no pipeline run) has no RMSE and no bar; the table's runtime rows still
  /// count it. A pipeline a trial did not run, or whose validation failed, has no bar there
  /// (one of height 0). The sensor, metric and phase chosen are kept when still offered.
  void setTrials(std::vector<std::shared_ptr<const analysis::TrialAnalysis>> trials);
  /// Writes the bar chart as .png (twice the pixels shown) or .svg by the suffix of `path`.
  /// False for another suffix or a write failure.
  bool exportChart(const QString& path);
  /// The whole table as tab-separated lines, the header first, each line ended by "\n".
  QString tableText() const;

  /// Bar sets (one per pipeline) and categories (one per trial with results) of the chart.
  int barSetCount() const;
  int categoryCount() const;

 private:
  void updateSensors();
  void drawBars();
  void fillTable();
  void copySelection() const;
  /// The selected cells as tab-separated lines (rows and columns of their bounding box,
  /// unselected cells in it empty); the whole table with its header when none is selected.
  QString selectionText() const;

  QComboBox* sensorCombo_ = nullptr;
  QComboBox* metricCombo_ = nullptr;
  QComboBox* phaseCombo_ = nullptr;
  ChartView* chartView_ = nullptr;
  QTableWidget* table_ = nullptr;
  std::vector<std::shared_ptr<const analysis::TrialAnalysis>> trials_;
};

}  // namespace puttkin::ui
