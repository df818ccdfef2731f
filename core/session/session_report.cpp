#include "core/session/session_report.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/analysis/session_table.h"
#include "core/analysis/trial_series.h"
#include "core/common/units.h"
#include "core/model/putter_posing.h"
#include "core/session/analysis_writer.h"
#include "core/session/session_analysis.h"

namespace puttkin::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// "x, y, z" of `v` times `scale`.
std::string vectorText(const Eigen::Vector3d& v, double scale, int decimals) {
  return reportNumber(v.x() * scale, decimals) + ", " + reportNumber(v.y() * scale, decimals) +
         ", " + reportNumber(v.z() * scale, decimals);
}

/// The validation errors a report shows, each over the swing.
struct ErrorColumn {
  const char* label;
  double displayScale;
  int decimals;
  double (*value)(const validation::ValidationMetrics&);
};
const ErrorColumn kErrorColumns[] = {
    {"Orientation RMSE (deg)", 1.0, 2,
     [](const validation::ValidationMetrics& m) { return m.window.orientation_deg(); }},
    {"Position RMSE (mm)", 1000.0, 1,
     [](const validation::ValidationMetrics& m) { return m.window.position_m; }},
    {"Velocity RMSE (mm/s)", 1000.0, 1,
     [](const validation::ValidationMetrics& m) { return m.window.velocity_m_s; }},
};

std::string meanAndSpread(const Statistic& statistic, double scale, int decimals) {
  return reportNumber(statistic.mean * scale, decimals) + " \u00b1 " +
         reportNumber(statistic.std * scale, decimals) + " (" +
         reportNumber(statistic.median * scale, decimals) + ")";
}

std::string withUnit(const StrokeMetricField& field) {
  return field.displayUnit[0] == '\0' ? std::string("-") : std::string(field.displayUnit);
}

const validation::SensorValidation* validationOf(const TrialAnalysis& trial, std::size_t pipeline,
                                                 const std::string& sensor) {
  if (pipeline >= trial.validations.size()) return nullptr;
  for (const validation::SensorValidation& v : trial.validations[pipeline].sensors) {
    if (v.sensor == sensor) return &v;
  }
  return nullptr;
}

/// The pipelines of `trials` in the order the first trial that ran them lists them.
std::vector<std::string> pipelinesOf(const std::vector<const TrialAnalysis*>& trials) {
  std::vector<std::string> names;
  for (const TrialAnalysis* trial : trials) {
    for (const estimation::PipelineResult& result : trial->pipelines) {
      if (std::find(names.begin(), names.end(), result.pipeline) == names.end()) {
        names.push_back(result.pipeline);
      }
    }
  }
  return names;
}

std::vector<std::string> sensorsOf(const std::vector<const TrialAnalysis*>& trials) {
  std::vector<std::string> names;
  for (const TrialAnalysis* trial : trials) {
    for (const model::Sensor& sensor : trial->input.model.sensors) {
      if (std::find(names.begin(), names.end(), sensor.name) == names.end()) {
        names.push_back(sensor.name);
      }
    }
  }
  return names;
}

bool anyValidated(const std::vector<const TrialAnalysis*>& trials) {
  return std::any_of(trials.begin(), trials.end(),
                     [](const TrialAnalysis* trial) { return !trial->validations.empty(); });
}

// ---- the session summary ----

