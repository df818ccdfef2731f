#include "core/session/analysis_writer.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>
#include <system_error>

#include "core/analysis/session_table.h"
#include "core/common/units.h"
#include "core/io/atomic_file.h"
#include "core/io/csv_table_writer.h"

namespace puttkin::io {
namespace {

nlohmann::ordered_json number(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json vector3(const Eigen::Vector3d& v) {
  return nlohmann::ordered_json::array({number(v.x()), number(v.y()), number(v.z())});
}

nlohmann::ordered_json range(const estimation::SampleRange& r) {
  return {{"begin_s", r.begin_s}, {"end_s", r.end_s}, {"samples", r.size()}};
}

nlohmann::ordered_json rmse(const validation::ValidationMetrics& metrics) {
  return {
      {"orientation_deg",
       {{"swing", number(metrics.window.orientation_deg())},
        {"trial", number(metrics.wholeTrial.orientation_deg())}}},
      {"position_m",
       {{"swing", number(metrics.window.position_m)},
        {"trial", number(metrics.wholeTrial.position_m)}}},
      {"velocity_m_s",
       {{"swing", number(metrics.window.velocity_m_s)},
        {"trial", number(metrics.wholeTrial.velocity_m_s)}}},
  };
}

bool inLab(const analysis::TrialAnalysis& analysis, std::size_t pipeline) {
  return pipeline < analysis.validations.size() && analysis.validations[pipeline].alignment.ok();
}

}  // namespace

const std::vector<std::string>& trajectoryCsvHeader() {
  static const std::vector<std::string> header = {
      "time_s", "qw", "qx", "qy", "qz", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s"};
  return header;
}

std::string formatTrajectoryCsv(const Trajectory& trajectory) {
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(trajectory.size()), 11);
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    const Eigen::Quaterniond& q = trajectory.orientation[k];
    rows.row(r) << trajectory.time_s[k], q.w(), q.x(), q.y(), q.z(), trajectory.position_m(r, 0),
        trajectory.position_m(r, 1), trajectory.position_m(r, 2), trajectory.velocity_m_s(r, 0),
        trajectory.velocity_m_s(r, 1), trajectory.velocity_m_s(r, 2);
  }
  return formatCsvTable(trajectoryCsvHeader(), rows, 12);
}

const Trajectory& outputTrajectory(const analysis::TrialAnalysis& analysis, std::size_t pipeline,
                                   std::size_t sensor) {
  if (inLab(analysis, pipeline)) {
    return analysis.validations[pipeline].sensors.at(sensor).estimateInLab;
  }
  return analysis.pipelines.at(pipeline).sensors.at(sensor).trajectory;
}

namespace {

/// The summary document of `analysis` (docs/ANALYSIS_OUTPUT.md).
nlohmann::ordered_json summaryJson(const analysis::TrialAnalysis& analysis) {
  const estimation::EstimationInput& input = analysis.input;
  const estimation::PhaseSegmentation& phases = input.phases;
  nlohmann::ordered_json summary;
  summary["format"] = kSummaryFormat;
  summary["program"] = {{"name", "puttkin"}, {"version", PUTTKIN_VERSION}};
  summary["trial"] = analysis.trialName;
  const ImuRecording& first = input.imus.front();
  summary["imu"] = {{"rate_hz", first.rate_hz},
                    {"samples", first.size()},
                    {"duration_s", first.duration_s()},
                    {"sensors", nlohmann::ordered_json::array()}};
  for (const model::Sensor& sensor : input.model.sensors)
    summary["imu"]["sensors"].push_back(sensor.name);
  if (analysis.reference) {
    const validation::TimeSyncResult& sync = analysis.reference->sync;
    summary["sync"] = {{"status", validation::toString(sync.status)},
                       {"offset_s", number(sync.offset_s)},
                       {"offsetStandardError_s", number(sync.offsetStandardError_s)},
                       {"peakCorrelation", number(sync.peakCorrelation)},
                       {"message", sync.message}};
  } else {
    summary["sync"] = {{"status", "no markers"}, {"offset_s", nullptr}};
  }
  summary["phases"] = {{"staticBefore", range(phases.staticBefore)},
                       {"swing", range(phases.swing)},
                       {"staticAfter", range(phases.staticAfter)},
                       {"top_s", phases.top.time_s},
                       {"impact_s", phases.impact.time_s}};
  nlohmann::ordered_json pipelines = nlohmann::ordered_json::object();
  for (std::size_t p = 0; p < analysis.pipelines.size(); ++p) {
    const estimation::PipelineResult& result = analysis.pipelines[p];
    nlohmann::ordered_json entry;
    entry["status"] = estimation::toString(result.status);
    entry["message"] = result.message;
    entry["runtime_s"] = result.runtime_s;
    entry["evaluations"] = result.evaluations;
    entry["objective_deg2"] = number(result.objective_deg2);
    entry["maxViolation"] = number(result.maxViolation);
    entry["frame"] = inLab(analysis, p) ? "lab" : "navigation";
    if (p < analysis.validations.size()) {
      const validation::FrameAlignment& alignment = analysis.validations[p].alignment;
      entry["alignment"] = {
          {"status", validation::toString(alignment.status)},
          {"yaw_deg", number(alignment.yaw_rad * kRadToDeg)},
          {"headingResidualRms_deg", number(alignment.headingResidualRms_rad * kRadToDeg)},
          {"positionResidualRms_m", number(alignment.positionResidualRms_m)}};
    }
    entry["constraints"] = nlohmann::ordered_json::array();
    for (const estimation::ConstraintReport& c : result.constraints) {
      entry["constraints"].push_back({{"name", c.name},
                                      {"lower", c.lower},
                                      {"upper", c.upper},
                                      {"minimum", number(c.minimum)},
                                      {"maximum", number(c.maximum)},
                                      {"violation", number(c.violation)}});
    }
    if (!result.mountCorrections.empty()) {
      entry["mountCorrections"] = nlohmann::ordered_json::array();
      for (const estimation::MountCorrection& c : result.mountCorrections) {
        entry["mountCorrections"].push_back({{"sensor", c.sensor},
                                             {"rotation_deg", vector3(c.rotation_deg)},
                                             {"leverArm_m", vector3(c.leverArm_m)}});
      }
    }
    nlohmann::ordered_json sensors = nlohmann::ordered_json::object();
    for (std::size_t s = 0; s < result.sensors.size(); ++s) {
      const estimation::SensorEstimate& estimate = result.sensors[s];
      nlohmann::ordered_json sensor = {
          {"beta", estimate.beta_rad_s},
          {"gyro_bias_rad_s", vector3(estimate.gyroBias_rad_s)},
          {"acc_bias_m_s2", vector3(estimate.accBias_m_s2)},
          {"trajectory", result.pipeline + "/" + estimate.sensor + ".csv"}};
      if (p < analysis.validations.size())
        sensor["rmse"] = rmse(analysis.validations[p].sensors.at(s).metrics);
      sensors[estimate.sensor] = std::move(sensor);
    }
    entry["sensors"] = std::move(sensors);
    pipelines[result.pipeline] = std::move(entry);
  }
  summary["pipelines"] = std::move(pipelines);
  summary["notes"] = analysis.notes;
  return summary;
}

/// Creates `folder` and its parents; throws WriteError naming it.
void createFolder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw WriteError(folder, "cannot create the folder: " + error.message());
}
}  // namespace

