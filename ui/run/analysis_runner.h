#pragma once
// Runs the pipelines on trials of a session off the GUI thread (one worker thread, trials one
// after the other) and reports back through queued signals: progress at most every 40 ms,
// each trial's result or failure, then `finished`. cancel() stops the running optimiser at
// its next evaluation (a few ms) and skips the remaining trials. GUI thread only.

#include <QFuture>
#include <QObject>
#include <QString>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/analysis/trial_analysis.h"
#include "core/model/putter_model.h"
#include "core/session/session_file.h"
#include "core/session/settings_file.h"

namespace puttkin::ui {

using SharedTrialAnalysis = std::shared_ptr<const analysis::TrialAnalysis>;

/// Everything one run needs, copied: editing the session while it runs changes nothing.
struct AnalysisJob {
  io::Session session;
  model::PutterModel model;
  analysis::AnalysisSettings settings;
  std::vector<std::string> pipelines;
  std::vector<std::size_t> trials;  ///< indices into session.trials, run in this order
};

class AnalysisRunner : public QObject {
  Q_OBJECT
 public:
  explicit AnalysisRunner(QObject* parent = nullptr);
  /// Cancels a running job and waits for it (a few ms).
  ~AnalysisRunner() override;

  /// Starts `job` in the worker thread. False (and nothing started) while a job runs.
  bool start(AnalysisJob job);
  /// Asks the running job to stop; `finished(true)` follows.
  void cancel();
  bool isRunning() const;

 signals:
  void trialStarted(int trial);
  /// `fraction` of the trial's run, in [0, 1], never decreasing within a trial;
  /// `evaluation`, `objective` and `maxViolation` as in RunProgress.
  void progress(int trial, const QString& stage, double fraction, int evaluation, double objective,
                double maxViolation);
  void trialFinished(int trial, puttkin::ui::SharedTrialAnalysis result);
  void trialFailed(int trial, const QString& reason);
  void finished(bool cancelled);

 private:
  struct Shared;  ///< the cancel token and throttle state, shared with the worker
  std::shared_ptr<Shared> shared_;
  QFuture<void> future_;
  bool running_ = false;
};

}  // namespace puttkin::ui

Q_DECLARE_METATYPE(puttkin::ui::SharedTrialAnalysis)
