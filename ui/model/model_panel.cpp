#include "ui/model/model_panel.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QFont>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QStringList>
#include <QTableWidget>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtConcurrentRun>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "core/model/calibration.h"
#include "ui/session/snapshot_command.h"

namespace puttkin::ui {
namespace {

enum RowColumn {
  kLabelColumn = 0,
  kThetaColumn,
  kDColumn,
  kAColumn,
  kAlphaColumn,
  kRevoluteColumn,
  kFreeColumn,
  kRowColumnCount
};

std::optional<model::DhParameter> parameterOfColumn(int column) {
  switch (column) {
    case kThetaColumn: return model::DhParameter::Theta;
    case kDColumn: return model::DhParameter::D;
    case kAColumn: return model::DhParameter::A;
    case kAlphaColumn: return model::DhParameter::Alpha;
    default: return std::nullopt;
  }
}

int columnOfParameter(model::DhParameter parameter) {
  return kThetaColumn + static_cast<int>(parameter);
}

QColor errorColour() {
  return QColor(176, 0, 32);
}

/// The user's locale without group separators: "1500.000" reads back the same in a cell.
QLocale numberLocale() {
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  return locale;
}

/// Numbers as the user's locale writes them, which is also what the cell editor parses.
QString formatNumber(double value, int decimals) {
  if (!std::isfinite(value)) return QStringLiteral("\u2014");  // an em dash: no value
  return numberLocale().toString(value, 'f', decimals);
}

/// The user's locale first; a '.' decimal point as a fallback, since that is what people
/// paste from other tools.
std::optional<double> parseNumber(const QString& text) {
  const QString trimmed = text.trimmed();
  bool ok = false;
  double value = numberLocale().toDouble(trimmed, &ok);
  if (!ok) value = QLocale::c().toDouble(trimmed, &ok);
  if (!ok) return std::nullopt;
  return value;
}

constexpr int kDhDecimals = 3;        // 1 um and 0.001 deg: below what a calibration resolves
constexpr int kResidualDecimals = 2;  // 0.01 mm: well below the markers' noise

/// The item at (row, column), created when missing; updating items in place (rather than
/// replacing them) keeps the one being edited alive while its change is handled.
QTableWidgetItem* cellItem(QTableWidget* table, int row, int column) {
  QTableWidgetItem* item = table->item(row, column);
  if (item == nullptr) {
    item = new QTableWidgetItem;
    table->setItem(row, column, item);
  }
  return item;
}

void setReadOnlyCell(QTableWidget* table, int row, int column, const QString& text,
                     const QString& toolTip = {}) {
  QTableWidgetItem* item = cellItem(table, row, column);
  item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  item->setText(text);
  item->setToolTip(toolTip);
}

void setNumberCell(QTableWidget* table, int row, int column, const QString& text) {
  setReadOnlyCell(table, row, column, text);
  table->item(row, column)->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
}

QString freeList(const model::DhRow& row) {
  QStringList names;
  for (model::DhParameter parameter : model::kDhParameters) {
    if (row.isFree(parameter)) names << QString::fromUtf8(model::toString(parameter));
  }
  return names.join(QLatin1Char(','));
}

/// Makes the table never scroll vertically itself (the page does): compact rows, and
/// fitHeightToRows() after every change of its rows.
void prepareFullHeight(QTableWidget* table) {
  table->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + 8);
}

/// The height that shows every row, with room for a horizontal scroll bar in a narrow panel.
void fitHeightToRows(QTableWidget* table) {
  table->setFixedHeight(table->horizontalHeader()->sizeHint().height() +
                        table->verticalHeader()->length() + 2 * table->frameWidth() +
                        table->horizontalScrollBar()->sizeHint().height());
}

QTableWidget* makeResultTable(const QStringList& headers, QWidget* parent) {
  auto* table = new QTableWidget(0, headers.size(), parent);
  table->setHorizontalHeaderLabels(headers);
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setAlternatingRowColors(true);
  table->setWordWrap(false);
  return table;
}

}  // namespace

