// puttkin-cli batch SESSION --out DIR [--jobs N] [--pipelines a,b] [--settings FILE] ...
//                   [--corrected-model FILE]

#include <algorithm>
#include <iomanip>
#include <iostream>

#include "app/cli/analysis_options.h"
#include "app/cli/commands.h"
#include "app/cli/options.h"
#include "app/cli/session_run.h"
#include "core/estimation/fused_smoother.h"
#include "core/io/putter_model_json.h"
#include "core/session/analysis_writer.h"
#include "core/session/session_analysis.h"
#include "core/session/session_file.h"

namespace puttkin::cli {

namespace {

/// Writes `model` with the session's pooled fused mount correction to `file` and says what it
/// pooled. Throws std::runtime_error when no trial's fused solve converged.
void writeSessionCorrectedModel(const std::string& file, const model::PutterModel& model,
                                const SessionRun& run) {
  const analysis::SessionMountCorrection pooled =
      analysis::sessionMountCorrection(analysedTrials(run));
  if (pooled.trials.empty()) {
    throw std::runtime_error("--corrected-model: no trial's fused solve converged");
  }
  model::PutterModelDocument corrected;
  corrected.model = estimation::applyMountCorrections(model, pooled.corrections);
  model::savePutterModel(file, corrected);
  std::cout << "corrected model: " << file << " (median of " << pooled.trials.size() << " of "
            << run.analysed.size() << " trials)\n";
  for (const estimation::MountCorrection& correction : pooled.corrections) {
    std::cout << "  " << correction.sensor << " mount turned by " << std::fixed
              << std::setprecision(2) << correction.rotation_deg.norm() << " deg ("
              << correction.rotation_deg.x() << ", " << correction.rotation_deg.y() << ", "
              << correction.rotation_deg.z() << ")\n";
  }
}

}  // namespace

int runBatch(const Arguments& arguments) {
  OptionParser parser("batch", "SESSION --out DIR [options]");
  const auto* out =
      parser.text("--out", "DIR",
                  "folder for one sub-folder per trial, the tables and the stroke metrics "
                  "(required)");
  const auto* jobs = parser.number("--jobs", "N", "trials analysed at once (default: all cores)");
  const AnalysisOptions options = declareAnalysisOptions(parser);
  const auto* correctedModel = parser.text(
      "--corrected-model", "FILE",
      "write the model used with the session's fused mount correction applied (the median "
      "over the trials whose fused solve converged; needs the fused pipeline)");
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
    const bool runsFused = std::find(resolved.pipelines.begin(), resolved.pipelines.end(),
                                     "fused") != resolved.pipelines.end();
    if (*correctedModel && !runsFused) {
      throw std::invalid_argument("--corrected-model needs the fused pipeline's estimates");
    }
    const std::filesystem::path outFolder(**out);
    const SessionRun run = analyseSession("batch", session, resolved, *jobs ? **jobs : 0.0);
    io::writeSessionOutputs(outFolder, analysedTrials(run), resolved.settings.metrics);
    if (*correctedModel) writeSessionCorrectedModel(**correctedModel, resolved.model.model, run);
    std::cout << run.analysed.size() << " of " << session.trials.size() << " trials analysed on "
              << run.threads << " threads in " << std::fixed << std::setprecision(2) << run.wall_s
              << " s; tables in " << (outFolder / "table.csv").string() << '\n';
    return run.failed == 0 ? 0 : 1;
  });
}

}  // namespace puttkin::cli
