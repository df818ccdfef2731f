#pragma once
// The workstation's exports of the analysed trials of the open session: the results (the
// files `puttkin-cli batch` writes, io::writeSessionOutputs) at once on the GUI thread, and
// the PDF report (docs/REPORT.md) in the ReportExporter's worker with its progress in the
// status bar. Trials without results are left out. GUI thread only.

#include <QObject>
#include <QString>

namespace puttkin::ui {

class ReportExporter;
class SessionDocument;
class StatusProgress;

class ExportController : public QObject {
  Q_OBJECT
 public:
  ExportController(const SessionDocument* document, StatusProgress* progress,
                   QObject* parent = nullptr);

  /// Writes every output of the analysed trials into `folder`. False, with the reason through
  /// `problem`, when no trial has results or a file cannot be written.
  bool exportResults(const QString& folder);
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

 private:
  void finishReport(int pages, const QString& error);

  const SessionDocument* document_;
  StatusProgress* progress_;
  ReportExporter* reportExporter_;
  QString reportPath_;  ///< the PDF being (or last) exported
};

}  // namespace puttkin::ui
