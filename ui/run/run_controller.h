#pragma once
// The workstation's runs: the checked pipelines on some trials of the open session, in the
// AnalysisRunner's worker, with the session, model and settings copied when the run starts.
// It takes each trial's result (or failure) into the SessionDocument, which marks it fresh
// unless the trial's inputs were edited (or an edit undone) since the run started, shows the run's
// progress in the status bar and says what happened in log lines. GUI thread only.

#include <QObject>
#include <QString>
#include <QStringList>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ui/run/analysis_runner.h"

namespace puttkin::ui {

class SessionDocument;
class StatusProgress;

class RunController : public QObject {
  Q_OBJECT
 public:
  RunController(SessionDocument* document, StatusProgress* progress, QObject* parent = nullptr);

  /// Runs `pipelines` (names, estimation::pipelineNames()) on `trials` (indices into the
  /// session's trials, run in this order). False, and nothing started, while a run goes or
  /// with no trial; also with no pipeline, said through `problem`.
  bool start(std::vector<std::size_t> trials, const QStringList& pipelines);
  /// Asks the running optimiser to stop (a few ms); `finished(true)` follows.
  void cancel();
  bool isRunning() const;
  AnalysisRunner* runner() const { return runner_; }

 signals:
  /// Trial `trial` is (or is no longer) being run.
  void trialRunning(int trial, bool running);
  /// A line for the log.
  void message(const QString& text);
  /// Why a run could not start, for the user.
  void problem(const QString& title, const QString& text);
  /// After the last trial's result has been taken in.
  void finished(bool cancelled);

 private:
  void showProgress(int trial, const QString& stage, double fraction, int evaluation,
                    double objective, double maxViolation);
  void takeResult(int trial, SharedTrialAnalysis result);
  void takeFailure(int trial, const QString& reason);
  void finish(bool cancelled);
  QString trialName(int trial) const;

  SessionDocument* document_;
  StatusProgress* progress_;
  AnalysisRunner* runner_;
  std::size_t total_ = 0;  ///< trials in the run
  std::size_t done_ = 0;   ///< of them finished or failed
  /// Per trial index, its inputs generation when the run started (what its result is of).
  std::vector<std::uint64_t> startGenerations_;
};

}  // namespace puttkin::ui
