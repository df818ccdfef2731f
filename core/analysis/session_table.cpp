#include "core/analysis/session_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/common/statistics.h"

namespace puttkin::analysis {
namespace {

constexpr int kDigits = 6;

struct Column {
  const char* metric;
  const char* phase;
  double (*value)(const validation::ValidationMetrics&);
};

const Column kColumns[] = {
    {"orientation_deg", "swing",
     [](const validation::ValidationMetrics& m) { return m.window.orientation_deg(); }},
    {"orientation_deg", "trial",
     [](const validation::ValidationMetrics& m) { return m.wholeTrial.orientation_deg(); }},
    {"position_m", "swing",
     [](const validation::ValidationMetrics& m) { return m.window.position_m; }},
    {"position_m", "trial",
     [](const validation::ValidationMetrics& m) { return m.wholeTrial.position_m; }},
    {"velocity_m_s", "swing",
     [](const validation::ValidationMetrics& m) { return m.window.velocity_m_s; }},
    {"velocity_m_s", "trial",
     [](const validation::ValidationMetrics& m) { return m.wholeTrial.velocity_m_s; }},
};

std::vector<std::string> statisticCells(const Statistic& s) {
  return {io::formatNumber(s.mean, kDigits), io::formatNumber(s.std, kDigits),
          io::formatNumber(s.median, kDigits), std::to_string(s.count)};
}

}  // namespace

Statistic describe(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  Statistic s;
  s.count = values.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty()) return {nan, nan, nan, 0};
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : nan;
  s.median = median(std::move(values));
  return s;
}

io::CsvTable rmseTable(const std::vector<const TrialAnalysis*>& trials) {
  io::CsvTable table;
  table.header = {"pipeline", "sensor", "metric", "phase", "mean", "std", "median", "trials"};
  std::vector<std::string> pipelines;
  std::vector<std::string> sensors;
  for (const TrialAnalysis* trial : trials) {
    for (const estimation::PipelineResult& result : trial->pipelines) {
      if (std::find(pipelines.begin(), pipelines.end(), result.pipeline) == pipelines.end()) {
        pipelines.push_back(result.pipeline);
      }
      for (const estimation::SensorEstimate& sensor : result.sensors) {
        if (std::find(sensors.begin(), sensors.end(), sensor.sensor) == sensors.end()) {
          sensors.push_back(sensor.sensor);
        }
      }
    }
  }
  for (const std::string& pipeline : pipelines) {
    for (const std::string& sensor : sensors) {
      for (const Column& column : kColumns) {
        std::vector<double> values;
        for (const TrialAnalysis* trial : trials) {
          for (std::size_t p = 0; p < trial->validations.size() && p < trial->pipelines.size();
               ++p) {
            if (trial->pipelines[p].pipeline != pipeline) continue;
            for (const validation::SensorValidation& v : trial->validations[p].sensors) {
              if (v.sensor == sensor) values.push_back(column.value(v.metrics));
            }
          }
        }
        if (values.empty()) continue;
        std::vector<std::string> row = {pipeline, sensor, column.metric, column.phase};
        const std::vector<std::string> cells = statisticCells(describe(values));
        row.insert(row.end(), cells.begin(), cells.end());
        table.rows.push_back(std::move(row));
      }
    }
    std::vector<double> runtimes;
    for (const TrialAnalysis* trial : trials) {
      for (const estimation::PipelineResult& result : trial->pipelines) {
        if (result.pipeline == pipeline) runtimes.push_back(result.runtime_s);
      }
    }
    std::vector<std::string> row = {pipeline, "all", "runtime_s", "trial"};
    const std::vector<std::string> cells = statisticCells(describe(runtimes));
    row.insert(row.end(), cells.begin(), cells.end());
    table.rows.push_back(std::move(row));
  }
  return table;
}

io::CsvTable runtimeTable(const std::vector<const TrialAnalysis*>& trials) {
  io::CsvTable table;
  table.header = {"trial", "pipeline", "status", "runtime_s", "evaluations"};
  for (const TrialAnalysis* trial : trials) {
    for (const estimation::PipelineResult& result : trial->pipelines) {
      table.rows.push_back({trial->trialName, result.pipeline, estimation::toString(result.status),
                            io::formatNumber(result.runtime_s, kDigits),
                            std::to_string(result.evaluations)});
    }
  }
  return table;
}

namespace {
std::vector<const TrialAnalysis*> pointersTo(const std::vector<TrialAnalysis>& trials) {
  std::vector<const TrialAnalysis*> pointers;
  pointers.reserve(trials.size());
  for (const TrialAnalysis& trial : trials) pointers.push_back(&trial);
  return pointers;
}
}  // namespace

io::CsvTable rmseTable(const std::vector<TrialAnalysis>& trials) {
  return rmseTable(pointersTo(trials));
}

io::CsvTable runtimeTable(const std::vector<TrialAnalysis>& trials) {
  return runtimeTable(pointersTo(trials));
}

}  // namespace puttkin::analysis
