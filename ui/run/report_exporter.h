#pragma once
// Writes the session report's PDF off the GUI thread: metrics, content and painting all run
// in one worker (QtConcurrent); progress and the end come back as queued signals. cancel()
// stops between sections (a few ms) and leaves no file. GUI thread only.

#include <QFuture>
#include <QObject>
#include <QString>
#include <QThreadPool>

#include <memory>
#include <vector>

#include "core/analysis/stroke_metrics.h"
#include "core/analysis/trial_analysis.h"
#include "core/model/putter_model.h"
#include "core/session/session_file.h"

namespace puttkin::ui {

/// Everything one export needs, copied or shared read-only with the session.
struct ReportJob {
  io::Session session;
  QString sessionFile;
  model::PutterModel model;
  std::vector<std::shared_ptr<const analysis::TrialAnalysis>> trials;  ///< analysed ones
  analysis::StrokeMetricsSettings metricSettings;  ///< the session's "metrics" settings
  QString pdfPath;
};

class ReportExporter : public QObject {
  Q_OBJECT
 public:
  explicit ReportExporter(QObject* parent = nullptr);
  /// Cancels a running export and waits for it.
  ~ReportExporter() override;

  /// Starts `job` in a worker. False (nothing started) while an export runs.
  bool start(ReportJob job);
  void cancel();
  bool isRunning() const { return running_; }

 signals:
  /// `done` of `total` sections painted.
  void progress(int done, int total);
  /// pages > 0 on success; 0 with `error` empty when cancelled; else the error.
  void finished(int pages, const QString& error);

 private:
  struct Shared;
  std::shared_ptr<Shared> shared_;
  std::unique_ptr<QThreadPool> pool_;  ///< the export's own thread
  QFuture<void> future_;
  bool running_ = false;
};

}  // namespace puttkin::ui
