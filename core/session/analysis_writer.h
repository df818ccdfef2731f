#pragma once
// The files `puttkin-cli analyze` writes for one trial, and those `batch`, `report --csv`
// and the workstation's export write for a session: a public contract, read by other tools
// (docs/ANALYSIS_OUTPUT.md, docs/REPORT.md). Names and keys stay stable; the JSON carries its
// version.
//
//   DIR/summary.json              "format": "puttkin-summary/1"
//   DIR/<pipeline>/<sensor>.csv   time_s,qw,qx,qy,qz,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s
//
// Trajectories are on the IMU clock (0 at the first shared IMU sample), one row per sample,
// orientation sensor-to-frame; the frame is the lab's when markers were given and the
// alignment succeeded, else the navigation frame (summary: pipelines.<name>.frame).
//
// Threads: no shared state; call from any thread, one writer per folder.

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

/// The trajectory `analysis` writes for pipeline index `pipeline` and sensor index `sensor`:
/// in the lab frame when validated with a successful alignment, else the navigation frame.
const Trajectory& outputTrajectory(const analysis::TrialAnalysis& analysis, std::size_t pipeline,
                                   std::size_t sensor);

/// Writes summary.json (every key in docs/ANALYSIS_OUTPUT.md; NaN values, e.g. an RMSE with
/// no samples, as null) and the trajectory CSVs into `folder` (created if needed), each file
/// atomically. Throws WriteError.
void writeTrialOutputs(const std::filesystem::path& folder,
                       const analysis::TrialAnalysis& analysis);

/// Writes every output of a session's analysed `trials` into `folder` (created if needed),
/// each file atomically: per trial `<trial name>/` with writeTrialOutputs, then table.csv
/// (analysis::rmseTable), runtimes.csv (analysis::runtimeTable), metrics.csv
/// (analysis::metricsTable) and consistency.csv (analysis::consistencyTable). `metrics` are
/// the trials' stroke metrics (analysis::computeTrialMetrics), parallel to `trials`. Throws
/// WriteError, and std::invalid_argument (nothing written) when `metrics` is not parallel.
void writeSessionOutputs(const std::filesystem::path& folder,
                         const std::vector<const analysis::TrialAnalysis*>& trials,
                         const std::vector<analysis::TrialMetrics>& metrics);
/// The same with the metrics computed here, with `metricSettings`.
void writeSessionOutputs(const std::filesystem::path& folder,
                         const std::vector<const analysis::TrialAnalysis*>& trials,
                         const analysis::StrokeMetricsSettings& metricSettings);

}  // namespace puttkin::io