/// The session's mount correction (sessionMountCorrection) and how far the trials it pools
/// are from it: a tape knocked between trials shows as one trial far off. Nothing when no
/// trial's fused solve converged.
std::optional<ReportTable> sessionMountTable(const std::vector<const TrialAnalysis*>& trials) {
  const SessionMountCorrection pooled = sessionMountCorrection(trials);
  if (pooled.trials.empty()) return std::nullopt;
  ReportTable table;
  table.title = "Mount correction of the session";
  table.header = {"Sensor", "Rotation x, y, z (deg)", "Angle (deg)", "Trials",
                  "Trial farthest from it (deg)"};
  for (const estimation::MountCorrection& correction : pooled.corrections) {
    double farthest_deg = 0.0;
    std::string farthestTrial;
    for (const TrialAnalysis* trial : trials) {
      for (const estimation::PipelineResult& result : trial->pipelines) {
        if (result.status != estimation::PipelineStatus::Ok) continue;
        for (const estimation::MountCorrection& own : result.mountCorrections) {
          const double distance_deg = (own.rotation_deg - correction.rotation_deg).norm();
          if (own.sensor == correction.sensor && distance_deg > farthest_deg) {
            farthest_deg = distance_deg;
            farthestTrial = trial->trialName;
          }
        }
      }
    }
    table.rows.push_back(
        {correction.sensor, vectorText(correction.rotation_deg, 1.0, 2),
         reportNumber(correction.rotation_deg.norm(), 2),
         std::to_string(pooled.trials.size()) + " of " + std::to_string(trials.size()),
         reportNumber(farthest_deg, 2) + " (" + farthestTrial + ")"});
  }
  table.note =
      "Per axis, the median of the fused smoother's mount corrections over the trials whose "
      "solve converged (docs/FUSED_SMOOTHER.md). Applied to the model (Run > Apply the fused "
      "mount correction of the session, or puttkin-cli batch --corrected-model) it serves the "
      "other pipelines; one trial far from it had its tape knocked or its solve go astray.";
  return table;
}

ReportTable consistencySummary(const ReportInput& input, const std::string& pipeline) {
  const std::vector<StrokeMetricField>& fields = strokeMetricFields();
  const std::vector<MetricStatistics> estimate =
      strokeMetricStatistics(metricsOfSource(input.metrics, pipeline));
  const std::vector<StrokeMetrics> referenceMetrics =
      metricsOfSource(input.metrics, kReferenceSource);
  // The error of the pipeline's metric against the reference's, over the trials with both.
  std::vector<StrokeMetrics> differences;
  for (const TrialMetrics& trial : input.metrics) {
    if (!trial.reference || !trial.reference->metrics) continue;
    for (const SourceMetrics& source : trial.pipelines) {
      if (source.source == pipeline && source.metrics) {
        differences.push_back(metricDifference(*source.metrics, *trial.reference->metrics));
      }
    }
  }
  const std::vector<MetricStatistics> reference = strokeMetricStatistics(referenceMetrics);
  const std::vector<MetricStatistics> error = strokeMetricStatistics(differences);
  const bool withReference = !referenceMetrics.empty();

  ReportTable table;
  table.title = "Stroke metrics over the trials: " + pipeline;
  table.header = {"Metric", "Unit", "Mean", "SD", "Min", "Max", "Trials"};
  if (withReference) {
    table.header.insert(table.header.end(), {"Reference mean", "Error mean", "Error SD"});
  }
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const double scale = fields[f].displayScale;
    const int decimals = fields[f].displayDecimals;
    std::vector<std::string> row = {fields[f].label,
                                    withUnit(fields[f]),
                                    reportNumber(estimate[f].mean * scale, decimals),
                                    reportNumber(estimate[f].standardDeviation * scale, decimals),
                                    reportNumber(estimate[f].min * scale, decimals),
                                    reportNumber(estimate[f].max * scale, decimals),
                                    std::to_string(estimate[f].count)};
    if (withReference) {
      row.insert(row.end(), {reportNumber(reference[f].mean * scale, decimals),
                             reportNumber(error[f].mean * scale, decimals),
                             reportNumber(error[f].standardDeviation * scale, decimals)});
    }
    table.rows.push_back(std::move(row));
  }
  table.note = withReference
                   ? "SD: standard deviation over the trials (consistency). Error: the "
                     "pipeline's metric less the marker reference's, trial by trial (how far "
                     "to trust it). Sign conventions: docs/STROKE_METRICS.md."
                   : "SD: standard deviation over the trials (consistency). No marker "
                     "reference: the metrics are not validated.";
  return table;
}

