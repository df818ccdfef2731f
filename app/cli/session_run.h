#pragma once
// Every trial of a session analysed on several threads, as `batch` and `report` run them:
// one line per trial on stdout as it finishes, failures on stderr with the trial's name.

#include <cstddef>
#include <string>
#include <vector>

#include "app/cli/analysis_options.h"
#include "core/analysis/trial_analysis.h"
#include "core/session/session_file.h"

namespace puttkin::cli {

struct SessionRun {
  std::vector<analysis::TrialAnalysis> analysed;  ///< in session order, failed trials left out
  std::size_t failed = 0;
  std::size_t threads = 0;
  double wall_s = 0.0;
};

/// Analyses every trial of `session` on `jobs` threads (0: all cores; never more than there
/// are trials). `command` names the caller in error lines.
SessionRun analyseSession(const std::string& command, const io::Session& session,
                          const ResolvedAnalysisOptions& options, double jobs);

/// The analysed trials of `run`, in session order (for io::writeSessionOutputs and the report).
std::vector<const analysis::TrialAnalysis*> analysedTrials(const SessionRun& run);

}  // namespace puttkin::cli
