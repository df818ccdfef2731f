#pragma once
// Every threshold of the validation against the marker system: the "validation" section of
// the settings file. Each field's unit, range and meaning are declared once, in
// validationSettingsSchema(); docs/SETTINGS.md shows them and says why each default is what
// it is.

#include "core/common/settings_schema.h"
#include "core/validation/marker_reference.h"
#include "core/validation/resample.h"
#include "core/validation/time_sync.h"

namespace puttkin::validation {

struct ValidationSettings {
  MarkerReferenceOptions reference;
  TimeSyncSettings sync;
  ResampleOptions resample;
  /// Baseline of the SP angular speed fed to the time sync (angularSpeed_rad_s(),
  /// marker_reference.h), s.
  double syncSpeedBaseline_s = 0.1;
};

/// The descriptor of every field of ValidationSettings, in file order, with the checks
/// across fields (minOffset_s < maxOffset_s).
const settings::Schema<ValidationSettings>& validationSettingsSchema();

}  // namespace puttkin::validation
