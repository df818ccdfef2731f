#include "app/cli/session_run.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "core/session/session_analysis.h"

namespace puttkin::cli {

SessionRun analyseSession(const std::string& command, const io::Session& session,
                          const ResolvedAnalysisOptions& options, double jobs) {
  const auto started = std::chrono::steady_clock::now();
  const std::size_t trialCount = session.trials.size();
  std::vector<std::optional<analysis::TrialAnalysis>> results(trialCount);
  std::atomic<std::size_t> next{0};
  std::mutex printing;
  auto worker = [&] {
    for (std::size_t t = next++; t < trialCount; t = next++) {
      const io::SessionTrial& trial = session.trials[t];
      try {
        analysis::TrialAnalysis result =
            analysis::analyzeSessionTrial(session, t, options.model.model, options.settings,
                                          options.pipelines, options.readOptions);
        const std::lock_guard<std::mutex> lock(printing);
        printTrialLine(std::cout, result);
        results[t] = std::move(result);
      } catch (const std::exception& error) {
        const std::lock_guard<std::mutex> lock(printing);
        std::cerr << "puttkin-cli " << command << ": trial " << trial.name << ": " << error.what()
                  << '\n';
      }
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  SessionRun run;
  run.threads = static_cast<std::size_t>(std::clamp<double>(
      jobs > 0.0 ? jobs : cores, 1.0, static_cast<double>(std::max<std::size_t>(1, trialCount))));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < run.threads; ++i) threads.emplace_back(worker);
  for (std::thread& thread : threads) thread.join();
  for (auto& result : results) {
    if (result) run.analysed.push_back(std::move(*result));
  }
  run.failed = trialCount - run.analysed.size();
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return run;
}

std::vector<const analysis::TrialAnalysis*> analysedTrials(const SessionRun& run) {
  std::vector<const analysis::TrialAnalysis*> trials;
  for (const analysis::TrialAnalysis& trial : run.analysed) trials.push_back(&trial);
  return trials;
}

}  // namespace puttkin::cli
