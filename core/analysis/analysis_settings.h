#pragma once
// Everything one analysis run is configured by: the estimation pipelines' settings and the
// validation's. core/session/settings_file.h reads and writes it as "puttkin-settings/1"
// (docs/SETTINGS.md).

#include "core/estimation/pipeline_settings.h"
#include "core/validation/trial_validation.h"

namespace puttkin::analysis {

/// The defaults are the thesis' values.
struct AnalysisSettings {
  estimation::PipelineSettings estimation;
  validation::ValidationSettings validation;
};

}  // namespace puttkin::analysis
