#include "app/cli/analysis_options.h"

#include <iomanip>
#include <iostream>
#include <sstream>

#include "core/common/resources.h"
#include "core/estimation/phase_segmentation.h"
#include "core/io/atomic_file.h"
#include "core/io/read_error.h"
#include "core/model/calibration.h"

namespace puttkin::cli {

AnalysisOptions declareAnalysisOptions(OptionParser& parser) {
  AnalysisOptions options;
  options.model = parser.text("--model", "FILE", "putter model (default: bundled blade putter)");
  options.staticCapture =
      parser.text("--static", "FILE", "static marker capture: calibrate the model from it first");
  options.pipelines = parser.text(
      "--pipelines", "LIST", "comma-separated pipelines (default standard,partial,proposed,fused)");
  options.settings =
      parser.text("--settings", "FILE", "settings file (puttkin-settings/1; docs/SETTINGS.md)");
  options.rate_hz =
      parser.number("--rate", "HZ", "IMU rate for files without a clock of their own");
  return options;
}

ResolvedAnalysisOptions resolveAnalysisOptions(
    const AnalysisOptions& options, const std::optional<std::filesystem::path>& defaultModel,
    const std::optional<std::filesystem::path>& defaultStatic,
    const std::optional<std::filesystem::path>& defaultSettings) {
  ResolvedAnalysisOptions resolved;
  std::filesystem::path modelFile;
  if (*options.model) {
    modelFile = **options.model;
  } else if (defaultModel) {
    modelFile = *defaultModel;
  } else {
    modelFile = findResource("models/blade_putter.json");
  }
  std::optional<std::filesystem::path> staticCapture = defaultStatic;
  if (*options.staticCapture) staticCapture = std::filesystem::path(**options.staticCapture);
  resolved.model = analysis::prepareModel(modelFile, staticCapture);
  if (*options.settings) {
    resolved.settings = io::loadSettings(**options.settings);
  } else if (defaultSettings) {
    resolved.settings = io::loadSettings(*defaultSettings);
  }
  resolved.pipelines = estimation::pipelineNames();
  if (*options.pipelines) {
    resolved.pipelines.clear();
    std::stringstream list(**options.pipelines);
    std::string name;
    while (std::getline(list, name, ',')) {
      resolved.pipelines.push_back(estimation::findPipeline(name).name);
    }
    if (resolved.pipelines.empty()) throw std::invalid_argument("--pipelines names no pipeline");
  }
  resolved.readOptions.rate_hz = *options.rate_hz;
  return resolved;
}

int runGuarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const io::WriteError& error) {
    std::cerr << "puttkin-cli " << command << ": " << error.what() << '\n';
    return 3;
  } catch (const std::exception& error) {
    std::cerr << "puttkin-cli " << command << ": " << error.what() << '\n';
    return 1;
  }
}

void printTrialLine(std::ostream& out, const analysis::TrialAnalysis& trial) {
  out << trial.trialName << ':';
  for (std::size_t p = 0; p < trial.pipelines.size(); ++p) {
    const estimation::PipelineResult& result = trial.pipelines[p];
    out << "  " << result.pipeline << ' ' << estimation::toString(result.status) << ' '
        << std::fixed << std::setprecision(3) << result.runtime_s << " s";
    if (p < trial.validations.size()) {
      out << " swing position RMSE";
      for (const validation::SensorValidation& sensor : trial.validations[p].sensors) {
        out << ' ' << sensor.sensor << ' ' << std::setprecision(1)
            << sensor.metrics.window.position_m * 1000.0 << " mm";
      }
    }
  }
  out << '\n';
}

}  // namespace puttkin::cli