ModelPanel::ModelPanel(QUndoStack* undoStack, QWidget* parent)
    : QWidget(parent), undoStack_(undoStack) {
  buildLayout();
  connect(&watcher_, &QFutureWatcherBase::finished, this, &ModelPanel::onCalibrationFinished);
  refreshRowTable();
  refreshCalibrationControls();
}

ModelPanel::~ModelPanel() {
  if (job_ != nullptr) {
    // The worker posts its progress to this panel: it must be done before the panel goes.
    job_->cancel->requestCancel();
    watcher_.disconnect(this);
    watcher_.waitForFinished();
  }
}

void ModelPanel::buildLayout() {
  modelNameLabel_ = new QLabel(this);
  QFont bold = modelNameLabel_->font();
  bold.setBold(true);
  modelNameLabel_->setFont(bold);
  modelNameLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  rowTable_ = new QTableWidget(0, kRowColumnCount, this);
  rowTable_->setHorizontalHeaderLabels({tr("label"), tr("theta (deg)"), tr("d (mm)"), tr("a (mm)"),
                                        tr("alpha (deg)"), tr("revolute"), tr("free")});
  rowTable_->horizontalHeaderItem(kThetaColumn)
      ->setToolTip(tr("For a revolute row, the offset the joint variable is added to"));
  rowTable_->horizontalHeaderItem(kFreeColumn)
      ->setToolTip(tr("The values a calibration estimates (shown in bold)"));
  rowTable_->setSelectionBehavior(QAbstractItemView::SelectItems);
  rowTable_->setWordWrap(false);
  rowTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // Labels run long; a stretched label column would vanish in a narrow panel, so it gets a
  // bounded width (see setModel) that the user can drag, and the free list takes the rest.
  rowTable_->horizontalHeader()->setSectionResizeMode(kLabelColumn, QHeaderView::Interactive);
  rowTable_->horizontalHeader()->setStretchLastSection(true);
  rowTable_->setTextElideMode(Qt::ElideRight);
  rowTable_->setAlternatingRowColors(true);
  connect(rowTable_, &QTableWidget::itemChanged, this, &ModelPanel::onRowCellChanged);

  editErrorLabel_ = new QLabel(this);
  editErrorLabel_->setWordWrap(true);
  editErrorLabel_->setStyleSheet(QStringLiteral("color: %1;").arg(errorColour().name()));
  editErrorLabel_->hide();

  auto* calibrationBox = new QGroupBox(tr("Calibration"), this);
  captureLabel_ = new QLabel(calibrationBox);
  captureLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  chooseCaptureButton_ = new QPushButton(tr("Choose capture\u2026"), calibrationBox);
  connect(chooseCaptureButton_, &QPushButton::clicked, this, [this] { chooseStaticCapture(); });
  calibrateButton_ = new QPushButton(tr("Calibrate from static capture\u2026"), calibrationBox);
  connect(calibrateButton_, &QPushButton::clicked, this, &ModelPanel::calibrate);
  busyBar_ = new QProgressBar(calibrationBox);
  busyBar_->setRange(0, 0);  // busy: the number of iterations is not known in advance
  busyBar_->setTextVisible(false);
  cancelButton_ = new QPushButton(tr("Cancel"), calibrationBox);
  connect(cancelButton_, &QPushButton::clicked, this, &ModelPanel::cancelCalibration);
  calibrationStatusLabel_ = new QLabel(calibrationBox);
  calibrationStatusLabel_->setWordWrap(true);
  calibrationStatusLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  resultBox_ = new QWidget(calibrationBox);
  resultSummaryLabel_ = new QLabel(resultBox_);
  resultSummaryLabel_->setWordWrap(true);
  parameterTable_ = makeResultTable({tr("parameter"), tr("row"), tr("nominal"), tr("fitted"),
                                     tr("change"), tr("\u00b1 sigma"), tr("unit")},
                                    resultBox_);
  parameterTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  parameterTable_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  parameterTable_->setTextElideMode(Qt::ElideRight);
  markerTable_ = makeResultTable(
      {tr("marker"), tr("residual (mm)"), tr("spread (mm)"), tr("frames")}, resultBox_);
  markerTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  markerTable_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  notesLabel_ = new QLabel(resultBox_);
  notesLabel_->setWordWrap(true);
  notesLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  acceptButton_ = new QPushButton(tr("Accept"), resultBox_);
  acceptButton_->setToolTip(tr("Use the calibrated model (one undo step)"));
  connect(acceptButton_, &QPushButton::clicked, this, &ModelPanel::acceptCalibration);
  revertButton_ = new QPushButton(tr("Revert"), resultBox_);
  revertButton_->setToolTip(tr("Discard the calibration and keep the model as it is"));
  connect(revertButton_, &QPushButton::clicked, this, &ModelPanel::revertCalibration);

  auto* decisionRow = new QHBoxLayout;
  decisionRow->addStretch(1);
  decisionRow->addWidget(revertButton_);
  decisionRow->addWidget(acceptButton_);

  auto* resultLayout = new QVBoxLayout(resultBox_);
  resultLayout->setContentsMargins(0, 0, 0, 0);
  resultLayout->addWidget(resultSummaryLabel_);
  resultLayout->addWidget(parameterTable_);
  resultLayout->addWidget(markerTable_);
  resultLayout->addWidget(notesLabel_);
  resultLayout->addLayout(decisionRow);

  auto* captureRow = new QHBoxLayout;
  captureRow->addWidget(captureLabel_, 1);
  captureRow->addWidget(chooseCaptureButton_);
  auto* runRow = new QHBoxLayout;
  runRow->addWidget(calibrateButton_);
  runRow->addWidget(busyBar_, 1);
  runRow->addWidget(cancelButton_);
  runRow->addStretch(0);

  auto* calibrationLayout = new QVBoxLayout(calibrationBox);
  calibrationLayout->addLayout(captureRow);
  calibrationLayout->addLayout(runRow);
  calibrationLayout->addWidget(calibrationStatusLabel_);
  calibrationLayout->addWidget(resultBox_);

  // One page that scrolls as a whole: every table shows all its rows (ten DH rows, a dozen
  // parameters, a few dozen markers), which reads better than three small scrolling tables.
  for (QTableWidget* table : {rowTable_, parameterTable_, markerTable_}) prepareFullHeight(table);
  auto* page = new QWidget;
  auto* pageLayout = new QVBoxLayout(page);
  pageLayout->addWidget(modelNameLabel_);
  pageLayout->addWidget(rowTable_);
  pageLayout->addWidget(editErrorLabel_);
  pageLayout->addWidget(calibrationBox);
  pageLayout->addStretch(1);
  auto* scrollArea = new QScrollArea(this);
  scrollArea->setWidgetResizable(true);
  scrollArea->setFrameShape(QFrame::NoFrame);
  scrollArea->setWidget(page);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(scrollArea);
}

