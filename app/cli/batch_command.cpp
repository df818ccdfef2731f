// puttkin-cli batch SESSION --out DIR [--jobs N] [--pipelines a,b] [--settings FILE] ...

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <thread>

#include "app/cli/analysis_options.h"
#include "app/cli/commands.h"
#include "app/cli/options.h"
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
    const auto started = std::chrono::steady_clock::now();
    const io::Session session = io::loadSession(positional->front());
    const ResolvedAnalysisOptions resolved = resolveAnalysisOptions(
        options, session.resolve(session.modelFile), analysis::staticCaptureOf(session),
        analysis::settingsFileOf(session));
    for (const std::string& note : resolved.model.notes) std::cout << "note: " << note << '\n';
    const std::filesystem::path outFolder(**out);

    const std::size_t trialCount = session.trials.size();
    std::vector<std::optional<analysis::TrialAnalysis>> results(trialCount);
    std::vector<std::string> errors(trialCount);
    std::atomic<std::size_t> next{0};
    std::mutex printing;
    auto worker = [&] {
      for (std::size_t t = next++; t < trialCount; t = next++) {
        const io::SessionTrial& trial = session.trials[t];
        try {
          analysis::TrialAnalysis result =
              analysis::analyzeSessionTrial(session, t, resolved.model.model, resolved.settings,
                                            resolved.pipelines, resolved.readOptions);
          io::writeTrialOutputs(outFolder / trial.name, result);
          const std::lock_guard<std::mutex> lock(printing);
          printTrialLine(std::cout, result);
          results[t] = std::move(result);
        } catch (const std::exception& error) {
          errors[t] = error.what();
          const std::lock_guard<std::mutex> lock(printing);
          std::cerr << "puttkin-cli batch: trial " << trial.name << ": " << error.what() << '\n';
        }
      }
    };
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const auto threadCount = static_cast<std::size_t>(std::clamp<double>(
        *jobs ? **jobs : cores, 1.0, static_cast<double>(std::max<std::size_t>(1, trialCount))));
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < threadCount; ++i) threads.emplace_back(worker);
    for (std::thread& thread : threads) thread.join();

    std::vector<analysis::TrialAnalysis> analysed;
    for (auto& result : results) {
      if (result) analysed.push_back(std::move(*result));
    }
    io::writeSessionTables(outFolder, analysed);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const std::size_t failed = trialCount - analysed.size();
    std::cout << analysed.size() << " of " << trialCount << " trials analysed on " << threadCount
              << " threads in " << std::fixed << std::setprecision(2) << wall_s << " s; tables in "
              << (outFolder / "table.csv").string() << '\n';
    return failed == 0 ? 0 : 1;
  });
}

}  // namespace puttkin::cli
