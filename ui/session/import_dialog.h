#pragma once
// What the user sees before a recording joins the session: the reader's summary (detected
// format, rate, duration, channels, gaps, dropped packets, warnings) and where it goes (which
// trial, and for an IMU file which sensor of the model). Nothing is changed until accepted.

#include <QDialog>
#include <QString>

#include <string>

#include "core/io/file_format.h"
#include "core/model/putter_model.h"
#include "ui/session/session_document.h"

class QComboBox;
class QLineEdit;

namespace puttkin::ui {

class ImportDialog : public QDialog {
  Q_OBJECT
 public:
  ImportDialog(const QString& file, const io::Recording& recording, const model::PutterModel& model,
               const io::Session& session, int suggestedTrial, QWidget* parent = nullptr);

  ImportPlacement placement() const;

 private:
  QComboBox* trialBox_ = nullptr;
  QComboBox* sensorBox_ = nullptr;  ///< null for marker files
  QLineEdit* newTrialName_ = nullptr;
};

}  // namespace puttkin::ui
