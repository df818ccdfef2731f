#pragma once
// The stroke metrics of analysed trials, for every pipeline and, with markers, for the marker
// reference, so that a report can say how far each estimate is from what the markers saw
// (docs/STROKE_METRICS.md, "Against the reference"); and the CSV tables of them that the
// report and `puttkin-cli report` write.
//
// Threads: pure functions; call them from any thread.

#include <optional>
#include <string>
#include <vector>

#include "core/analysis/stroke_metrics.h"
#include "core/analysis/trial_analysis.h"
#include "core/io/csv_table_writer.h"

namespace puttkin::analysis {

/// The metrics of one source of trajectories: a pipeline's estimate or the marker reference.
struct SourceMetrics {
  std::string source;                    ///< the pipeline's name, or "reference"
  std::optional<StrokeMetrics> metrics;  ///< empty when they could not be computed
  std::string problem;                   ///< why not (computeStrokeMetrics' reason), else empty
};

struct TrialMetrics {
  std::string trialName;
  std::vector<SourceMetrics> pipelines;    ///< parallel to TrialAnalysis::pipelines
  std::optional<SourceMetrics> reference;  ///< with markers only
};

inline constexpr const char* kReferenceSource = "reference";

/// Every pipeline's metrics from its estimate (navigation frame) and the reference's from the
/// marker reference on the IMU clock (lab frame), all with the trial's phases. A source whose
/// trajectories do not allow the metrics (a failed estimate, gaps in the reference around an
/// event) gets its problem, not an exception.
TrialMetrics computeTrialMetrics(const TrialAnalysis& analysis,
                                 const StrokeMetricsSettings& settings);

/// `estimate` - `reference`, field by field (NaN where either is).
StrokeMetrics metricDifference(const StrokeMetrics& estimate, const StrokeMetrics& reference);

/// The sources of `trials` in report order: the pipelines in the order the first trial that
/// ran them lists them, then "reference" when any trial has markers.
std::vector<std::string> metricSources(const std::vector<TrialMetrics>& trials);

/// metrics.csv: columns trial,source, then every strokeMetricFields() column (display units).
/// Per trial one row per pipeline, one for the reference, and one "<pipeline>-reference" per
/// pipeline with the difference. Values with 6 significant digits; empty where unknown.
io::CsvTable metricsTable(const std::vector<TrialMetrics>& trials);

/// consistency.csv: columns source,metric,unit,mean,std,min,max,trials: the consistency of
/// every metric over the trials (strokeMetricStatistics), per source, in display units.
io::CsvTable consistencyTable(const std::vector<TrialMetrics>& trials);

/// The metrics of `source` over `trials`, one per trial that has them.
std::vector<StrokeMetrics> metricsOfSource(const std::vector<TrialMetrics>& trials,
                                           const std::string& source);

}  // namespace puttkin::analysis
