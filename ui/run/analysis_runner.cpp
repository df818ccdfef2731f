#include "ui/run/analysis_runner.h"

#include <QMetaObject>
#include <QtConcurrent>

#include <chrono>
#include <exception>

#include "core/common/run_control.h"
#include "core/session/session_analysis.h"

namespace puttkin::ui {
namespace {
// Often enough for a live progress bar, rarely enough not to flood the GUI's event queue.
// Every repaint recomposes the whole window with the 3D view's OpenGL, 25-30 ms on software
// OpenGL on a loaded 2-core machine, mostly spent waiting for it (the GUI thread's own work
// is 2-10 ms of each): at 100 ms, 4 of 18 runs of the sample session stalled the window for
// 52-59 ms; at 250 ms none of 9 did (24-48 ms).
constexpr auto kProgressInterval = std::chrono::milliseconds(250);
}  // namespace

struct AnalysisRunner::Shared {
  CancelToken cancel;
};

AnalysisRunner::AnalysisRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<SharedTrialAnalysis>("puttkin::ui::SharedTrialAnalysis");
}

AnalysisRunner::~AnalysisRunner() {
  cancel();
  future_.waitForFinished();
}

bool AnalysisRunner::isRunning() const {
  return running_;
}

void AnalysisRunner::cancel() {
  if (shared_) shared_->cancel.requestCancel();
}

bool AnalysisRunner::start(AnalysisJob job) {
  if (running_) return false;
  running_ = true;
  shared_ = std::make_shared<Shared>();
  std::shared_ptr<Shared> shared = shared_;
  // The worker talks back only through queued invocations on this object, so every slot
  // runs on the GUI thread.
  future_ = QtConcurrent::run([this, shared, job = std::move(job)] {
    bool cancelled = false;
    for (const std::size_t trial : job.trials) {
      if (shared->cancel.cancelRequested()) {
        cancelled = true;
        break;
      }
      const int index = static_cast<int>(trial);
      QMetaObject::invokeMethod(this, [this, index] { emit trialStarted(index); });
      auto lastReport = std::chrono::steady_clock::now() - kProgressInterval;
      RunControl control;
      control.cancel = &shared->cancel;
      control.progress = [this, index, &lastReport](const RunProgress& report) {
        const auto now = std::chrono::steady_clock::now();
        if (now - lastReport < kProgressInterval) return;
        lastReport = now;
        const QString stage = QString::fromStdString(report.stage);
        QMetaObject::invokeMethod(this, [this, index, stage, report] {
          emit progress(index, stage, report.fraction, report.evaluation, report.objective,
                        report.maxViolation);
        });
      };
      try {
        auto result = std::make_shared<const analysis::TrialAnalysis>(analysis::analyzeSessionTrial(
            job.session, trial, job.model, job.settings, job.pipelines, {}, control));
        QMetaObject::invokeMethod(this,
                                  [this, index, result] { emit trialFinished(index, result); });
      } catch (const std::exception& error) {
        const QString reason = QString::fromStdString(error.what());
        QMetaObject::invokeMethod(this, [this, index, reason] { emit trialFailed(index, reason); });
      }
    }
    cancelled = cancelled || shared->cancel.cancelRequested();
    QMetaObject::invokeMethod(this, [this, cancelled] {
      running_ = false;
      emit finished(cancelled);
    });
  });
  return true;
}

}  // namespace puttkin::ui