void ModelPanel::setModel(const model::PutterModel& model) {
  model::requireValid(model);
  applyModel(model);
  constexpr int kMaxLabelWidth_px = 220;
  rowTable_->resizeColumnToContents(kLabelColumn);
  rowTable_->setColumnWidth(kLabelColumn,
                            std::min(rowTable_->columnWidth(kLabelColumn), kMaxLabelWidth_px));
}

void ModelPanel::applyModel(const model::PutterModel& model) {
  model_ = model;
  ++modelRevision_;
  clearEditError();
  // A running fit started from the old model and a result on show describes it: neither
  // may be accepted into this one.
  if (job_ != nullptr) job_->cancel->requestCancel();
  if (shown_.has_value() && !acceptingCalibration_) {
    const bool wasPending = !shown_->accepted;
    clearShownCalibration();
    if (wasPending) emit message(tr("Calibration result discarded: the model changed."));
  }
  refreshRowTable();
  refreshCalibrationControls();
  emit modelChanged(model_);
}

void ModelPanel::replaceModel(const model::PutterModel& model, const QString& what) {
  model::requireValid(model);
  pushModelCommand(what, model);
}

void ModelPanel::pushModelCommand(const QString& text, const model::PutterModel& after) {
  if (undoStack_.isNull()) {
    applyModel(after);
    return;
  }
  const QPointer<ModelPanel> panel(this);
  auto apply = [panel](const model::PutterModel& model) {
    if (!panel.isNull()) panel->applyModel(model);
  };
  // A few kB a step; runs redo() when pushed.
  undoStack_->push(new SnapshotCommand<model::PutterModel>(text, model_, after, std::move(apply)));
}

