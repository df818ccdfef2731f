#pragma once
// What the session report says, as data (docs/REPORT.md): a title block, a session summary
// (the metrics' consistency, the validation tables, RMSE bars per trial, tempo and face at
// impact across trials), then the pages of every trial (the stroke seen from above and from
// the side, head height, speed and position along the target line against the reference, the
// metrics, the RMSE, the optimiser's status and parameters). Tables hold their cells as the
// report prints them; figures hold their series in display units. ui/report paints it as a
// PDF; nothing here knows about pages or colours beyond the series' source.
//
// Threads: pure functions; call them from any thread.

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

#include "core/analysis/trial_analysis.h"
#include "core/analysis/trial_metrics.h"
#include "core/session/session_file.h"

namespace puttkin::analysis {

struct ReportTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each header.size() cells
  std::string note;                            ///< printed under the table, may be empty
};

/// One line (or row of dots) of a figure. `source` is the pipeline's name or "reference":
/// what the painter colours it by.
struct ReportSeries {
  std::string name;
  std::string source;
  std::vector<Eigen::Vector2d> points;  ///< display units; a NaN point breaks the line
  bool dots = false;                    ///< one dot per point, no line (a value per trial)
  /// False: drawn only where it falls inside the range the other series set (an estimate
  /// that drifts a metre away does not squash the rest into a corner).
  bool setsRange = true;
};

struct ReportFigure {
  std::string title;
  std::string xLabel;  ///< with the unit, e.g. "time (s)"
  std::string yLabel;
  std::vector<ReportSeries> series;
  /// One unit is as long on both axes (the stroke seen from above or from the side).
  bool equalScale = false;
  /// Not empty: a bar chart; point k of every series is its bar for category k (x unused).
  std::vector<std::string> categories;
};

/// A section of the report; each starts on a new page and runs over as many as it needs.
struct ReportSection {
  std::string heading;
  std::vector<std::string> lines;     ///< short statements under the heading
  std::vector<ReportFigure> figures;  ///< two per row
  std::vector<ReportTable> tables;    ///< after the figures
};

struct ReportDocument {
  std::string title;
  /// Label and value: session, session file, putter model, trials, date, program.
  std::vector<std::pair<std::string, std::string>> titleBlock;
  std::vector<ReportSection> sections;
};

struct ReportInput {
  std::string sessionName;
  std::string sessionFile;
  std::string modelName;
  std::string date;  ///< as printed, e.g. "2026-12-13 17:20"
  std::vector<const TrialAnalysis*> trials;
  std::vector<TrialMetrics> metrics;  ///< parallel to trials (computeTrialMetrics)
  /// The pipelines whose metrics the summary leads with, best first: the first of them that
  /// any trial ran; when none, the last pipeline of the first trial.
  std::vector<std::string> coachPipelines = {"fused", "proposed"};
};

/// The input for the analysed `trials` of `session` (read from `sessionFile`), analysed with
/// `model`: their metrics computed (computeTrialMetrics with `metricSettings`), the model
/// named by its name (and as calibrated when the session has a static capture), dated now
/// (local time).
ReportInput sessionReportInput(const io::Session& session, const std::string& sessionFile,
                               const model::PutterModel& model,
                               std::vector<const TrialAnalysis*> trials,
                               const StrokeMetricsSettings& metricSettings);

/// The report of the analysed trials of one session. Throws std::invalid_argument when
/// `metrics` is not parallel to `trials`.
ReportDocument buildSessionReport(const ReportInput& input);

/// The displayed text of a value with `decimals` decimals ('.' whatever the locale; "-"
/// for NaN). The report and its tests format numbers only through this.
std::string reportNumber(double value, int decimals);

}  // namespace puttkin::analysis