ReportTable validationSummary(const std::vector<const TrialAnalysis*>& trials) {
  ReportTable table;
  table.title = "Validation against the marker reference, swing phase (Tables 5.1-5.3)";
  table.header = {"Pipeline", "Sensor"};
  for (const ErrorColumn& column : kErrorColumns) table.header.emplace_back(column.label);
  table.header.emplace_back("Trials");
  for (const std::string& pipeline : pipelinesOf(trials)) {
    for (const std::string& sensor : sensorsOf(trials)) {
      std::vector<std::string> row = {pipeline, sensor};
      std::size_t count = 0;
      for (const ErrorColumn& column : kErrorColumns) {
        std::vector<double> values;
        for (const TrialAnalysis* trial : trials) {
          for (std::size_t p = 0; p < trial->pipelines.size(); ++p) {
            if (trial->pipelines[p].pipeline != pipeline) continue;
            if (const auto* v = validationOf(*trial, p, sensor)) {
              values.push_back(column.value(v->metrics));
            }
          }
        }
        const Statistic statistic = describe(values);
        count = statistic.count;
        row.push_back(meanAndSpread(statistic, column.displayScale, column.decimals));
      }
      row.push_back(std::to_string(count));
      table.rows.push_back(std::move(row));
    }
  }
  table.note =
      "Mean \u00b1 SD (median) over the trials of the RMSE over the swing, after the "
      "lab alignment fitted on the first static window only.";
  return table;
}

ReportFigure rmseBars(const std::vector<const TrialAnalysis*>& trials, const std::string& sensor) {
  ReportFigure figure;
  figure.title = "Swing position RMSE per trial: " + sensor;
  figure.yLabel = "RMSE (mm)";
  for (const TrialAnalysis* trial : trials) figure.categories.push_back(trial->trialName);
  for (const std::string& pipeline : pipelinesOf(trials)) {
    ReportSeries series{pipeline, pipeline, {}, false};
    for (std::size_t t = 0; t < trials.size(); ++t) {
      double value = kNaN;
      for (std::size_t p = 0; p < trials[t]->pipelines.size(); ++p) {
        if (trials[t]->pipelines[p].pipeline != pipeline) continue;
        if (const auto* v = validationOf(*trials[t], p, sensor)) {
          value = 1000.0 * v->metrics.window.position_m;
        }
      }
      series.points.emplace_back(static_cast<double>(t), value);
    }
    figure.series.push_back(std::move(series));
  }
  return figure;
}

/// One metric per trial, a row of dots per source, x = the trial's number (1-based); the range
/// follows the reference and `coach` (a drifting pipeline's tempo of 8 would squash theirs).
ReportFigure metricAcrossTrials(const ReportInput& input, const StrokeMetricField& field,
                                const std::string& coach) {
  ReportFigure figure;
  figure.title = std::string(field.label) + " across trials";
  figure.xLabel = "trial";
  figure.yLabel = field.label + std::string(field.displayUnit[0] ? " (" : "") + field.displayUnit +
                  (field.displayUnit[0] ? ")" : "");
  for (const std::string& source : metricSources(input.metrics)) {
    ReportSeries series{source, source, {}, true, source == kReferenceSource || source == coach};
    for (std::size_t t = 0; t < input.metrics.size(); ++t) {
      const TrialMetrics& trial = input.metrics[t];
      const SourceMetrics* found = nullptr;
      if (source == kReferenceSource) {
        if (trial.reference) found = &*trial.reference;
      } else {
        for (const SourceMetrics& pipeline : trial.pipelines) {
          if (pipeline.source == source) found = &pipeline;
        }
      }
      if (found && found->metrics) {
        series.points.emplace_back(static_cast<double>(t + 1), field.display(*found->metrics));
      }
    }
    figure.series.push_back(std::move(series));
  }
  return figure;
}

