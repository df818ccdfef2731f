#include "ui/run/report_exporter.h"

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include "core/common/run_control.h"
#include "core/session/session_report.h"
#include "ui/report/pdf_report.h"
#include "ui/run/background_thread.h"

namespace puttkin::ui {

struct ReportExporter::Shared {
  CancelToken cancel;
};

ReportExporter::ReportExporter(QObject* parent)
    : QObject(parent), shared_(std::make_shared<Shared>()), pool_(makeBackgroundPool()) {}

ReportExporter::~ReportExporter() {
  shared_->cancel.requestCancel();
  future_.waitForFinished();
}

void ReportExporter::cancel() {
  shared_->cancel.requestCancel();
}

bool ReportExporter::start(ReportJob job) {
  if (running_) return false;
  running_ = true;
  shared_->cancel.reset();
  const std::shared_ptr<Shared> shared = shared_;
  const QPointer<ReportExporter> self(this);
  future_ = QtConcurrent::run(pool_.get(), [job = std::move(job), shared, self] {
    const auto post = [self](auto call) {
      QMetaObject::invokeMethod(
          self.data(),
          [self, call] {
            if (self) call(*self);
          },
          Qt::QueuedConnection);
    };
    yieldToTheGuiThread();
    int pages = 0;
    QString error;
    try {
      std::vector<const analysis::TrialAnalysis*> trials;
      for (const auto& trial : job.trials) trials.push_back(trial.get());
      const analysis::ReportDocument document =
          analysis::buildSessionReport(analysis::sessionReportInput(
              job.session, job.sessionFile.toStdString(), job.model, trials, job.metricSettings));
      RunControl control;
      control.cancel = &shared->cancel;
      const auto sections = static_cast<int>(document.sections.size());
      control.progress = [&post, sections](const RunProgress& progress) {
        post([done = progress.evaluation, sections](ReportExporter& e) {
          emit e.progress(done, sections);
        });
      };
      pages = writePdfReport(document, job.pdfPath, control);
    } catch (const std::exception& failure) {
      error = QString::fromLocal8Bit(failure.what());
    }
    post([pages, error](ReportExporter& e) {
      e.running_ = false;
      emit e.finished(pages, error);
    });
  });
  return true;
}

}  // namespace puttkin::ui
