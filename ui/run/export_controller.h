#pragma once
// The workstation's exports of the analysed trials of the open session: the results (the
// files `puttkin-cli batch` writes, io::writeSessionOutputs, metrics included) in a
// background worker, and the PDF report (docs/REPORT.md) in the ReportExporter's worker, each
// with its progress in the status bar. Trials without results are left out. GUI thread only.

#include <QFuture>
#include <QObject>
#include <QString>
#include <QThreadPool>

#include <memory>

namespace puttkin::ui {

class ReportExporter;
class SessionDocument;
class StatusProgress;

class ExportController : public QObject {
  Q_OBJECT
 public:
  ExportController(const SessionDocument* document, StatusProgress* progress,
                   QObject* parent = nullptr);
  /// Waits for a results export that still runs.
  ~ExportController() override;

  /// Starts writing every output of the analysed trials into `folder`; `resultsFinished`
  /// follows. False when a results export already runs, or (with the reason through
  /// `problem`) when no trial has results.
  bool exportResults(const QString& folder);
  bool isExportingResults() const { return exportingResults_; }
  /// Starts writing the report to `pdfPath`; `reportFinished` follows. False when an export
  /// already runs, or (with the reason through `problem`) when no trial has results.
  bool exportReport(const QString& pdfPath);
  bool isExportingReport() const;
  /// Stops the report's export between sections (a few ms) and leaves no file.
  void cancelReport();

 signals:
  /// A line for the log.
  void message(const QString& text);
  /// Why an export failed, for the user.
  void problem(const QString& title, const QString& text);
  /// pages > 0: written; 0 with `error` empty: cancelled; else why it failed.
  void reportFinished(int pages, const QString& error);
  /// The results export ended: `error` empty when every file was written, else why not
  /// (also said through `problem`).
  void resultsFinished(const QString& error);

 private:
  void finishReport(int pages, const QString& error);
  void finishResults(const QString& folder, int trials, const QString& error);

  const SessionDocument* document_;
  StatusProgress* progress_;
  ReportExporter* reportExporter_;
  QString reportPath_;                        ///< the PDF being (or last) exported
  std::unique_ptr<QThreadPool> resultsPool_;  ///< the results export's own thread
  QFuture<void> resultsFuture_;
  bool exportingResults_ = false;
};

}  // namespace puttkin::ui
