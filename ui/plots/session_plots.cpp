#include "ui/plots/session_plots.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/analysis/session_table.h"
#include "ui/common/plot_style.h"
#include "ui/plots/chart_view.h"

QT_CHARTS_USE_NAMESPACE

namespace puttkin::ui {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Metric { Position, Orientation, Velocity };
enum class Phase { Swing, WholeTrial };

// Above this many trials the names are tilted so that they do not run into each other.
constexpr int kUprightCategoryLimit = 8;

/// The RMSE the chart shows, in the unit of its axis title (m, deg, m/s).
double rmseOf(const validation::ValidationMetrics& metrics, Metric metric, Phase phase) {
  const validation::RmsErrors& errors = phase == Phase::Swing ? metrics.window : metrics.wholeTrial;
  switch (metric) {
    case Metric::Position: return errors.position_m;
    case Metric::Orientation: return errors.orientation_deg();
    case Metric::Velocity: return errors.velocity_m_s;
  }
  return kNaN;
}

/// A trial with a validation for each of its pipelines: the only ones with an RMSE.
bool hasResults(const analysis::TrialAnalysis* trial) {
  return trial && !trial->pipelines.empty() && trial->validations.size() == trial->pipelines.size();
}

/// The table's names as people read them; unknown names as they are.
QString readableMetric(const std::string& metric) {
  if (metric == "orientation_deg") return QObject::tr("orientation (deg)");
  if (metric == "position_m") return QObject::tr("position (m)");
  if (metric == "velocity_m_s") return QObject::tr("velocity (m/s)");
  if (metric == "runtime_s") return QObject::tr("runtime (s)");
  return QString::fromStdString(metric);
}

QString readablePhase(const std::string& phase) {
  if (phase == "trial") return QObject::tr("whole trial");
  return QString::fromStdString(phase);
}

int columnOf(const io::CsvTable& table, const char* name) {
  const auto found = std::find(table.header.begin(), table.header.end(), name);
  return found == table.header.end() ? -1 : static_cast<int>(found - table.header.begin());
}

}  // namespace

SessionPlots::SessionPlots(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);

  auto* choices = new QHBoxLayout;
  sensorCombo_ = new QComboBox;
  metricCombo_ = new QComboBox;
  metricCombo_->addItem(tr("position (m)"), static_cast<int>(Metric::Position));
  metricCombo_->addItem(tr("orientation (deg)"), static_cast<int>(Metric::Orientation));
  metricCombo_->addItem(tr("velocity (m/s)"), static_cast<int>(Metric::Velocity));
  phaseCombo_ = new QComboBox;
  phaseCombo_->addItem(tr("swing"), static_cast<int>(Phase::Swing));
  phaseCombo_->addItem(tr("whole trial"), static_cast<int>(Phase::WholeTrial));
  const std::pair<QString, QComboBox*> labelled[] = {
      {tr("Sensor:"), sensorCombo_}, {tr("Metric:"), metricCombo_}, {tr("Phase:"), phaseCombo_}};
  for (const auto& [text, combo] : labelled) {
    auto* label = new QLabel(text);
    label->setBuddy(combo);
    choices->addWidget(label);
    choices->addWidget(combo);
    connect(combo, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { drawBars(); });
  }
  choices->addStretch(1);
  layout->addLayout(choices);

  auto* chart = new QChart;
  chart->setBackgroundRoundness(0);
  chart->legend()->setAlignment(Qt::AlignTop);
  chartView_ = new ChartView(chart);
  chartView_->setMinimumHeight(280);

  table_ = new QTableWidget;
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->verticalHeader()->hide();
  auto* copy = new QAction(tr("Copy"), table_);
  copy->setShortcut(QKeySequence::Copy);
  copy->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(copy, &QAction::triggered, this, [this] { copySelection(); });
  table_->addAction(copy);
  table_->setContextMenuPolicy(Qt::ActionsContextMenu);

  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(chartView_);
  splitter->addWidget(table_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  // Before the first show the sizes are shares: three fifths to the chart, two to the table.
  splitter->setSizes({3000, 2000});
  layout->addWidget(splitter, 1);

  fillTable();
  drawBars();
}

SessionPlots::~SessionPlots() = default;

