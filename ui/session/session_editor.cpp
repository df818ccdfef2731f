#include "ui/session/session_editor.h"

#include <QDialog>
#include <QFileInfo>
#include <QUndoCommand>
#include <QUndoStack>

#include <exception>
#include <string>
#include <variant>

#include "core/estimation/fused_smoother.h"
#include "core/io/file_format.h"
#include "core/io/putter_model_json.h"
#include "ui/session/import_dialog.h"
#include "ui/session/session_document.h"

namespace puttkin::ui {
namespace {

QString absolutePath(const QString& path) {
  return QFileInfo(path).absoluteFilePath();
}

QString fileName(const QString& path) {
  return QFileInfo(path).fileName();
}

}  // namespace

SessionEditor::SessionEditor(SessionDocument* document, QUndoStack* undoStack, QObject* parent)
    : QObject(parent), document_(document), undoStack_(undoStack) {}

int SessionEditor::importRecording(const QString& path, bool askUser, int suggestedTrial,
                                   QWidget* dialogParent) {
  io::Recording recording;
  try {
    recording = io::readRecordingFile(path.toStdString());
  } catch (const std::exception& error) {
    emit problem(tr("Import recording"), QString::fromLocal8Bit(error.what()));
    return -1;
  }
  ImportDialog dialog(path, recording, document_->model(), document_->session(), suggestedTrial,
                      dialogParent);
  if (askUser && dialog.exec() != QDialog::Accepted) return -1;
  const ImportPlacement placement = dialog.placement();
  if (placement.trial < 0 && placement.newTrialName.isEmpty()) {
    emit problem(tr("Import recording"), tr("The new trial needs a name."));
    return -1;
  }
  undoStack_->push(document_
                       ->recordingEdit(absolutePath(path).toStdString(),
                                       std::holds_alternative<ImuRecording>(recording), placement,
                                       tr("Import %1").arg(fileName(path)))
                       .release());
  return placement.trial < 0 ? static_cast<int>(document_->trialCount()) - 1 : placement.trial;
}

bool SessionEditor::importStaticCapture(const QString& path) {
  try {
    (void)io::readMarkerFile(path.toStdString());  // refuse unreadable captures up front
  } catch (const std::exception& error) {
    emit problem(tr("Import static capture"), QString::fromLocal8Bit(error.what()));
    return false;
  }
  undoStack_->push(document_
                       ->staticCaptureEdit(absolutePath(path).toStdString(),
                                           tr("Static capture %1").arg(fileName(path)))
                       .release());
  return true;
}

std::optional<model::PutterModel> SessionEditor::importPutterModel(const QString& path) {
  model::PutterModel model;
  try {
    model = model::loadPutterModel(path.toStdString()).model;
  } catch (const std::exception& error) {
    emit problem(tr("Import putter model"), QString::fromLocal8Bit(error.what()));
    return std::nullopt;
  }
  undoStack_->push(document_
                       ->modelFileEdit(absolutePath(path).toStdString(),
                                       tr("Putter model %1").arg(fileName(path)))
                       .release());
  return model;
}

bool SessionEditor::setPhaseBoundary(int trial, estimation::PhaseBoundary boundary, double time_s) {
  const auto index = static_cast<std::size_t>(trial);
  if (trial < 0 || index >= document_->trialCount()) return false;
  const std::shared_ptr<const analysis::TrialAnalysis> analysis =
      document_->trials()[index].analysis;
  const QString what = QString::fromLatin1(estimation::toString(boundary));
  if (!analysis || analysis->input.imus.size() < 2) {
    emit problem(tr("Phase boundary"), tr("Run the trial once before moving its %1.").arg(what));
    return false;
  }
  estimation::PhaseOverride phases = document_->session().trials[index].phases;
  estimation::boundaryTime(phases, boundary) = time_s;
  try {
    document_->checkTrialPhases(index, phases);
  } catch (const std::exception& error) {
    emit problem(tr("Phase boundary"), QString::fromStdString(error.what()));
    emit phasesRefused(trial);
    return false;
  }
  undoStack_->push(
      document_
          ->trialPhasesEdit(index, phases, tr("Move %1 to %2 s").arg(what).arg(time_s, 0, 'f', 3))
          .release());
  emit message(tr("%1: %2 set by hand to %3 s (results stale)")
                   .arg(QString::fromStdString(document_->session().trials[index].name), what)
                   .arg(time_s, 0, 'f', 3));
  return true;
}

void SessionEditor::resetPhaseBoundaries(int trial) {
  if (trial < 0 || static_cast<std::size_t>(trial) >= document_->trialCount() ||
      document_->session().trials[static_cast<std::size_t>(trial)].phases.empty()) {
    return;
  }
  undoStack_->push(
      document_->trialPhasesEdit(static_cast<std::size_t>(trial), {}, tr("Reset phase boundaries"))
          .release());
}

bool SessionEditor::applyFusedMountCorrection(int trial) {
  const estimation::PipelineResult* fused = document_->freshFusedResult(trial);
  if (fused == nullptr) {
    emit problem(tr("Mount correction"),
                 tr("Run the fused pipeline on the selected trial first (again, when its results "
                    "are stale): it estimates the mounts of the current model."));
    return false;
  }
  const std::string& name =
      document_->trials()[static_cast<std::size_t>(trial)].analysis->trialName;
  return applyMountCorrections(fused->mountCorrections,
                               tr("%1's fused estimate").arg(QString::fromStdString(name)));
}

bool SessionEditor::applySessionMountCorrection() {
  const analysis::SessionMountCorrection pooled = document_->sessionMountCorrection();
  if (pooled.trials.empty()) {
    emit problem(tr("Mount correction"),
                 tr("Run the fused pipeline on the session's trials first (again, when their "
                    "results are stale): the session's correction is the median over the trials "
                    "whose fused solve converged with the current model."));
    return false;
  }
  const QString origin =
      pooled.trials.size() == 1
          ? tr("%1's fused estimate").arg(QString::fromStdString(pooled.trials.front()))
          : tr("the median of %1 trials' fused estimates").arg(pooled.trials.size());
  return applyMountCorrections(pooled.corrections, origin);
}

bool SessionEditor::applyMountCorrections(
    const std::vector<estimation::MountCorrection>& corrections, const QString& origin) {
  try {
    replaceModel_(estimation::applyMountCorrections(document_->model(), corrections),
                  tr("Mount correction from %1").arg(origin));
  } catch (const std::exception& error) {
    emit problem(tr("Mount correction"), QString::fromStdString(error.what()));
    return false;
  }
  for (const estimation::MountCorrection& mount : corrections) {
    emit message(tr("Model: %1 mount turned by %2 deg (from %3); every trial is stale")
                     .arg(QString::fromStdString(mount.sensor))
                     .arg(mount.rotation_deg.norm(), 0, 'f', 2)
                     .arg(origin));
  }
  return true;
}

}  // namespace puttkin::ui
