#pragma once
// Writes a simulated session in the formats users bring: one Xsens MT Manager text file per
// IMU and a Vicon Nexus CSV (or C3D) per trial, a static calibration capture, the nominal
// model, the session file, and the truth (docs/SIMULATOR.md).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"

namespace puttkin::sim {

struct SessionSimulationSettings {
  std::string name = "simulated session";
  int trials = 22;  ///< the thesis' protocol
  std::uint64_t seed = 1;
  TrialSimulationSettings trial;   ///< rates, IMU errors, markers, ring
  ModelPerturbation putter;        ///< the real putter vs its hand-measured model
  double staticCapture_s = 3.0;    ///< length of the calibration capture
  bool markersAsC3d = false;       ///< C3D instead of Vicon CSV for the trials
  int droppedPacketsPerTrial = 0;  ///< packets left out of the head IMU file (Awinda losses)
};

/// Called after each trial with (trials done, trials in all); return false to cancel.
using SessionProgress = std::function<bool(int done, int total)>;

struct SessionWriteResult {
  std::filesystem::path sessionFile;
  int trialsWritten = 0;
  bool cancelled = false;
};

/// Simulates and writes the session into `folder` (created if needed; a relative one is taken
/// from the working directory). The session file names its files relative to its own folder.
/// The nominal model is written as given; the trials use a putter perturbed from it (saved in
/// truth/). Throws std::invalid_argument for bad settings and io::WriteError when a file
/// cannot be written.
SessionWriteResult writeSimulatedSession(const model::PutterModelDocument& nominal,
                                         const SessionSimulationSettings& settings,
                                         const std::filesystem::path& folder,
                                         const SessionProgress& progress = {});

}  // namespace puttkin::sim
