#pragma once
// Everything an analysis run is configured by: the sections of the settings file
// (docs/SETTINGS.md). The defaults are the thesis' values.

#include "core/analysis/stroke_metrics.h"
#include "core/estimation/pipeline_settings.h"
#include "core/validation/validation_settings.h"

namespace puttkin::analysis {

struct AnalysisSettings {
  estimation::PipelineSettings estimation;
  validation::ValidationSettings validation;
  StrokeMetricsSettings metrics;
};

}  // namespace puttkin::analysis