const StrokeMetricField& fieldNamed(const char* column) {
  for (const StrokeMetricField& field : strokeMetricFields()) {
    if (std::string(field.column) == column) return field;
  }
  throw std::logic_error(std::string("no stroke metric ") + column);
}

// ---- a trial's pages ----

/// Where a trial's head centre goes, in the frame of the target line at address: x along
/// the line towards the target, y to its left, z up from the head centre at address; mm.
struct TargetFrame {
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d worldToTarget = Eigen::Matrix3d::Identity();
  bool ok = false;
};

/// The head centre of every sample of a head trajectory (NaN rows where invalid).
Eigen::MatrixX3d headCentres(const Trajectory& head, const StrokeGeometry& geometry) {
  Eigen::MatrixX3d centres(static_cast<Eigen::Index>(head.size()), 3);
  for (std::size_t k = 0; k < head.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    if (!head.isValid(k)) {
      centres.row(row).setConstant(kNaN);
      continue;
    }
    centres.row(row) =
        (head.position_m.row(row).transpose() + head.orientation[k] * geometry.headCentre_head_m)
            .transpose();
  }
  return centres;
}

TargetFrame targetFrameOf(const Eigen::MatrixX3d& centres,
                          const estimation::PhaseSegmentation& phases) {
  TargetFrame frame;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (std::size_t k = phases.staticBefore.begin;
       k < phases.staticBefore.end && k < static_cast<std::size_t>(centres.rows()); ++k) {
    const Eigen::Vector3d p = centres.row(static_cast<Eigen::Index>(k)).transpose();
    if (p.allFinite()) {
      sum += p;
      ++count;
    }
  }
  if (count == 0) return frame;
  const auto begin = static_cast<Eigen::Index>(phases.swing.begin);
  const auto length = std::min<Eigen::Index>(static_cast<Eigen::Index>(phases.swing.size()),
                                             centres.rows() - begin);
  if (length < 2) return frame;
  Eigen::Vector2d along;
  try {
    along = model::mainHorizontalDirection(centres.middleRows(begin, length));
  } catch (const std::invalid_argument&) {  // a path that does not move: no target line
    return frame;
  }
  frame.origin_m = sum / count;
  const Eigen::Vector3d x(along.x(), along.y(), 0.0);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  frame.worldToTarget.row(0) = x.transpose();
  frame.worldToTarget.row(1) = z.cross(x).transpose();
  frame.worldToTarget.row(2) = z.transpose();
  frame.ok = true;
  return frame;
}

struct SourcePath {
  std::string source;
  std::vector<double> time_s;
  Eigen::MatrixX3d target_mm;  ///< head centre in the target frame, mm; NaN rows where invalid
  std::vector<double> speed_m_s;
  bool setsRange = true;
};

ReportFigure pathFigure(const std::string& title, const std::vector<SourcePath>& paths, int xAxis,
                        int yAxis, const char* xLabel, const char* yLabel, bool equalScale) {
  ReportFigure figure{title, xLabel, yLabel, {}, equalScale, {}};
  for (const SourcePath& path : paths) {
    ReportSeries series{path.source, path.source, {}, false, path.setsRange};
    for (Eigen::Index k = 0; k < path.target_mm.rows(); ++k) {
      const double x =
          xAxis < 0 ? path.time_s[static_cast<std::size_t>(k)] : path.target_mm(k, xAxis);
      series.points.emplace_back(x, path.target_mm(k, yAxis));
    }
    figure.series.push_back(std::move(series));
  }
  return figure;
}

