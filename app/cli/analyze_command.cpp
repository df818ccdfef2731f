// puttkin-cli analyze --imu SENSOR=FILE ... --out DIR [--model FILE] [--markers FILE]
//                     [--static FILE] [--pipelines a,b] [--settings FILE] [--rate HZ]
//                     [--corrected-model FILE]

#include <algorithm>
#include <iostream>
#include <map>
#include <sstream>

#include "app/cli/analysis_options.h"
#include "app/cli/commands.h"
#include "app/cli/options.h"
#include "core/analysis/trial_analysis.h"
#include "core/estimation/fused_smoother.h"
#include "core/io/putter_model_json.h"
#include "core/session/analysis_writer.h"
#include "core/session/trial_files.h"

namespace puttkin::cli {

int runAnalyze(const Arguments& arguments) {
  OptionParser parser("analyze", "--imu SENSOR=FILE [--imu SENSOR=FILE ...] --out DIR [options]");
  const auto* imus = parser.repeated("--imu", "SENSOR=FILE",
                                     "IMU file of one model sensor (once per sensor; required)");
  const auto* out =
      parser.text("--out", "DIR", "folder for summary.json and trajectories (required)");
  const AnalysisOptions options = declareAnalysisOptions(parser);
  const auto* markers =
      parser.text("--markers", "FILE", "marker recording (Vicon CSV or C3D) to validate against");
  const auto* name = parser.text("--name", "TEXT",
                                 "trial name in the summary (default: the output folder's name)");
  const auto* correctedModel =
      parser.text("--corrected-model", "FILE",
                  "write the model used (calibrated with --static) with the fused smoother's mount "
                  "corrections applied, for later trials (needs the fused pipeline)");
  if (const auto exitCode = parser.parse(arguments)) return *exitCode;
  if (!*out || imus->empty()) {
    std::cerr << "puttkin-cli analyze: --imu SENSOR=FILE and --out DIR are required\n";
    return 2;
  }
  std::map<std::string, std::filesystem::path> imuFiles;
  for (const std::string& value : *imus) {
    const std::size_t equals = value.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == value.size()) {
      std::cerr << "puttkin-cli analyze: --imu expects SENSOR=FILE, got '" << value << "'\n";
      return 2;
    }
    imuFiles[value.substr(0, equals)] = value.substr(equals + 1);
  }
  return runGuarded("analyze", [&] {
    const ResolvedAnalysisOptions resolved = resolveAnalysisOptions(options);
    const std::optional<std::filesystem::path> markerFile =
        *markers ? std::optional<std::filesystem::path>(**markers) : std::nullopt;
    analysis::TrialRecordings recordings = analysis::readTrialRecordings(
        resolved.model.model, imuFiles, markerFile, resolved.readOptions);
    const std::filesystem::path outFolder(**out);
    const std::string trialName =
        *name ? **name
              : std::filesystem::absolute(outFolder).lexically_normal().filename().string();
    analysis::TrialAnalysis result = analysis::analyzeTrial(
        trialName, resolved.model.model, std::move(recordings.imus),
        recordings.markers ? &*recordings.markers : nullptr, resolved.settings, resolved.pipelines);
    result.notes.insert(result.notes.begin(), resolved.model.notes.begin(),
                        resolved.model.notes.end());
    io::writeTrialOutputs(outFolder, result);
    if (*correctedModel) {
      const auto fused = std::find_if(
          result.pipelines.begin(), result.pipelines.end(),
          [](const estimation::PipelineResult& p) { return !p.mountCorrections.empty(); });
      if (fused == result.pipelines.end()) {
        throw std::invalid_argument("--corrected-model needs the fused pipeline's estimate");
      }
      model::PutterModelDocument corrected;
      corrected.model =
          estimation::applyMountCorrections(resolved.model.model, fused->mountCorrections);
      model::savePutterModel(**correctedModel, corrected);
      std::cout << "corrected model: " << **correctedModel << '\n';
    }
    printTrialLine(std::cout, result);
    for (const std::string& note : result.notes) std::cout << "  note: " << note << '\n';
    return 0;
  });
}

}  // namespace puttkin::cli
