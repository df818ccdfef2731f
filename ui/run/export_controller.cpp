#include "ui/run/export_controller.h"

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>
#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

#include "core/session/analysis_writer.h"
#include "ui/run/background_thread.h"
#include "ui/run/report_exporter.h"
#include "ui/run/status_progress.h"
#include "ui/session/session_document.h"

namespace puttkin::ui {

ExportController::ExportController(const SessionDocument* document, StatusProgress* progress,
                                   QObject* parent)
    : QObject(parent),
      document_(document),
      progress_(progress),
      reportExporter_(new ReportExporter(this)),
      resultsPool_(makeBackgroundPool()) {
  // Only the bar moves while the report is written: a new label text relays the status bar
  // out, and with it the docked charts (about 30 ms a time).
  connect(reportExporter_, &ReportExporter::progress, progress_, &StatusProgress::setProgress);
  connect(reportExporter_, &ReportExporter::finished, this, &ExportController::finishReport);
}

ExportController::~ExportController() {
  resultsFuture_.waitForFinished();
}

bool ExportController::exportResults(const QString& folder) {
  if (exportingResults_) return false;
  std::vector<std::shared_ptr<const analysis::TrialAnalysis>> analysed;
  for (const TrialState& state : document_->trials()) {
    if (state.analysis) analysed.push_back(state.analysis);
  }
  if (analysed.empty()) {
    emit problem(tr("Export results"), tr("No trial has results yet: run the pipelines first."));
    return false;
  }
  exportingResults_ = true;
  const auto trials = static_cast<int>(analysed.size());
  progress_->begin(1, tr("Exporting %1 trial(s)…").arg(trials));
  const QPointer<ExportController> self(this);
  // The stroke metrics are computed with the files: off the GUI thread, as the report's are.
  resultsFuture_ = QtConcurrent::run(
      resultsPool_.get(), [analysed = std::move(analysed), metrics = document_->settings().metrics,
                           folder, trials, self] {
        yieldToTheGuiThread();
        QString error;
        try {
          std::vector<const analysis::TrialAnalysis*> views;
          for (const auto& trial : analysed) views.push_back(trial.get());
          io::writeSessionOutputs(folder.toStdString(), views, metrics);
        } catch (const std::exception& failure) {
          error = QString::fromLocal8Bit(failure.what());
        }
        QMetaObject::invokeMethod(
            self.data(),
            [self, folder, trials, error] {
              if (self) self->finishResults(folder, trials, error);
            },
            Qt::QueuedConnection);
      });
  return true;
}

void ExportController::finishResults(const QString& folder, int trials, const QString& error) {
  exportingResults_ = false;
  if (!error.isEmpty()) {
    progress_->end(tr("Export failed"));
    emit problem(tr("Export results"), error);
  } else {
    progress_->end(tr("Exported"));
    emit message(tr("Exported %1 trial(s) to %2 (table.csv, runtimes.csv, metrics.csv, "
                    "consistency.csv, per-trial folders)")
                     .arg(trials)
                     .arg(folder));
    progress_->notify(tr("Exported to %1").arg(folder), 5000);
  }
  emit resultsFinished(error);
}

bool ExportController::isExportingReport() const {
  return reportExporter_->isRunning();
}

void ExportController::cancelReport() {
  reportExporter_->cancel();
}

bool ExportController::exportReport(const QString& pdfPath) {
  if (isExportingReport()) return false;
  ReportJob job;
  job.session = document_->session();
  job.sessionFile = document_->filePath().isEmpty() ? tr("(not saved)") : document_->filePath();
  job.model = document_->model();
  job.metricSettings = document_->settings().metrics;
  job.pdfPath = pdfPath;
  reportPath_ = pdfPath;
  for (const TrialState& state : document_->trials()) {
    if (state.analysis) job.trials.push_back(state.analysis);
  }
  if (job.trials.empty()) {
    emit problem(tr("Export report"), tr("No trial has results yet: run the pipelines first."));
    return false;
  }
  const std::size_t trials = job.trials.size();
  reportExporter_->start(std::move(job));
  // A section per trial and the summary.
  progress_->begin(static_cast<int>(trials) + 1,
                   tr("Writing the report of %1 trial(s)…").arg(trials));
  return true;
}

void ExportController::finishReport(int pages, const QString& error) {
  if (!error.isEmpty()) {
    progress_->end(tr("Report failed"));
    emit problem(tr("Export report"), error);
  } else if (pages == 0) {
    progress_->end(tr("Report cancelled"));
    emit message(tr("Report export cancelled; no file written"));
  } else {
    progress_->end(tr("Report written"));
    emit message(tr("Report written: %1 (%2 pages)").arg(reportPath_).arg(pages));
    progress_->notify(tr("Report written (%1 pages)").arg(pages), 5000);
  }
  emit reportFinished(pages, error);
}

}  // namespace puttkin::ui