void ModelPanel::refreshRowTable() {
  // Filling the cells must not read as the user editing them.
  const QSignalBlocker blocker(rowTable_);
  modelNameLabel_->setText(model_.name.empty() ? tr("(unnamed model)")
                                               : QString::fromStdString(model_.name));
  rowTable_->setRowCount(static_cast<int>(model_.rows.size()));
  for (std::size_t i = 0; i < model_.rows.size(); ++i) {
    const model::DhRow& row = model_.rows[i];
    const int tableRow = static_cast<int>(i);
    const QString label = QString::fromStdString(row.label);
    setReadOnlyCell(rowTable_, tableRow, kLabelColumn, label, label);
    for (model::DhParameter parameter : model::kDhParameters) {
      const int column = columnOfParameter(parameter);
      QTableWidgetItem* item = cellItem(rowTable_, tableRow, column);
      item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      item->setText(
          formatNumber(model::toDisplayUnits(parameter, row.values[parameter]), kDhDecimals));
      QFont font = item->font();
      font.setBold(row.isFree(parameter));
      item->setFont(font);
      const QString name = QString::fromStdString(model::DhParameterRef{i, parameter}.name());
      item->setToolTip(row.isFree(parameter) ? tr("%1: free, estimated by a calibration").arg(name)
                                             : tr("%1: fixed").arg(name));
    }
    setReadOnlyCell(rowTable_, tableRow, kRevoluteColumn, row.revolute ? tr("yes") : QString());
    setReadOnlyCell(rowTable_, tableRow, kFreeColumn, freeList(row));
  }
  fitHeightToRows(rowTable_);
}

void ModelPanel::onRowCellChanged(QTableWidgetItem* item) {
  const std::optional<model::DhParameter> parameter = parameterOfColumn(item->column());
  if (!parameter) return;  // only the four values are editable
  const int row = item->row();
  const std::optional<double> value = parseNumber(item->text());
  if (!value) {
    refuseEdit(tr("Edit refused: '%1' is not a number.").arg(item->text()));
    return;
  }
  setRowValue(row, *parameter, *value);
}

bool ModelPanel::setRowValue(int row, model::DhParameter parameter, double displayValue) {
  if (row < 0 || static_cast<std::size_t>(row) >= model_.rows.size()) {
    refuseEdit(tr("Edit refused: the model has no row %1.").arg(row + 1));
    return false;
  }
  if (job_ != nullptr) {
    refuseEdit(tr("Edit refused: the model cannot change while it is being calibrated."));
    return false;
  }
  const auto rowIndex = static_cast<std::size_t>(row);
  // core converts SI to display units; its factor for 1 SI unit converts back.
  const double siValue = displayValue / model::toDisplayUnits(parameter, 1.0);
  model::PutterModel edited = model_;
  double& slot = edited.rows[rowIndex].values[parameter];
  if (slot == siValue) {
    clearEditError();
    refreshRowTable();  // the cell may hold the same number written differently
    return true;
  }
  slot = siValue;
  if (const std::optional<std::string> problem = model::findProblem(edited)) {
    refuseEdit(tr("Edit refused: %1.").arg(QString::fromStdString(*problem)));
    return false;
  }
  const QString name = QString::fromStdString(model::DhParameterRef{rowIndex, parameter}.name());
  const QString text = tr("Set %1 to %2 %3")
                           .arg(name, formatNumber(displayValue, kDhDecimals),
                                QString::fromUtf8(model::displayUnit(parameter)));
  pushModelCommand(text, edited);
  emit message(text);
  return true;
}

