#include "core/validation/validation_settings.h"

namespace puttkin::validation {
namespace {

using settings::Bound;
using settings::Range;

settings::Schema<MarkerReferenceOptions> buildReferenceSchema() {
  settings::SchemaBuilder<MarkerReferenceOptions> b;
  const Range positive = Range::positive();
  const Range nonNegative = Range::nonNegative();
  b.group("", "Marker reference",
          "`MarkerReferenceOptions` (`core/validation/marker_reference.h`): the reference pose "
          "of each IMU from the markers.");
  b.add(PUTTKIN_SETTING(mode),
        {"mode", "", Range::any(), 0.0,
         "Which markers may be fitted: the sensor's plate (and for the shaft IMU the shaft "
         "markers), every marker of the rigid putter, or the plate when it gives an acceptable "
         "fit, else the whole putter."},
        {{static_cast<int>(ReferenceMode::PlateOnly), "plate-only"},
         {static_cast<int>(ReferenceMode::WholePutterOnly), "whole-putter-only"},
         {static_cast<int>(ReferenceMode::PlateThenWholePutter), "plate-then-whole-putter"}});
  b.add(PUTTKIN_SETTING(maxFitRms_m),
        {"max fit RMS", "m", positive, 0.0005,
         "A fit whose RMS marker residual exceeds this is refused; with "
         "`plate-then-whole-putter` the whole putter is tried next."});
  b.add(PUTTKIN_SETTING(minMarkers),
        {"min markers", "", Range::atLeast(3.0), 1.0, "Visible markers a fit needs."});
  b.add(PUTTKIN_SETTING(lowPassCutoff_hz),
        {"low-pass cutoff", "Hz", nonNegative, 1.0,
         "-3 dB frequency of the zero-phase low-pass of each sensor's fitted poses "
         "(`core/validation/low_pass.h`); 0 keeps each frame's own fit."});
  return b.take();
}

settings::Schema<TimeSyncSettings> buildSyncSchema() {
  settings::SchemaBuilder<TimeSyncSettings> b;
  const Range nonNegative = Range::nonNegative();
  b.group("", "Time sync",
          "`TimeSyncSettings` (`core/validation/time_sync.h`): the IMU-to-SP clock offset from "
          "the cross-correlation of angular speeds (t_sp = t_imu - offset_s).");
  b.add(PUTTKIN_SETTING(minOffset_s),
        {"min offset", "s", Range::any(), 0.1,
         "Lower end of the offsets searched; a peak at either end is reported as \"peak at "
         "search limit\"."});
  b.add(PUTTKIN_SETTING(maxOffset_s),
        {"max offset", "s", Range::any(), 0.1, "Upper end of the offsets searched."});
  b.add(PUTTKIN_SETTING(minOverlap_s),
        {"min overlap", "s", nonNegative, 0.1,
         "An offset counts only if the recordings overlap at least this long..."});
  b.add(PUTTKIN_SETTING(minOverlapFraction),
        {"overlap fraction", "", Range::between(Bound{0.0, true}, Bound{1.0, true}), 0.05,
         "...and at least this fraction of the shorter one."});
  b.add(PUTTKIN_SETTING(minSpeedStd_rad_s),
        {"min speed std", "rad/s", nonNegative, 0.005,
         "A signal whose standard deviation is below this has nothing to correlate (\"flat "
         "signal\")."});
  b.add(PUTTKIN_SETTING(minPeakSeparation_s),
        {"peak separation", "s", nonNegative, 0.05,
         "Another correlation maximum at least this far from the best competes..."});
  b.add(PUTTKIN_SETTING(minPeakMargin),
        {"peak margin", "", nonNegative, 0.01,
         "...and if it comes within this of the best, the sync is \"ambiguous\"."});
  b.rule("minOffset_s", "< `maxOffset_s`",
         [](const TimeSyncSettings& s) -> std::optional<std::string> {
           if (s.minOffset_s < s.maxOffset_s) return std::nullopt;
           return "must be below maxOffset_s (" + settings::numberText(s.maxOffset_s) +
                  "), found " + settings::numberText(s.minOffset_s);
         });
  return b.take();
}

settings::Schema<ResampleOptions> buildResampleSchema() {
  settings::SchemaBuilder<ResampleOptions> b;
  const Range positive = Range::positive();
  b.group("", "Resampling",
          "`ResampleOptions` (`core/validation/resample.h`): the reference resampled onto the "
          "IMU clock.");
  b.add(PUTTKIN_SETTING(maxGap_s),
        {"max gap", "s", positive, 0.01,
         "Longest time between valid marker samples across which to interpolate."});
  return b.take();
}

settings::Schema<ValidationSettings> buildSchema() {
  settings::SchemaBuilder<ValidationSettings> b;
  b.section("reference", &ValidationSettings::reference, markerReferenceOptionsSchema());
  b.section("sync", &ValidationSettings::sync, timeSyncSettingsSchema());
  b.section("resample", &ValidationSettings::resample, resampleOptionsSchema());

  b.group("", "Validation", "`ValidationSettings` (`core/validation/validation_settings.h`).");
  b.add(PUTTKIN_SETTING(syncSpeedBaseline_s),
        {"speed baseline", "s", Range::positive(), 0.01,
         "Baseline of the marker angular speed fed to the sync: wider than a frame, since a "
         "plate fit's noise differentiated frame to frame drowns the stroke."});
  return b.take();
}

}  // namespace

const settings::Schema<MarkerReferenceOptions>& markerReferenceOptionsSchema() {
  static const settings::Schema<MarkerReferenceOptions> schema = buildReferenceSchema();
  return schema;
}

const settings::Schema<TimeSyncSettings>& timeSyncSettingsSchema() {
  static const settings::Schema<TimeSyncSettings> schema = buildSyncSchema();
  return schema;
}

const settings::Schema<ResampleOptions>& resampleOptionsSchema() {
  static const settings::Schema<ResampleOptions> schema = buildResampleSchema();
  return schema;
}

const settings::Schema<ValidationSettings>& validationSettingsSchema() {
  static const settings::Schema<ValidationSettings> schema = buildSchema();
  return schema;
}

}  // namespace puttkin::validation