/// A trial's pages; the views' ranges follow the reference and `coach` (the pipeline the
/// summary leads with).
ReportSection trialSection(const TrialAnalysis& trial, const TrialMetrics& metrics,
                           const std::string& coach) {
  ReportSection section;
  section.heading = "Trial " + trial.trialName;
  for (const std::string& note : trial.notes) section.lines.push_back("Note: " + note);
  const model::PutterModel& model = trial.input.model;
  const auto headIndex = model.findSensor("head");

  // The head centre of every source in the target frame of the reference (else of the first
  // pipeline): the estimates in the lab frame when validated, so all sources share it.
  std::vector<SourcePath> paths;
  if (headIndex) {
    const StrokeGeometry geometry = strokeGeometry(model);
    std::vector<std::pair<std::string, const Trajectory*>> heads;
    for (std::size_t p = 0; p < trial.pipelines.size(); ++p) {
      if (*headIndex < trial.pipelines[p].sensors.size()) {
        heads.emplace_back(trial.pipelines[p].pipeline,
                           &io::outputTrajectory(trial, p, *headIndex));
      }
    }
    if (trial.reference && *headIndex < trial.reference->onImuClock.size()) {
      heads.emplace_back(kReferenceSource, &trial.reference->onImuClock[*headIndex]);
    }
    TargetFrame frame;
    for (auto it = heads.rbegin(); it != heads.rend() && !frame.ok; ++it) {
      frame = targetFrameOf(headCentres(*it->second, geometry), trial.input.phases);
    }
    if (!frame.ok && !heads.empty()) {
      section.lines.push_back("The stroke views are missing: no head path moves along a line.");
    }
    for (const auto& [source, head] : heads) {
      if (!frame.ok) break;
      const Eigen::MatrixX3d centres = headCentres(*head, geometry);
      SourcePath path{source, head->time_s, Eigen::MatrixX3d(centres.rows(), 3), speed_m_s(*head),
                      source == kReferenceSource || source == coach};
      for (Eigen::Index k = 0; k < centres.rows(); ++k) {
        path.target_mm.row(k) =
            (1000.0 * frame.worldToTarget * (centres.row(k).transpose() - frame.origin_m))
                .transpose();
      }
      paths.push_back(std::move(path));
    }
  }
  if (!paths.empty()) {
    section.figures.push_back(pathFigure("Head from above", paths, 0, 1,
                                         "along the target line (mm)", "left of the line (mm)",
                                         true));
    section.figures.push_back(pathFigure("Head from the side", paths, 0, 2,
                                         "along the target line (mm)", "height (mm)", true));
    section.figures.push_back(pathFigure("Head along the target line", paths, -1, 0, "time (s)",
                                         "along the line (mm)", false));
    section.figures.push_back(
        pathFigure("Head height above address", paths, -1, 2, "time (s)", "height (mm)", false));
    ReportFigure speed{"Head IMU speed", "time (s)", "speed (m/s)", {}, false, {}};
    for (const SourcePath& path : paths) {
      ReportSeries series{path.source, path.source, {}, false, path.setsRange};
      for (std::size_t k = 0; k < path.time_s.size(); ++k) {
        series.points.emplace_back(path.time_s[k], path.speed_m_s[k]);
      }
      speed.series.push_back(std::move(series));
    }
    section.figures.push_back(std::move(speed));
  }

  // The metrics of every source side by side.
  ReportTable metricTable;
  metricTable.title = "Stroke metrics";
  metricTable.header = {"Metric", "Unit"};
  std::vector<const SourceMetrics*> sources;
  for (const SourceMetrics& source : metrics.pipelines) sources.push_back(&source);
  if (metrics.reference) sources.push_back(&*metrics.reference);
  for (const SourceMetrics* source : sources) metricTable.header.push_back(source->source);
  for (const StrokeMetricField& field : strokeMetricFields()) {
    std::vector<std::string> row = {field.label, withUnit(field)};
    for (const SourceMetrics* source : sources) {
      row.push_back(source->metrics
                        ? reportNumber(field.display(*source->metrics), field.displayDecimals)
                        : std::string("-"));
    }
    metricTable.rows.push_back(std::move(row));
  }
  for (const SourceMetrics* source : sources) {
    if (!source->problem.empty()) {
      metricTable.note += (metricTable.note.empty() ? "" : " ") + source->source +
                          ": no metrics (" + source->problem + ").";
    }
  }
  section.tables.push_back(std::move(metricTable));

  if (!trial.validations.empty()) {
    ReportTable errors;
    errors.title = "Errors against the marker reference, swing phase";
    errors.header = {"Pipeline", "Sensor"};
    for (const ErrorColumn& column : kErrorColumns) errors.header.emplace_back(column.label);
    for (std::size_t p = 0; p < trial.pipelines.size(); ++p) {
      for (const estimation::SensorEstimate& sensor : trial.pipelines[p].sensors) {
        std::vector<std::string> row = {trial.pipelines[p].pipeline, sensor.sensor};
        const auto* v = validationOf(trial, p, sensor.sensor);
        for (const ErrorColumn& column : kErrorColumns) {
          row.push_back(reportNumber(v ? column.value(v->metrics) * column.displayScale : kNaN,
                                     column.decimals));
        }
        errors.rows.push_back(std::move(row));
      }
    }
    section.tables.push_back(std::move(errors));
  }

  ReportTable status;
  status.title = "Optimiser";
  status.header = {"Pipeline",    "Status",          "J (deg\u00b2)",
                   "Evaluations", "Worst violation", "Runtime (ms)"};
  ReportTable parameters;
  parameters.title = "Parameters";
  parameters.header = {"Pipeline", "Sensor", "Beta (rad/s)", "Gyro bias (deg/s)",
                       "Acc bias (m/s\u00b2)"};
  for (const estimation::PipelineResult& result : trial.pipelines) {
    status.rows.push_back({result.pipeline, estimation::toString(result.status),
                           reportNumber(result.objective_deg2, 4),
                           std::to_string(result.evaluations), reportNumber(result.maxViolation, 3),
                           reportNumber(1000.0 * result.runtime_s, 0)});
    if (!result.message.empty()) {
      status.note +=
          (status.note.empty() ? "" : " ") + result.pipeline + ": " + result.message + ".";
    }
    for (const estimation::SensorEstimate& sensor : result.sensors) {
      parameters.rows.push_back({result.pipeline, sensor.sensor, reportNumber(sensor.beta_rad_s, 4),
                                 vectorText(sensor.gyroBias_rad_s, kRadToDeg, 3),
                                 vectorText(sensor.accBias_m_s2, 1.0, 3)});
    }
  }
  section.tables.push_back(std::move(status));
  section.tables.push_back(std::move(parameters));

  // What the fused smoother found of the sensors' mounts (relative to the first sensor).
  ReportTable mounts;
  mounts.title = "Mount corrections estimated from the data";
  mounts.header = {"Pipeline", "Sensor", "Rotation x, y, z (deg)", "Angle (deg)",
                   "Lever arm change x, y, z (mm)"};
  for (const estimation::PipelineResult& result : trial.pipelines) {
    for (const estimation::MountCorrection& mount : result.mountCorrections) {
      mounts.rows.push_back({result.pipeline, mount.sensor, vectorText(mount.rotation_deg, 1.0, 2),
                             reportNumber(mount.rotation_deg.norm(), 2),
                             vectorText(mount.leverArm_m, 1000.0, 1)});
    }
  }
  if (!mounts.rows.empty()) {
    mounts.note =
        "The rotation of each sensor's mount from the model's, relative to the first "
        "sensor, as the IMU data see it (docs/FUSED_SMOOTHER.md). The trajectories and "
        "metrics above stay at the model's mounts; applied to the model (Run > Apply the "
        "fused mount correction of the trial, or puttkin-cli analyze --corrected-model) it "
        "serves the other pipelines. The session summary pools the trials' corrections.";
    section.tables.push_back(std::move(mounts));
  }
  return section;
}

}  // namespace