void ModelPanel::refuseEdit(const QString& reason) {
  editErrorLabel_->setText(reason);
  editErrorLabel_->show();
  refreshRowTable();  // puts the refused cell back to the model's value
  emit message(reason);
}

void ModelPanel::clearEditError() {
  editErrorLabel_->clear();
  editErrorLabel_->hide();
}

void ModelPanel::setStaticCapture(const QString& path) {
  capturePath_ = path;
  refreshCalibrationControls();
}

bool ModelPanel::chooseStaticCapture() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Static capture of the putter"), QFileInfo(capturePath_).path(),
      tr("Marker captures (*.csv *.c3d);;All files (*)"));
  if (path.isEmpty()) return false;
  setStaticCapture(path);
  return true;
}

void ModelPanel::calibrate() {
  if (job_ != nullptr) return;
  if (model_.rows.empty()) {
    emit message(tr("No model to calibrate."));
    return;
  }
  if (capturePath_.isEmpty() && !chooseStaticCapture()) return;
  clearShownCalibration();  // a new run replaces a pending or an accepted result on show

  job_ = std::make_unique<CalibrationJob>();
  job_->cancel = std::make_shared<CancelToken>();
  job_->modelRevision = modelRevision_;
  const std::shared_ptr<const CancelToken> cancel = job_->cancel;
  // The worker reaches the panel only through queued calls; the destructor waits for it, so
  // `this` outlives every call it posts.
  const CalibrationProgress progress = [this, cancel](int iteration) {
    QMetaObject::invokeMethod(
        this, [this, iteration] { onCalibrationProgress(iteration); }, Qt::QueuedConnection);
    return !cancel->cancelRequested();
  };
  const model::PutterModel nominal = model_;
  const QString path = capturePath_;
  watcher_.setFuture(QtConcurrent::run([nominal, path, progress] {
    return std::make_shared<const StaticCalibrationOutcome>(
        runStaticCalibration(nominal, path, progress));
  }));

  calibrationStatusLabel_->setStyleSheet(QString());
  calibrationStatusLabel_->setText(tr("Reading %1\u2026").arg(QFileInfo(path).fileName()));
  emit message(tr("Calibrating '%1' from %2").arg(QString::fromStdString(model_.name), path));
  refreshCalibrationControls();
}

void ModelPanel::cancelCalibration() {
  if (job_ == nullptr) return;
  job_->cancel->requestCancel();
  calibrationStatusLabel_->setText(tr("Cancelling\u2026"));
  refreshCalibrationControls();
}

void ModelPanel::onCalibrationProgress(int iteration) {
  if (job_ == nullptr || job_->cancel->cancelRequested()) return;
  calibrationStatusLabel_->setText(iteration == 0 ? tr("Fitting\u2026")
                                                  : tr("Fitting: iteration %1").arg(iteration));
}

