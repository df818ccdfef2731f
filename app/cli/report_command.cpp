// puttkin-cli report SESSION [--pdf FILE] [--csv DIR] [--jobs N] [--pipelines a,b] ...
// Analyses every trial of the session as batch does, then writes the coaching and validation
// report as a PDF and its tables (and the trajectories) as CSV. Needs no display: the PDF is
// painted under Qt's offscreen platform when none is set.

#include <QGuiApplication>

#include <iostream>
#include <memory>

#include "app/cli/analysis_options.h"
#include "app/cli/commands.h"
#include "app/cli/options.h"
#include "app/cli/session_run.h"
#include "core/session/analysis_writer.h"
#include "core/session/session_analysis.h"
#include "core/session/session_file.h"
#include "core/session/session_report.h"
#include "ui/report/pdf_report.h"

namespace puttkin::cli {

int runReport(const Arguments& arguments) {
  OptionParser parser("report", "SESSION [--pdf FILE] [--csv DIR] [options]");
  const auto* pdf = parser.text("--pdf", "FILE", "write the report as a PDF (A4) to FILE");
  const auto* csv = parser.text(
      "--csv", "DIR",
      "write metrics.csv, consistency.csv, table.csv, runtimes.csv and each trial's files to DIR");
  const auto* jobs = parser.number("--jobs", "N", "trials analysed at once (default: all cores)");
  const AnalysisOptions options = declareAnalysisOptions(parser);
  const std::vector<std::string>* positional = parser.positionals("SESSION", 1, 1);
  if (const auto exitCode = parser.parse(arguments)) return *exitCode;
  if (!*pdf && !*csv) {
    std::cerr << "puttkin-cli report: give --pdf FILE, --csv DIR or both\n";
    return 2;
  }
  return runGuarded("report", [&] {
    const std::string sessionFile = positional->front();
    const io::Session session = io::loadSession(sessionFile);
    const ResolvedAnalysisOptions resolved = resolveAnalysisOptions(
        options, session.resolve(session.modelFile), analysis::staticCaptureOf(session),
        analysis::settingsFileOf(session));
    for (const std::string& note : resolved.model.notes) std::cout << "note: " << note << '\n';
    const SessionRun run = analyseSession("report", session, resolved, *jobs ? **jobs : 0.0);
    const analysis::ReportInput input = analysis::sessionReportInput(
        session, sessionFile, resolved.model.model, analysedTrials(run), resolved.settings.metrics);
    if (*csv) {
      io::writeSessionOutputs(**csv, input.trials, input.metrics);
      std::cout << "tables in " << **csv << '\n';
    }
    if (*pdf) {
      // Fonts need a QGuiApplication; without a display it runs on the offscreen platform.
      if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") &&
          qEnvironmentVariableIsEmpty("DISPLAY") &&
          qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
      }
      int argc = 1;
      char name[] = "puttkin-cli";
      char* argv[] = {name, nullptr};
      const auto application = std::make_unique<QGuiApplication>(argc, argv);
      const int pages =
          ui::writePdfReport(analysis::buildSessionReport(input), QString::fromStdString(**pdf));
      std::cout << "report: " << **pdf << " (" << pages << " pages, " << run.analysed.size()
                << " trials)\n";
    }
    return run.failed == 0 ? 0 : 1;
  });
}

}  // namespace puttkin::cli