void SessionPlots::setTrials(std::vector<std::shared_ptr<const analysis::TrialAnalysis>> trials) {
  trials_.clear();
  for (auto& trial : trials) {
    if (trial) trials_.push_back(std::move(trial));
  }
  updateSensors();
  fillTable();
  drawBars();
}

void SessionPlots::updateSensors() {
  const QSignalBlocker blocker(sensorCombo_);
  const QString previous = sensorCombo_->currentText();
  sensorCombo_->clear();
  for (const auto& trial : trials_) {
    if (!hasResults(trial.get())) continue;
    for (const model::Sensor& sensor : trial->input.model.sensors) {
      const QString name = QString::fromStdString(sensor.name);
      if (sensorCombo_->findText(name) < 0) sensorCombo_->addItem(name);
    }
  }
  sensorCombo_->setCurrentIndex(std::max(0, sensorCombo_->findText(previous)));
}

void SessionPlots::drawBars() {
  QChart* chart = chartView_->chart();
  chart->removeAllSeries();
  for (QAbstractAxis* axis : chart->axes()) {
    chart->removeAxis(axis);
    delete axis;
  }
  const auto metric = static_cast<Metric>(metricCombo_->currentData().toInt());
  const auto phase = static_cast<Phase>(phaseCombo_->currentData().toInt());
  const std::string sensor = sensorCombo_->currentText().toStdString();

  std::vector<const analysis::TrialAnalysis*> shown;
  std::vector<std::string> pipelines;  // in the order of the first trial that ran them
  for (const auto& trial : trials_) {
    if (!hasResults(trial.get())) continue;
    shown.push_back(trial.get());
    for (const estimation::PipelineResult& result : trial->pipelines) {
      if (std::find(pipelines.begin(), pipelines.end(), result.pipeline) == pipelines.end()) {
        pipelines.push_back(result.pipeline);
      }
    }
  }
  chart->setTitle(shown.empty()
                      ? tr("RMSE per trial: no trial with a marker reference")
                      : tr("RMSE per trial · %1 · %2")
                            .arg(sensorCombo_->currentText(), phaseCombo_->currentText()));
  if (shown.empty()) {
    chartView_->connectLegendMarkers();
    return;
  }

  QStringList categories;
  for (const analysis::TrialAnalysis* trial : shown) {
    // The category axis merges equal names; keep every trial its own bar group.
    QString name = QString::fromStdString(trial->trialName);
    const QString base = name;
    for (int copy = 2; categories.contains(name); ++copy)
      name = QStringLiteral("%1 (%2)").arg(base).arg(copy);
    categories << name;
  }

  auto* series = new QBarSeries;
  double highest = 0.0;
  for (std::size_t i = 0; i < pipelines.size(); ++i) {
    const QString name = QString::fromStdString(pipelines[i]);
    auto* set = new QBarSet(name);
    set->setColor(pipelineColour(name, static_cast<int>(i)));
    set->setBorderColor(pipelineColour(name, static_cast<int>(i)).darker(130));
    for (const analysis::TrialAnalysis* trial : shown) {
      double value = kNaN;
      for (std::size_t p = 0; p < trial->pipelines.size(); ++p) {
        if (trial->pipelines[p].pipeline != pipelines[i]) continue;
        for (const validation::SensorValidation& validated : trial->validations[p].sensors) {
          if (validated.sensor == sensor) value = rmseOf(validated.metrics, metric, phase);
        }
      }
      // A missing value (pipeline not run, alignment failed) must still take its place: Qt
      // Charts skips a NaN and shifts the later bars into the wrong trials. A height of 0
      // draws no bar, and no estimate has an RMSE of exactly 0.
      *set << (std::isfinite(value) ? value : 0.0);
      if (std::isfinite(value)) highest = std::max(highest, value);
    }
    series->append(set);
  }
  chart->addSeries(series);

  auto* trialAxis = new QBarCategoryAxis;
  trialAxis->append(categories);
  trialAxis->setTitleText(tr("trial"));
  if (categories.size() > kUprightCategoryLimit) trialAxis->setLabelsAngle(-60);
  chart->addAxis(trialAxis, Qt::AlignBottom);
  series->attachAxis(trialAxis);
  auto* valueAxis = new QValueAxis;
  valueAxis->setTitleText(tr("RMSE %1").arg(metricCombo_->currentText()));
  chart->addAxis(valueAxis, Qt::AlignLeft);
  series->attachAxis(valueAxis);
  chartView_->setHomeValueRange(0.0, highest > 0.0 ? 1.05 * highest : 1.0);
  chartView_->connectLegendMarkers();
}

