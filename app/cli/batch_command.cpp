// puttkin-cli batch SESSION --out DIR [--jobs N] [--pipelines a,b] [--settings FILE] ...

#include <iomanip>
#include <iostream>

#include "app/cli/analysis_options.h"
#include "app/cli/commands.h"
#include "app/cli/options.h"
#include "app/cli/session_run.h"
#include "core/analysis/session_analysis.h"
#include "core/io/analysis_writer.h"
#include "core/io/session_file.h"

namespace puttkin::cli {

int runBatch(const Arguments& arguments) {
  OptionParser parser("batch", "SESSION --out DIR [options]");
  const auto* out =
      parser.text("--out", "DIR", "folder for one sub-folder per trial and the tables (required)");
  const auto* jobs = parser.number("--jobs", "N", "trials analysed at once (default: all cores)");
  const AnalysisOptions options = declareAnalysisOptions(parser);
  const std::vector<std::string>* positional = parser.positionals("SESSION", 1, 1);
  if (const auto exitCode = parser.parse(arguments)) return *exitCode;
  if (!*out) {
    std::cerr << "puttkin-cli batch: --out DIR is required\n";
    return 2;
  }
  return runGuarded("batch", [&] {
    const io::Session session = io::loadSession(positional->front());
    const ResolvedAnalysisOptions resolved = resolveAnalysisOptions(
        options, session.resolve(session.modelFile), analysis::staticCaptureOf(session),
        analysis::settingsFileOf(session));
    for (const std::string& note : resolved.model.notes) std::cout << "note: " << note << '\n';
    const std::filesystem::path outFolder(**out);
    const SessionRun run =
        analyseSession("batch", session, resolved, *jobs ? **jobs : 0.0, outFolder);
    io::writeSessionTables(outFolder, run.analysed);
    std::cout << run.analysed.size() << " of " << session.trials.size() << " trials analysed on "
              << run.threads << " threads in " << std::fixed << std::setprecision(2) << run.wall_s
              << " s; tables in " << (outFolder / "table.csv").string() << '\n';
    return run.failed == 0 ? 0 : 1;
  });
}

}  // namespace puttkin::cli