void writeTrialOutputs(const std::filesystem::path& folder,
                       const analysis::TrialAnalysis& analysis) {
  createFolder(folder);
  for (std::size_t p = 0; p < analysis.pipelines.size(); ++p) {
    const estimation::PipelineResult& result = analysis.pipelines[p];
    const std::filesystem::path pipelineFolder = folder / result.pipeline;
    createFolder(pipelineFolder);
    for (std::size_t s = 0; s < result.sensors.size(); ++s) {
      writeFileAtomically(pipelineFolder / (result.sensors[s].sensor + ".csv"),
                          formatTrajectoryCsv(outputTrajectory(analysis, p, s)));
    }
  }
  writeFileAtomically(folder / "summary.json", summaryJson(analysis).dump(2) + "\n");
}

void writeSessionOutputs(const std::filesystem::path& folder,
                         const std::vector<const analysis::TrialAnalysis*>& trials,
                         const std::vector<analysis::TrialMetrics>& metrics) {
  if (metrics.size() != trials.size()) {
    throw std::invalid_argument("session outputs: metrics for " + std::to_string(metrics.size()) +
                                " trials, " + std::to_string(trials.size()) + " trials");
  }
  createFolder(folder);
  for (const analysis::TrialAnalysis* trial : trials) {
    writeTrialOutputs(folder / trial->trialName, *trial);
  }
  writeFileAtomically(folder / "table.csv", formatCsv(analysis::rmseTable(trials)));
  writeFileAtomically(folder / "runtimes.csv", formatCsv(analysis::runtimeTable(trials)));
  writeFileAtomically(folder / "metrics.csv", formatCsv(analysis::metricsTable(metrics)));
  writeFileAtomically(folder / "consistency.csv", formatCsv(analysis::consistencyTable(metrics)));
}

void writeSessionOutputs(const std::filesystem::path& folder,
                         const std::vector<const analysis::TrialAnalysis*>& trials,
                         const analysis::StrokeMetricsSettings& metricSettings) {
  std::vector<analysis::TrialMetrics> metrics;
  metrics.reserve(trials.size());
  for (const analysis::TrialAnalysis* trial : trials) {
    metrics.push_back(analysis::computeTrialMetrics(*trial, metricSettings));
  }
  writeSessionOutputs(folder, trials, metrics);
}

}  // namespace puttkin::io
