#include "ui/report/report_exporter.h"

#include <QMetaObject>
#include <QPointer>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#endif

#include "core/analysis/session_report.h"
#include "core/common/run_control.h"
#include "ui/report/pdf_report.h"

namespace puttkin::ui {

namespace {

constexpr int kWorkerNiceness = 10;

/// Raises the calling thread's nice value by `increment` (Linux: niceness is per thread);
/// elsewhere it does nothing. Not undone: an unprivileged thread cannot lower it again, so
/// it is only called on the exporter's own thread, which ends with the job.
void makeThreadNicer(int increment) {
#ifdef __linux__
  const auto thread = static_cast<id_t>(::syscall(SYS_gettid));
  errno = 0;
  const int current = ::getpriority(PRIO_PROCESS, thread);
  if (errno == 0) ::setpriority(PRIO_PROCESS, thread, current + increment);
#else
  (void)increment;
#endif
}

}  // namespace

struct ReportExporter::Shared {
  CancelToken cancel;
};

ReportExporter::ReportExporter(QObject* parent)
    : QObject(parent), shared_(std::make_shared<Shared>()), pool_(std::make_unique<QThreadPool>()) {
  // One thread of its own, ended when the job is (its niceness goes with it).
  pool_->setMaxThreadCount(1);
  pool_->setExpiryTimeout(0);
}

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
    // The window before the report: on a busy machine (2 cores, a build beside) the painter
    // must not take the GUI thread's turn (measured: stalls of 45-91 ms became 24-43 ms). A
    // nicer thread still progresses, unlike QThread::IdlePriority.
    makeThreadNicer(kWorkerNiceness);
    int pages = 0;
    QString error;
    try {
      std::vector<const analysis::TrialAnalysis*> trials;
      for (const auto& trial : job.trials) trials.push_back(trial.get());
      const analysis::ReportDocument document =
          analysis::buildSessionReport(analysis::sessionReportInput(
              job.session, job.sessionFile.toStdString(), job.model, trials));
      RunControl control;
      control.cancel = &shared->cancel;
      control.progress = [&post](const OptimiserProgress& progress) {
        post([done = progress.evaluation, total = progress.maxEvaluations](ReportExporter& e) {
          emit e.progress(done, total);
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
