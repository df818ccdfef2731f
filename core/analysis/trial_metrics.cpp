#include "core/analysis/trial_metrics.h"

#include <algorithm>
#include <exception>
#include <stdexcept>

namespace puttkin::analysis {
namespace {

constexpr int kSignificantDigits = 6;

SourceMetrics metricsOf(const std::string& source, const model::PutterModel& model,
                        const estimation::PhaseSegmentation& phases,
                        const std::vector<Trajectory>& sensors,
                        const StrokeMetricsSettings& settings) {
  SourceMetrics result;
  result.source = source;
  try {
    result.metrics = computeStrokeMetrics(model, phases, sensors, settings);
  } catch (const std::invalid_argument& error) {  // trajectories that do not allow them
    result.problem = error.what();
  }
  return result;
}

std::vector<std::string> metricCells(const StrokeMetrics& metrics) {
  std::vector<std::string> cells;
  for (const StrokeMetricField& field : strokeMetricFields()) {
    cells.push_back(io::formatNumber(field.display(metrics), kSignificantDigits));
  }
  return cells;
}

}  // namespace

TrialMetrics computeTrialMetrics(const TrialAnalysis& analysis,
                                 const StrokeMetricsSettings& settings) {
  TrialMetrics trial;
  trial.trialName = analysis.trialName;
  const model::PutterModel& model = analysis.input.model;
  for (const estimation::PipelineResult& result : analysis.pipelines) {
    std::vector<Trajectory> sensors;
    for (const estimation::SensorEstimate& sensor : result.sensors) {
      sensors.push_back(sensor.trajectory);
    }
    trial.pipelines.push_back(
        metricsOf(result.pipeline, model, analysis.input.phases, sensors, settings));
  }
  if (analysis.reference) {
    // The reference's own impact fit: docs/STROKE_METRICS.md ("From a marker reference").
    StrokeMetricsSettings referenceSettings = settings;
    referenceSettings.impactLookback_samples = settings.referenceImpactLookback_samples;
    referenceSettings.impactFitSamples = settings.referenceImpactFitSamples;
    trial.reference = metricsOf(kReferenceSource, model, analysis.input.phases,
                                analysis.reference->onImuClock, referenceSettings);
  }
  return trial;
}

StrokeMetrics metricDifference(const StrokeMetrics& estimate, const StrokeMetrics& reference) {
  StrokeMetrics difference;
  for (const StrokeMetricField& field : strokeMetricFields()) {
    difference.*field.member = field.si(estimate) - field.si(reference);
  }
  return difference;
}

std::vector<std::string> metricSources(const std::vector<TrialMetrics>& trials) {
  std::vector<std::string> sources;
  bool anyReference = false;
  for (const TrialMetrics& trial : trials) {
    for (const SourceMetrics& pipeline : trial.pipelines) {
      if (std::find(sources.begin(), sources.end(), pipeline.source) == sources.end()) {
        sources.push_back(pipeline.source);
      }
    }
    anyReference = anyReference || trial.reference.has_value();
  }
  if (anyReference) sources.emplace_back(kReferenceSource);
  return sources;
}

std::vector<StrokeMetrics> metricsOfSource(const std::vector<TrialMetrics>& trials,
                                           const std::string& source) {
  std::vector<StrokeMetrics> found;
  for (const TrialMetrics& trial : trials) {
    if (source == kReferenceSource) {
      if (trial.reference && trial.reference->metrics) found.push_back(*trial.reference->metrics);
      continue;
    }
    for (const SourceMetrics& pipeline : trial.pipelines) {
      if (pipeline.source == source && pipeline.metrics) found.push_back(*pipeline.metrics);
    }
  }
  return found;
}

io::CsvTable metricsTable(const std::vector<TrialMetrics>& trials) {
  io::CsvTable table;
  table.header = {"trial", "source"};
  for (const StrokeMetricField& field : strokeMetricFields()) table.header.push_back(field.column);
  const auto addRow = [&](const std::string& trial, const std::string& source,
                          const StrokeMetrics& metrics) {
    std::vector<std::string> row = {trial, source};
    const std::vector<std::string> cells = metricCells(metrics);
    row.insert(row.end(), cells.begin(), cells.end());
    table.rows.push_back(std::move(row));
  };
  for (const TrialMetrics& trial : trials) {
    for (const SourceMetrics& pipeline : trial.pipelines) {
      addRow(trial.trialName, pipeline.source, pipeline.metrics.value_or(StrokeMetrics{}));
    }
    if (!trial.reference) continue;
    addRow(trial.trialName, kReferenceSource, trial.reference->metrics.value_or(StrokeMetrics{}));
    for (const SourceMetrics& pipeline : trial.pipelines) {
      addRow(trial.trialName, pipeline.source + "-" + kReferenceSource,
             pipeline.metrics && trial.reference->metrics
                 ? metricDifference(*pipeline.metrics, *trial.reference->metrics)
                 : StrokeMetrics{});
    }
  }
  return table;
}

io::CsvTable consistencyTable(const std::vector<TrialMetrics>& trials) {
  io::CsvTable table;
  table.header = {"source", "metric", "unit", "mean", "std", "min", "max", "trials"};
  const std::vector<StrokeMetricField>& fields = strokeMetricFields();
  for (const std::string& source : metricSources(trials)) {
    const std::vector<MetricStatistics> statistics =
        strokeMetricStatistics(metricsOfSource(trials, source));
    for (std::size_t f = 0; f < fields.size(); ++f) {
      const double scale = fields[f].displayScale;
      const MetricStatistics& s = statistics[f];
      table.rows.push_back({source, fields[f].column, fields[f].displayUnit,
                            io::formatNumber(s.mean * scale, kSignificantDigits),
                            io::formatNumber(s.standardDeviation * scale, kSignificantDigits),
                            io::formatNumber(s.min * scale, kSignificantDigits),
                            io::formatNumber(s.max * scale, kSignificantDigits),
                            std::to_string(s.count)});
    }
  }
  return table;
}

}  // namespace puttkin::analysis
