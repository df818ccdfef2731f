#include "ui/run/run_controller.h"

#include <cmath>
#include <utility>

#include "core/estimation/pipeline.h"
#include "ui/run/status_progress.h"
#include "ui/session/session_document.h"

namespace puttkin::ui {
namespace {
/// The bar's steps per trial: fine enough for a smooth bar, an int over any session.
constexpr int kStepsPerTrial = 1000;
}  // namespace

RunController::RunController(SessionDocument* document, StatusProgress* progress, QObject* parent)
    : QObject(parent), document_(document), progress_(progress), runner_(new AnalysisRunner(this)) {
  connect(runner_, &AnalysisRunner::trialStarted, this,
          [this](int trial) { emit trialRunning(trial, true); });
  connect(runner_, &AnalysisRunner::progress, this, &RunController::showProgress);
  connect(runner_, &AnalysisRunner::trialFinished, this, &RunController::takeResult);
  connect(runner_, &AnalysisRunner::trialFailed, this, &RunController::takeFailure);
  connect(runner_, &AnalysisRunner::finished, this, &RunController::finish);
}

bool RunController::isRunning() const {
  return runner_->isRunning();
}

void RunController::cancel() {
  runner_->cancel();
}

bool RunController::start(std::vector<std::size_t> trials, const QStringList& pipelines) {
  if (isRunning() || trials.empty()) return false;
  AnalysisJob job;
  job.session = document_->session();
  job.model = document_->model();
  job.settings = document_->settings();
  for (const QString& name : pipelines) job.pipelines.push_back(name.toStdString());
  if (job.pipelines.empty()) {
    emit problem(tr("Run"), tr("Check at least one pipeline in Run > Pipelines."));
    return false;
  }
  job.trials = std::move(trials);
  startGenerations_.assign(document_->trialCount(), 0);
  for (const std::size_t trial : job.trials) {
    if (trial < startGenerations_.size())
      startGenerations_[trial] = document_->inputsGeneration(trial);
  }
  total_ = job.trials.size();
  done_ = 0;
  progress_->begin(static_cast<int>(total_), tr("Starting…"));
  emit message(
      tr("Running %1 on %2 trial(s)").arg(pipelines.join(QStringLiteral(", "))).arg(total_));
  return runner_->start(std::move(job));
}

QString RunController::trialName(int trial) const {
  return QString::fromStdString(
      document_->session().trials.at(static_cast<std::size_t>(trial)).name);
}

void RunController::showProgress(int trial, const QString& stage, double fraction, int evaluation,
                                 double objective, double maxViolation) {
  // One bar over the whole run: every trial takes the same share, split in kStepsPerTrial.
  progress_->setProgress(static_cast<int>(done_) * kStepsPerTrial +
                             static_cast<int>(std::lround(fraction * kStepsPerTrial)),
                         static_cast<int>(total_) * kStepsPerTrial);
  progress_->setText(tr("%1 of %2: %3 %4, evaluation %5, objective %6, violation %7")
                         .arg(done_ + 1)
                         .arg(total_)
                         .arg(trialName(trial), stage)
                         .arg(evaluation)
                         .arg(objective, 0, 'g', 4)
                         .arg(maxViolation, 0, 'g', 3));
}

void RunController::takeResult(int trial, SharedTrialAnalysis result) {
  ++done_;
  emit trialRunning(trial, false);
  for (const estimation::PipelineResult& pipeline : result->pipelines) {
    emit message(tr("%1: %2 %3 in %4 s (%5 evaluations)%6")
                     .arg(QString::fromStdString(result->trialName),
                          QString::fromStdString(pipeline.pipeline),
                          QString::fromUtf8(estimation::toString(pipeline.status)))
                     .arg(pipeline.runtime_s, 0, 'f', 3)
                     .arg(pipeline.evaluations)
                     .arg(pipeline.message.empty()
                              ? QString()
                              : QStringLiteral(": ") + QString::fromStdString(pipeline.message)));
  }
  for (const std::string& note : result->notes) emit message(QString::fromStdString(note));
  const auto index = static_cast<std::size_t>(trial);
  document_->setTrialResult(index, std::move(result),
                            index < startGenerations_.size() ? startGenerations_[index] : 0);
}

void RunController::takeFailure(int trial, const QString& reason) {
  ++done_;
  emit trialRunning(trial, false);
  document_->setTrialError(static_cast<std::size_t>(trial), reason);
  emit message(tr("%1 failed: %2").arg(trialName(trial), reason));
}

void RunController::finish(bool cancelled) {
  progress_->end(cancelled ? tr("Cancelled") : tr("Done"));
  progress_->notify(cancelled ? tr("Run cancelled") : tr("Run finished"), 5000);
  emit message(cancelled ? tr("Run cancelled after %1 of %2 trials").arg(done_).arg(total_)
                         : tr("Run finished: %1 trials").arg(done_));
  emit finished(cancelled);
}

}  // namespace puttkin::ui