std::string reportNumber(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", std::clamp(decimals, 0, 9), value);
  std::string formatted(text);
  for (char& c : formatted) {
    if (c == ',') c = '.';  // a C locale with a decimal comma
  }
  // "-0.0" reads as a sign where there is none.
  if (formatted.find_first_not_of("-0.") == std::string::npos && formatted[0] == '-') {
    formatted.erase(0, 1);
  }
  return formatted;
}

ReportInput sessionReportInput(const io::Session& session, const std::string& sessionFile,
                               const model::PutterModel& model,
                               std::vector<const TrialAnalysis*> trials,
                               const StrokeMetricsSettings& metricSettings) {
  ReportInput input;
  input.sessionName = session.name.empty() ? std::string("(unnamed session)") : session.name;
  input.sessionFile = sessionFile;
  input.modelName =
      (model.name.empty() ? std::string("(unnamed putter)") : model.name) +
      (session.staticCaptureFile.empty() ? "" : ", calibrated from the static capture");
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M", &local);
  input.date = date;
  for (const TrialAnalysis* trial : trials) {
    input.metrics.push_back(computeTrialMetrics(*trial, metricSettings));
  }
  input.trials = std::move(trials);
  return input;
}

ReportDocument buildSessionReport(const ReportInput& input) {
  if (input.metrics.size() != input.trials.size()) {
    throw std::invalid_argument("session report: metrics for " +
                                std::to_string(input.metrics.size()) + " trials, " +
                                std::to_string(input.trials.size()) + " trials");
  }
  ReportDocument document;
  document.title = "Putting stroke report";
  document.titleBlock = {{"Session", input.sessionName},
                         {"Session file", input.sessionFile},
                         {"Putter model", input.modelName},
                         {"Trials", std::to_string(input.trials.size())},
                         {"Date", input.date},
                         {"Program", std::string("Puttkin ") + PUTTKIN_VERSION}};

  const std::vector<std::string> pipelines = pipelinesOf(input.trials);
  std::string coach;
  for (const std::string& candidate : input.coachPipelines) {
    if (std::find(pipelines.begin(), pipelines.end(), candidate) != pipelines.end()) {
      coach = candidate;
      break;
    }
  }
  if (coach.empty() && !input.trials.empty() && !input.trials.front()->pipelines.empty()) {
    coach = input.trials.front()->pipelines.back().pipeline;
  }

  ReportSection summary;
  summary.heading = "Session summary";
  std::string pipelineList;
  for (const std::string& name : pipelines)
    pipelineList += (pipelineList.empty() ? "" : ", ") + name;
  summary.lines.push_back(
      std::to_string(input.trials.size()) + " trials analysed with " +
      (pipelineList.empty() ? std::string("no pipeline") : pipelineList) +
      (anyValidated(input.trials) ? "; validated against the markers." : "; no marker reference."));
  summary.figures.push_back(metricAcrossTrials(input, fieldNamed("tempo_ratio"), coach));
  summary.figures.push_back(metricAcrossTrials(input, fieldNamed("face_angle_impact_deg"), coach));
  if (anyValidated(input.trials)) {
    for (const std::string& sensor : sensorsOf(input.trials)) {
      summary.figures.push_back(rmseBars(input.trials, sensor));
    }
  }
  if (!coach.empty()) summary.tables.push_back(consistencySummary(input, coach));
  if (anyValidated(input.trials)) summary.tables.push_back(validationSummary(input.trials));
  if (std::optional<ReportTable> mounts = sessionMountTable(input.trials)) {
    summary.tables.push_back(std::move(*mounts));
  }
  document.sections.push_back(std::move(summary));

  for (std::size_t t = 0; t < input.trials.size(); ++t) {
    document.sections.push_back(trialSection(*input.trials[t], input.metrics[t], coach));
  }
  return document;
}

}  // namespace puttkin::analysis
