#pragma once
// The tables of a batch run over a session's trials (the thesis' Tables 5.1-5.3): for every
// pipeline and sensor, mean, standard deviation and median over the trials of each RMSE, over
// the swing and over the whole trial; and every trial's runtime per pipeline.

#include <vector>

#include "core/analysis/trial_analysis.h"
#include "core/io/csv_table_writer.h"

namespace puttkin::analysis {

/// Mean, sample standard deviation (n - 1) and median of the finite values; NaN when there
/// are none (the standard deviation also for a single value). count = finite values used.
struct Statistic {
  double mean = 0.0;
  double std = 0.0;
  double median = 0.0;
  std::size_t count = 0;
};
Statistic describe(std::vector<double> values);

/// Columns pipeline,sensor,metric,phase,mean,std,median,trials. Metrics orientation_deg,
/// position_m, velocity_m_s (phases swing, trial) from validated trials, and runtime_s
/// (sensor "all", phase "trial") from every trial. Pipelines in the order of the first
/// trial that ran them.
io::CsvTable rmseTable(const std::vector<const TrialAnalysis*>& trials);
io::CsvTable rmseTable(const std::vector<TrialAnalysis>& trials);

/// Columns trial,pipeline,status,runtime_s,evaluations: one row per trial and pipeline.
io::CsvTable runtimeTable(const std::vector<const TrialAnalysis*>& trials);
io::CsvTable runtimeTable(const std::vector<TrialAnalysis>& trials);

}  // namespace puttkin::analysis
