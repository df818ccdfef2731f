#pragma once
// Helpers shared by the tests: where the external real files are, and skipping when absent.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/data/provenance.h"
#include "core/data/trajectory.h"
#include "core/io/read_error.h"
#include "core/sim/stroke_simulator.h"

namespace puttkin::test {

/// The bundled nominal putter model (resources/models/blade_putter.json, set by CMake).
inline std::filesystem::path bundledPutterModelFile() {
  return std::filesystem::path(PUTTKIN_RESOURCES_DIR) / "models" / "blade_putter.json";
}

/// Every sensor's true trajectory of a simulated trial (model sensor order, the truth's clock).
inline std::vector<Trajectory> truthTrajectories(const sim::TrialTruth& truth) {
  std::vector<Trajectory> trajectories;
  for (const sim::SensorTruth& sensor : truth.sensors) {
    Trajectory trajectory;
    trajectory.time_s = truth.time_s;
    trajectory.orientation = sensor.orientation;
    trajectory.position_m = sensor.position_m;
    trajectory.velocity_m_s = sensor.velocity_m_s;
    trajectories.push_back(std::move(trajectory));
  }
  return trajectories;
}

/// The ReadError `action` throws (fails the test when it throws none).
template <typename Action>
io::ReadError readErrorOf(Action action) {
  try {
    action();
  } catch (const io::ReadError& error) {
    return error;
  }
  ADD_FAILURE() << "no ReadError thrown";
  return io::ReadError::atLine("", 0, "none");
}

/// Whether any of the reader's warnings contains `text`.
inline bool hasWarningContaining(const Provenance& provenance, const std::string& text) {
  for (const ReadWarning& warning : provenance.warnings) {
    if (warning.message.find(text) != std::string::npos) return true;
  }
  return false;
}

/// The same for a recording (anything with a `provenance`).
template <typename Recording>
bool hasWarningContaining(const Recording& recording, const std::string& text) {
  return hasWarningContaining(recording.provenance, text);
}

/// Absolute path of a file under ../shared/data/external (set by CMake).
inline std::filesystem::path externalData(const std::string& relative) {
  return std::filesystem::path(PUTTKIN_EXTERNAL_DATA_DIR) / relative;
}

/// A trajectory at rest at the origin: `samples` samples 0.01 s apart, identity orientation.
inline Trajectory restingTrajectory(std::size_t samples) {
  Trajectory trajectory;
  for (std::size_t k = 0; k < samples; ++k) {
    trajectory.time_s.push_back(0.01 * static_cast<double>(k));
  }
  trajectory.orientation.assign(samples, Eigen::Quaterniond::Identity());
  trajectory.position_m.setZero(static_cast<Eigen::Index>(samples), 3);
  trajectory.velocity_m_s.setZero(static_cast<Eigen::Index>(samples), 3);
  return trajectory;
}

}  // namespace puttkin::test

/// Skips the current test (with the reason printed) when an external file is absent.
#define PUTTKIN_REQUIRE_EXTERNAL(path)                                  \
  do {                                                                  \
    if (!std::filesystem::exists(path)) {                               \
      GTEST_SKIP() << "external test data absent: " << (path).string(); \
    }                                                                   \
  } while (false)
