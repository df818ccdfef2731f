// puttkin-cli simulate --trials N --seed S --out DIR [options]

#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/options.h"
#include "core/common/resources.h"
#include "core/io/read_error.h"
#include "core/sim/session_writer.h"

namespace puttkin::cli {

int runSimulate(const Arguments& arguments) {
  OptionParser parser("simulate", "--out DIR [--trials N] [--seed S] [options]");
  const auto* out = parser.text("--out", "DIR", "folder to write the session into (required)");
  const auto* trials = parser.number("--trials", "N", "number of strokes (default 22)");
  const auto* seed = parser.number("--seed", "S", "random seed (default 1)");
  const auto* modelFile =
      parser.text("--model", "FILE", "nominal putter model (default: bundled blade putter)");
  const auto* imuRate = parser.number("--imu-rate", "HZ", "IMU output rate (default 100)");
  const auto* markerRate = parser.number("--marker-rate", "HZ", "marker system rate (default 100)");
  const auto* errorScale =
      parser.number("--error-scale", "K", "IMU errors and marker noise times K (default 1)");
  const bool* perfect = parser.flag("--perfect", "perfect IMUs: no noise, bias or axis errors");
  const bool* c3d = parser.flag("--c3d", "write the trials' markers as C3D instead of Vicon CSV");
  const auto* dropped =
      parser.number("--dropped-packets", "N", "packets lost from each head IMU file (default 0)");
  const auto* markerNoise = parser.number(
      "--marker-noise", "MM", "marker noise per coordinate, mm, 1 sigma (default 0.3 times K)");
  const auto* markerGaps = parser.number(
      "--marker-gaps", "N", "mean marker occlusions per trial, 0.03-0.35 s each (default 3)");
  const auto* name = parser.text("--name", "TEXT", "session name");
  if (const auto exitCode = parser.parse(arguments)) return *exitCode;
  if (!*out) {
    std::cerr << "puttkin-cli simulate: --out DIR is required\n";
    return 2;
  }
  sim::SessionSimulationSettings settings;
  if (*trials) settings.trials = static_cast<int>(**trials);
  if (*seed) settings.seed = static_cast<std::uint64_t>(**seed);
  if (*imuRate) settings.trial.imuRate_hz = **imuRate;
  if (*markerRate) settings.trial.markers.rate_hz = **markerRate;
  if (*errorScale) {
    settings.trial.imuErrors = settings.trial.imuErrors.scaled(**errorScale);
    settings.trial.markers.noise_m *= **errorScale;
  }
  if (*perfect) settings.trial.imuErrors = sim::ImuErrorModel::perfect();
  settings.markersAsC3d = *c3d;
  if (*dropped) settings.droppedPacketsPerTrial = static_cast<int>(**dropped);
  if (*markerGaps) settings.trial.markers.meanGapsPerTrial = **markerGaps;
  if (*markerNoise) settings.trial.markers.noise_m = **markerNoise / 1000.0;
  if (*name) settings.name = **name;
  if (settings.trials < 1 || settings.trials > 10000) {
    std::cerr << "puttkin-cli simulate: --trials must be between 1 and 10000\n";
    return 2;
  }
  if (!(settings.trial.markers.noise_m >= 0.0 && settings.trial.markers.noise_m <= 0.1)) {
    std::cerr << "puttkin-cli simulate: --marker-noise must be between 0 and 100 mm\n";
    return 2;
  }
  if (!(settings.trial.markers.meanGapsPerTrial >= 0.0 &&
        settings.trial.markers.meanGapsPerTrial <= 1000.0)) {
    std::cerr << "puttkin-cli simulate: --marker-gaps must be between 0 and 1000\n";
    return 2;
  }
  try {
    const auto model = model::loadPutterModel(
        *modelFile ? std::filesystem::path(**modelFile) : findResource("models/blade_putter.json"));
    const auto result = sim::writeSimulatedSession(model, settings, **out, [](int done, int total) {
      std::cerr << "\rsimulated trial " << done << "/" << total << std::flush;
      return true;
    });
    std::cerr << '\n';
    std::cout << result.sessionFile.string() << '\n';
    return 0;
  } catch (const io::ReadError& error) {
    std::cerr << "puttkin-cli simulate: " << error.what() << '\n';
    return 1;
  }
}

}  // namespace puttkin::cli
