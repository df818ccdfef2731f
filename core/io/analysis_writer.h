#pragma once
// The files `puttkin-cli analyze` writes for one trial: a public contract, read by other
// tools (docs/ANALYSIS_OUTPUT.md). Names and keys stay stable; the JSON carries its version.
//
//   DIR/summary.json              "format": "puttkin-summary/1"
//   DIR/<pipeline>/<sensor>.csv   time_s,qw,qx,qy,qz,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s
//
// Trajectories are on the IMU clock (0 at the first shared IMU sample), one row per sample,
// orientation sensor-to-frame; the frame is the lab's when markers were given and the
// alignment succeeded, else the navigation frame (summary: pipelines.<name>.frame).

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "core/analysis/trial_analysis.h"
#include "core/analysis/trial_metrics.h"
#include "core/data/trajectory.h"

namespace puttkin::io {

inline constexpr const char* kSummaryFormat = "puttkin-summary/1";

/// The trajectory CSV header of the contract.
const std::vector<std::string>& trajectoryCsvHeader();

/// A trajectory as contract CSV text (12 significant digits; NaN as an empty cell).
std::string formatTrajectoryCsv(const Trajectory& trajectory);

/// The summary document of `analysis` (see docs/ANALYSIS_OUTPUT.md for every key). NaN
/// values (an RMSE with no samples) are null.
nlohmann::ordered_json summaryJson(const analysis::TrialAnalysis& analysis);

/// The trajectory `analysis` writes for pipeline index `pipeline` and sensor index `sensor`:
/// in the lab frame when validated with a successful alignment, else the navigation frame.
const Trajectory& outputTrajectory(const analysis::TrialAnalysis& analysis, std::size_t pipeline,
                                   std::size_t sensor);

/// Writes summary.json and the trajectory CSVs into `folder` (created if needed), each file
/// atomically. Throws WriteError.
void writeTrialOutputs(const std::filesystem::path& folder,
                       const analysis::TrialAnalysis& analysis);

/// Writes table.csv (analysis::rmseTable) and runtimes.csv (analysis::runtimeTable) of
/// `trials` into `folder` (created if needed), atomically (docs/ANALYSIS_OUTPUT.md). Throws
/// WriteError.
void writeSessionTables(const std::filesystem::path& folder,
                        const std::vector<analysis::TrialAnalysis>& trials);

/// Writes metrics.csv (analysis::metricsTable) and consistency.csv
/// (analysis::consistencyTable) of `metrics` into `folder` (created if needed), atomically
/// (docs/REPORT.md). Throws WriteError.
void writeMetricTables(const std::filesystem::path& folder,
                       const std::vector<analysis::TrialMetrics>& metrics);

}  // namespace puttkin::io
