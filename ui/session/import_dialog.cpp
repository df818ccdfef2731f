#include "ui/session/import_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "core/io/recording_summary.h"

namespace puttkin::ui {

ImportDialog::ImportDialog(const QString& file, const io::Recording& recording,
                           const model::PutterModel& model, const io::Session& session,
                           int suggestedTrial, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Import %1").arg(QFileInfo(file).fileName()));
  auto* summary = new QPlainTextEdit(this);
  summary->setObjectName(QStringLiteral("importSummary"));
  summary->setReadOnly(true);
  summary->setPlainText(QString::fromStdString(io::toText(io::summarize(recording))));
  summary->setMinimumSize(520, 220);

  auto* form = new QFormLayout;
  trialBox_ = new QComboBox(this);
  trialBox_->setObjectName(QStringLiteral("importTrial"));
  trialBox_->addItem(tr("New trial"), -1);
  for (std::size_t t = 0; t < session.trials.size(); ++t) {
    trialBox_->addItem(QString::fromStdString(session.trials[t].name), static_cast<int>(t));
  }
  trialBox_->setCurrentIndex(suggestedTrial >= 0 ? suggestedTrial + 1 : 0);
  form->addRow(tr("Trial"), trialBox_);
  newTrialName_ = new QLineEdit(
      QStringLiteral("trial_%1").arg(session.trials.size() + 1, 2, 10, QLatin1Char('0')), this);
  form->addRow(tr("New trial name"), newTrialName_);
  connect(trialBox_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { newTrialName_->setEnabled(trialBox_->currentData().toInt() < 0); });
  newTrialName_->setEnabled(trialBox_->currentData().toInt() < 0);

  if (std::holds_alternative<ImuRecording>(recording)) {
    sensorBox_ = new QComboBox(this);
    sensorBox_->setObjectName(QStringLiteral("importSensor"));
    for (const model::Sensor& sensor : model.sensors) {
      sensorBox_->addItem(QString::fromStdString(sensor.name));
    }
    // Suggest the sensor the file name mentions ("shaft_00B41000.txt").
    const QString name = QFileInfo(file).fileName().toLower();
    for (int i = 0; i < sensorBox_->count(); ++i) {
      if (name.contains(sensorBox_->itemText(i).toLower())) sensorBox_->setCurrentIndex(i);
    }
    form->addRow(tr("Sensor of the putter"), sensorBox_);
  }
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary);
  layout->addLayout(form);
  layout->addWidget(buttons);
}

ImportPlacement ImportDialog::placement() const {
  ImportPlacement placement;
  placement.trial = trialBox_->currentData().toInt();
  placement.newTrialName = newTrialName_->text().trimmed();
  if (sensorBox_ != nullptr) placement.sensor = sensorBox_->currentText().toStdString();
  return placement;
}

}  // namespace puttkin::ui