void SessionPlots::fillTable() {
  std::vector<const analysis::TrialAnalysis*> trials;
  trials.reserve(trials_.size());
  for (const auto& trial : trials_) trials.push_back(trial.get());
  const io::CsvTable csv = analysis::rmseTable(trials);

  const QStringList header = {tr("pipeline"),   tr("sensor"), tr("metric"), tr("phase"),
                              tr("mean ± std"), tr("median"), tr("trials")};
  table_->clear();
  table_->setColumnCount(header.size());
  table_->setHorizontalHeaderLabels(header);
  table_->setRowCount(static_cast<int>(csv.rows.size()));
  const int pipeline = columnOf(csv, "pipeline");
  const int sensor = columnOf(csv, "sensor");
  const int metric = columnOf(csv, "metric");
  const int phase = columnOf(csv, "phase");
  const int mean = columnOf(csv, "mean");
  const int deviation = columnOf(csv, "std");
  const int median = columnOf(csv, "median");
  const int count = columnOf(csv, "trials");
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const std::vector<std::string>& row = csv.rows[r];
    const auto cell = [&row](int column) {
      return column < 0 ? std::string() : row[static_cast<std::size_t>(column)];
    };
    // The numbers as core formatted them: what is copied is what the CSV export holds.
    QString spread = QString::fromStdString(cell(mean));
    if (!cell(deviation).empty())
      spread += QStringLiteral(" ± ") + QString::fromStdString(cell(deviation));
    const QString cells[] = {QString::fromStdString(cell(pipeline)),
                             QString::fromStdString(cell(sensor)),
                             readableMetric(cell(metric)),
                             readablePhase(cell(phase)),
                             spread,
                             QString::fromStdString(cell(median)),
                             QString::fromStdString(cell(count))};
    for (int c = 0; c < header.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c >= 4) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(static_cast<int>(r), c, item);
    }
  }
  table_->resizeColumnsToContents();
}

QString SessionPlots::tableText() const {
  QString text;
  QStringList cells;
  for (int c = 0; c < table_->columnCount(); ++c) {
    const QTableWidgetItem* item = table_->horizontalHeaderItem(c);
    cells << (item ? item->text() : QString());
  }
  text += cells.join(QLatin1Char('\t')) + QLatin1Char('\n');
  for (int r = 0; r < table_->rowCount(); ++r) {
    cells.clear();
    for (int c = 0; c < table_->columnCount(); ++c) {
      const QTableWidgetItem* item = table_->item(r, c);
      cells << (item ? item->text() : QString());
    }
    text += cells.join(QLatin1Char('\t')) + QLatin1Char('\n');
  }
  return text;
}

QString SessionPlots::selectionText() const {
  const QModelIndexList selected = table_->selectionModel()->selectedIndexes();
  if (selected.isEmpty()) return tableText();
  int top = selected.front().row(), bottom = top;
  int left = selected.front().column(), right = left;
  for (const QModelIndex& index : selected) {
    top = std::min(top, index.row());
    bottom = std::max(bottom, index.row());
    left = std::min(left, index.column());
    right = std::max(right, index.column());
  }
  QString text;
  for (int r = top; r <= bottom; ++r) {
    QStringList cells;
    for (int c = left; c <= right; ++c) {
      const QTableWidgetItem* item = table_->item(r, c);
      cells << (item && item->isSelected() ? item->text() : QString());
    }
    text += cells.join(QLatin1Char('\t')) + QLatin1Char('\n');
  }
  return text;
}

void SessionPlots::copySelection() const {
  QApplication::clipboard()->setText(selectionText());
}

bool SessionPlots::exportChart(const QString& path) {
  return exportChartViews({chartView_}, path);
}

int SessionPlots::barSetCount() const {
  for (QAbstractSeries* series : chartView_->chart()->series()) {
    if (auto* bars = qobject_cast<QBarSeries*>(series)) return bars->count();
  }
  return 0;
}

int SessionPlots::categoryCount() const {
  for (QAbstractAxis* axis : chartView_->chart()->axes(Qt::Horizontal)) {
    if (auto* categories = qobject_cast<QBarCategoryAxis*>(axis)) return categories->count();
  }
  return 0;
}

}  // namespace puttkin::ui
