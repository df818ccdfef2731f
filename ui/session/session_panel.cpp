#include "ui/session/session_panel.h"

#include <QHeaderView>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

#include "core/estimation/pipeline.h"
#include "ui/session/session_document.h"

namespace puttkin::ui {
namespace {

constexpr int kNameColumn = 0;
constexpr int kStatusColumn = 1;
constexpr int kFirstRmseColumn = 2;

QString fileLabel(const std::filesystem::path& path) {
  return QString::fromStdString(path.filename().string());
}

}  // namespace

SessionPanel::SessionPanel(const SessionDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  tree_ = new QTreeWidget(this);
  tree_->setObjectName(QStringLiteral("sessionTree"));
  tree_->setRootIsDecorated(true);
  tree_->setUniformRowHeights(true);
  tree_->setSelectionMode(QAbstractItemView::SingleSelection);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tree_);

  connect(document_, &SessionDocument::sessionReplaced, this, &SessionPanel::rebuild);
  connect(document_, &SessionDocument::structureChanged, this, &SessionPanel::rebuild);
  connect(document_, &SessionDocument::modelChanged, this, &SessionPanel::rebuild);
  connect(document_, &SessionDocument::trialChanged, this, &SessionPanel::refreshTrial);
  connect(tree_, &QTreeWidget::currentItemChanged, this,
          [this] { emit currentTrialChanged(currentTrial()); });
  rebuild();
}

void SessionPanel::setShownPipeline(const QString& pipeline) {
  shownPipeline_ = pipeline;
  rebuild();
}

int SessionPanel::currentTrial() const {
  QTreeWidgetItem* item = tree_->currentItem();
  if (item == nullptr) return -1;
  if (item->parent() != nullptr) item = item->parent();
  return tree_->indexOfTopLevelItem(item);
}

void SessionPanel::setCurrentTrial(int trial) {
  if (trial >= 0 && trial < tree_->topLevelItemCount()) {
    tree_->setCurrentItem(tree_->topLevelItem(trial));
  }
}

void SessionPanel::setRunning(int trial, bool running) {
  const int previous = runningTrial_;
  runningTrial_ = running ? trial : -1;
  if (previous >= 0) refreshTrial(previous);
  if (trial >= 0) refreshTrial(trial);
}

QString SessionPanel::statusText(int trial) const {
  QTreeWidgetItem* item = tree_->topLevelItem(trial);
  return item == nullptr ? QString() : item->text(kStatusColumn);
}

void SessionPanel::rebuild() {
  const int selected = std::max(currentTrial(), 0);
  const QSignalBlocker blocker(tree_);
  tree_->clear();
  QStringList headers{tr("Trial"), tr("Status")};
  for (const model::Sensor& sensor : document_->model().sensors) {
    headers << tr("%1 (mm)").arg(QString::fromStdString(sensor.name));
  }
  tree_->setHeaderLabels(headers);
  tree_->setHeaderHidden(false);
  tree_->headerItem()->setToolTip(
      kFirstRmseColumn,
      tr("Swing-phase position RMSE of the %1 pipeline against the markers").arg(shownPipeline_));
  const io::Session& session = document_->session();
  for (const io::SessionTrial& trial : session.trials) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setText(kNameColumn, QString::fromStdString(trial.name));
    for (const auto& [sensor, file] : trial.imuFiles) {
      auto* child = new QTreeWidgetItem(item);
      child->setText(kNameColumn,
                     QString::fromStdString(sensor) + QStringLiteral(": ") + fileLabel(file));
      child->setToolTip(kNameColumn, QString::fromStdString(session.resolve(file).string()));
    }
    if (!trial.markerFile.empty()) {
      auto* child = new QTreeWidgetItem(item);
      child->setText(kNameColumn, tr("markers: %1").arg(fileLabel(trial.markerFile)));
      child->setToolTip(kNameColumn,
                        QString::fromStdString(session.resolve(trial.markerFile).string()));
    }
  }
  for (int t = 0; t < tree_->topLevelItemCount(); ++t) refreshTrial(t);
  tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  if (tree_->topLevelItemCount() > 0) {
    tree_->setCurrentItem(tree_->topLevelItem(std::min(selected, tree_->topLevelItemCount() - 1)));
  }
  emit currentTrialChanged(currentTrial());
}

void SessionPanel::refreshTrial(int trial) {
  QTreeWidgetItem* item = tree_->topLevelItem(trial);
  if (item == nullptr || trial >= static_cast<int>(document_->trialCount())) return;
  const TrialState& state = document_->trials()[static_cast<std::size_t>(trial)];
  QString status;
  if (trial == runningTrial_) {
    status = tr("running…");
  } else if (!state.error.isEmpty()) {
    status = tr("failed");
  } else if (!state.analysis) {
    status = tr("not run");
  } else {
    status = state.stale ? tr("stale") : tr("done");
  }
  item->setText(kStatusColumn, status);
  item->setToolTip(kStatusColumn, state.error.isEmpty()
                                      ? tr("stale: results from other settings or model")
                                      : state.error);
  item->setForeground(kStatusColumn, !state.error.isEmpty() ? QBrush(Qt::red)
                                     : state.stale          ? QBrush(Qt::darkYellow)
                                                            : QBrush());
  const std::size_t sensorCount = document_->model().sensors.size();
  for (std::size_t s = 0; s < sensorCount; ++s) {
    QString text = QStringLiteral("–");
    if (state.analysis) {
      const auto& pipelines = state.analysis->pipelines;
      for (std::size_t p = 0; p < pipelines.size(); ++p) {
        if (QString::fromStdString(pipelines[p].pipeline) != shownPipeline_) continue;
        if (p < state.analysis->validations.size() &&
            s < state.analysis->validations[p].sensors.size()) {
          const double rmse_m = state.analysis->validations[p].sensors[s].metrics.window.position_m;
          text = QString::number(rmse_m * 1000.0, 'f', 1);
        }
      }
    }
    item->setText(kFirstRmseColumn + static_cast<int>(s), text);
    item->setTextAlignment(kFirstRmseColumn + static_cast<int>(s),
                           Qt::AlignRight | Qt::AlignVCenter);
  }
}

}  // namespace puttkin::ui