void ModelPanel::onCalibrationFinished() {
  const std::shared_ptr<const StaticCalibrationOutcome> outcome = watcher_.result();
  const std::unique_ptr<CalibrationJob> job = std::move(job_);
  clearEditError();  // a refusal "while it is being calibrated" no longer holds
  refreshCalibrationControls();
  const auto finishWithout = [this](const QString& text, bool isError) {
    calibrationStatusLabel_->setStyleSheet(
        isError ? QStringLiteral("color: %1;").arg(errorColour().name()) : QString());
    calibrationStatusLabel_->setText(
        isError ? text + QLatin1Char('\n') + tr("The model is unchanged.") : text);
    emit message(text);
    emit calibrationFinished(false);
  };
  if (job->modelRevision != modelRevision_) {
    finishWithout(tr("Calibration discarded: the model changed while it ran."), false);
  } else if (!outcome->error.isEmpty()) {
    finishWithout(outcome->error, true);
  } else if (outcome->cancelled || !outcome->result) {
    finishWithout(tr("Calibration cancelled; the model is unchanged."), false);
  } else {
    const bool usable = outcome->result->usable;
    showCalibration(*outcome);
    emit calibrationFinished(usable);
  }
}

void ModelPanel::showCalibration(StaticCalibrationOutcome outcome) {
  shown_ = ShownCalibration{std::move(outcome), false};
  const StaticCalibrationOutcome& shown = shown_->outcome;
  const model::CalibrationResult& result = *shown.result;

  const QString fit =
      tr("residual RMS %1 mm over %2 markers and %3 frames of %4 (%5 after %6 iterations)")
          .arg(formatNumber(result.residualRms_m * 1000.0, kResidualDecimals))
          .arg(result.markers.size())
          .arg(result.framesUsed)
          .arg(QFileInfo(shown.capturePath).fileName(), QString::fromStdString(result.solverStatus))
          .arg(result.iterations);
  const QString summary = result.usable ? tr("Usable fit: %1.").arg(fit)
                                        : tr("Not usable, see the notes: %1.").arg(fit);
  resultSummaryLabel_->setText(summary);
  resultSummaryLabel_->setStyleSheet(
      result.usable ? QString() : QStringLiteral("color: %1;").arg(errorColour().name()));
  calibrationStatusLabel_->setStyleSheet(QString());
  calibrationStatusLabel_->setText(result.usable
                                       ? tr("Calibrated: accept the fitted model or revert.")
                                       : tr("Calibrated, but the fit is not usable."));

  fillParameterTable(result);
  fillMarkerTable(shown);

  QStringList notes;
  for (const std::string& note : result.notes) {
    notes << QStringLiteral("\u2022 ") + QString::fromStdString(note);
  }
  notesLabel_->setText(notes.isEmpty()
                           ? tr("No notes.")
                           : tr("Notes:") + QLatin1Char('\n') + notes.join(QLatin1Char('\n')));

  refreshCalibrationControls();
  emit message(tr("Calibration: %1").arg(summary));
  emit markerResidualsChanged(shown.residualsInModelOrder_m);
}

void ModelPanel::fillParameterTable(const model::CalibrationResult& result) {
  parameterTable_->setRowCount(static_cast<int>(result.parameters.size()));
  for (std::size_t i = 0; i < result.parameters.size(); ++i) {
    const model::ParameterEstimate& estimate = result.parameters[i];
    const model::DhParameter parameter = estimate.parameter.parameter;
    const double nominal = model::toDisplayUnits(parameter, estimate.nominal);
    const double fitted = model::toDisplayUnits(parameter, estimate.estimate);
    const int row = static_cast<int>(i);
    const QString label = QString::fromStdString(result.model.rows[estimate.parameter.row].label);
    setReadOnlyCell(parameterTable_, row, 0, QString::fromStdString(estimate.parameter.name()));
    setReadOnlyCell(parameterTable_, row, 1, label, label);
    setNumberCell(parameterTable_, row, 2, formatNumber(nominal, kDhDecimals));
    setNumberCell(parameterTable_, row, 3, formatNumber(fitted, kDhDecimals));
    setNumberCell(parameterTable_, row, 4, formatNumber(fitted - nominal, kDhDecimals));
    setNumberCell(
        parameterTable_, row, 5,
        formatNumber(model::toDisplayUnits(parameter, estimate.standardDeviation), kDhDecimals));
    setReadOnlyCell(parameterTable_, row, 6, QString::fromUtf8(model::displayUnit(parameter)));
  }
  fitHeightToRows(parameterTable_);
}

