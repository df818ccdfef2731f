#pragma once
// The options `analyze` and `batch` share (model, static capture, pipelines, settings, rate),
// their resolution into core values, and the error handling both use.

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "core/analysis/trial_analysis.h"
#include "core/io/imu_readers.h"
#include "core/session/settings_file.h"
#include "core/session/trial_files.h"

namespace puttkin::cli {

struct AnalysisOptions {
  const std::optional<std::string>* model = nullptr;
  const std::optional<std::string>* staticCapture = nullptr;
  const std::optional<std::string>* pipelines = nullptr;
  const std::optional<std::string>* settings = nullptr;
  const std::optional<double>* rate_hz = nullptr;
};

/// Declares --model, --static, --pipelines, --settings and --rate on `parser`.
AnalysisOptions declareAnalysisOptions(OptionParser& parser);

struct ResolvedAnalysisOptions {
  analysis::PreparedModel model;
  analysis::AnalysisSettings settings;
  std::vector<std::string> pipelines;
  io::ImuReadOptions readOptions;
};

/// Loads the model (the bundled blade putter by default; calibrated with --static), the
/// settings file, and checks the pipeline names. `defaultModel`/`defaultStatic`/
/// `defaultSettings` are used when the options are absent (batch: the session's files).
/// Throws as the readers do and std::invalid_argument for an unknown pipeline.
ResolvedAnalysisOptions resolveAnalysisOptions(
    const AnalysisOptions& options, const std::optional<std::filesystem::path>& defaultModel = {},
    const std::optional<std::filesystem::path>& defaultStatic = {},
    const std::optional<std::filesystem::path>& defaultSettings = {});

/// Runs `body`, turning every exception into a message on stderr: exit 1 for bad input
/// files (ReadError, invalid input), 3 for a failure to write, 1 otherwise.
int runGuarded(const std::string& command, const std::function<int()>& body);

/// One line per trial: name, then per pipeline its status, runtime and (with markers) the
/// swing position RMSE of every sensor.
void printTrialLine(std::ostream& out, const analysis::TrialAnalysis& trial);

}  // namespace puttkin::cli