void ModelPanel::fillMarkerTable(const StaticCalibrationOutcome& outcome) {
  const std::vector<model::MarkerFit>& markers = outcome.result->markers;
  markerTable_->setRowCount(static_cast<int>(markers.size()));
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const model::MarkerFit& fit = markers[i];
    const int row = static_cast<int>(i);
    setReadOnlyCell(markerTable_, row, 0, QString::fromStdString(fit.name),
                    tr("in the capture: %1").arg(QString::fromStdString(fit.captureName)));
    setNumberCell(markerTable_, row, 1, formatNumber(fit.residual_m * 1000.0, kResidualDecimals));
    setNumberCell(markerTable_, row, 2, formatNumber(fit.spread_m * 1000.0, kResidualDecimals));
    setNumberCell(markerTable_, row, 3, QString::number(fit.framesUsed));
    if (fit.residual_m > outcome.robustLossScale_m) {
      // Such a marker was down-weighted by the robust loss: likely moved or mislabelled.
      QTableWidgetItem* residual = markerTable_->item(row, 1);
      residual->setForeground(errorColour());
      residual->setToolTip(tr("further from the model than %1 mm: down-weighted in the fit")
                               .arg(formatNumber(outcome.robustLossScale_m * 1000.0, 1)));
    }
  }
  fitHeightToRows(markerTable_);
}

bool ModelPanel::hasPendingCalibration() const {
  return shown_.has_value() && !shown_->accepted;
}

void ModelPanel::acceptCalibration() {
  if (!hasPendingCalibration() || !shown_->outcome.result->usable) return;
  const model::CalibrationResult& result = *shown_->outcome.result;
  const QString text =
      tr("Accept calibration from %1").arg(QFileInfo(shown_->outcome.capturePath).fileName());
  {
    const QScopedValueRollback<bool> keepResultShown(acceptingCalibration_, true);
    pushModelCommand(text, result.model);
  }
  shown_->accepted = true;
  calibrationStatusLabel_->setText(tr("Calibration accepted (undo restores the model before)."));
  refreshCalibrationControls();
  emit message(text);
}

void ModelPanel::revertCalibration() {
  if (!hasPendingCalibration()) return;
  clearShownCalibration();
  calibrationStatusLabel_->setStyleSheet(QString());
  calibrationStatusLabel_->setText(tr("Calibration reverted; the model is unchanged."));
  emit message(tr("Calibration reverted; the model is unchanged."));
}

void ModelPanel::clearShownCalibration() {
  if (!shown_.has_value()) return;
  shown_.reset();
  parameterTable_->setRowCount(0);
  markerTable_->setRowCount(0);
  refreshCalibrationControls();
  emit markerResidualsChanged({});
}

void ModelPanel::refreshCalibrationControls() {
  const bool running = job_ != nullptr;
  captureLabel_->setText(capturePath_.isEmpty()
                             ? tr("Static capture: none chosen")
                             : tr("Static capture: %1").arg(QFileInfo(capturePath_).fileName()));
  captureLabel_->setToolTip(capturePath_);
  chooseCaptureButton_->setEnabled(!running);
  calibrateButton_->setEnabled(!running && !model_.rows.empty());
  busyBar_->setVisible(running);
  cancelButton_->setVisible(running);
  cancelButton_->setEnabled(running && !job_->cancel->cancelRequested());
  rowTable_->setEditTriggers(running ? QAbstractItemView::NoEditTriggers
                                     : QAbstractItemView::DoubleClicked |
                                           QAbstractItemView::EditKeyPressed |
                                           QAbstractItemView::AnyKeyPressed);
  resultBox_->setVisible(shown_.has_value());
  const bool pending = hasPendingCalibration();
  acceptButton_->setEnabled(pending && shown_->outcome.result->usable);
  revertButton_->setEnabled(pending);
}

}  // namespace puttkin::ui
