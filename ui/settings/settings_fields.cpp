#include "ui/settings/settings_fields.h"

#include <charconv>
#include <type_traits>
#include <utility>

namespace puttkin::ui {
namespace {

// Every numeric kind is carried as a double: the int and count fields are far below 2^53 and
// an enum's underlying values are small, so the conversion is exact both ways.
template <typename T>
double toNumber(T value) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<std::underlying_type_t<T>>(value));
  } else {
    return static_cast<double>(value);
  }
}

template <typename T>
T fromNumber(double value) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<T>(static_cast<std::underlying_type_t<T>>(value));
  } else if constexpr (std::is_same_v<T, bool>) {
    return value != 0.0;
  } else {
    return static_cast<T>(value);
  }
}

template <typename Enum>
ChoiceOption option(Enum value, const char* fileName) {
  return {static_cast<int>(value), fileName};
}

// The member path `path` of an io::AnalysisSettings, as its key and as accessors; the key is
// the path's own spelling, so the two cannot differ.
// clang-format off
#define PUTTKIN_NUMBER_FIELD(path)                                                     \
  FieldAccess{#path,                                                                   \
              [](const io::AnalysisSettings& s) { return toNumber(s.path); },          \
              [](io::AnalysisSettings& s, double value) {                              \
                s.path = fromNumber<decltype(s.path)>(value);                          \
              },                                                                       \
              nullptr, nullptr}
#define PUTTKIN_TEXT_FIELD(path)                                                       \
  FieldAccess{#path, nullptr, nullptr,                                                 \
              [](const io::AnalysisSettings& s) { return s.path; },                    \
              [](io::AnalysisSettings& s, const std::string& value) { s.path = value; }}
// clang-format on

/// Appends fields to the table under the current group and caption, so that each entry of
/// the table below says only what differs from its neighbours.
class TableBuilder {
 public:
  void group(const char* title) {
    table_.groups.emplace_back(title);
    caption_ = "";
  }
  void caption(const char* caption) { caption_ = caption; }
  void endCaption() { caption_ = ""; }

  void number(FieldAccess access, const char* label, const char* unit, NumberFormat format,
              const char* meaning) {
    add(FieldKind::Number, access, label, unit, format, meaning);
  }
  void integer(FieldAccess access, const char* label, double minimum, double maximum, double step,
               const char* meaning) {
    add(FieldKind::Integer, access, label, "", {minimum, maximum, 0, step}, meaning);
  }
  /// The switch of the constraint named by the current caption.
  void toggle(FieldAccess access, const char* meaning) {
    add(FieldKind::Toggle, access, "enabled", "", {}, meaning);
  }
  void choice(FieldAccess access, const char* label, std::vector<ChoiceOption> choices,
              const char* meaning) {
    add(FieldKind::Choice, access, label, "", {}, meaning);
    table_.fields.back().choices = std::move(choices);
  }
  void text(FieldAccess access, const char* label, const char* meaning) {
    add(FieldKind::Text, access, label, "", {}, meaning);
  }

  SettingsFieldTable take() { return std::move(table_); }

 private:
  void add(FieldKind kind, FieldAccess access, const char* label, const char* unit,
           NumberFormat format, const char* meaning) {
    SettingsField field;
    field.access = access;
    field.kind = kind;
    field.group = table_.groups.size() - 1;
    field.caption = caption_;
    field.label = label;
    field.unit = unit;
    field.format = format;
    field.meaning = meaning;
    table_.fields.push_back(std::move(field));
  }

  SettingsFieldTable table_;
  const char* caption_ = "";
};

constexpr const char* kRadPerS = "rad/s";
constexpr const char* kMPerS2 = "m/s\u00b2";  // the file's m/s^2
constexpr const char* kMPerS = "m/s";
constexpr const char* kMetre = "m";
constexpr const char* kSecond = "s";
constexpr const char* kDegree = "deg";
constexpr const char* kHertz = "Hz";

// The editor limits are the documented ranges where they are closed, and otherwise wide
// enough for any sensible value: the settings check, not the editor, says what is valid, so
// that a value is never silently clipped. A value outside the limits (from a file) widens them.
SettingsFieldTable buildTable() {
  TableBuilder t;
  using estimation::GyroIntegration;
  using validation::ReferenceMode;

  t.group("Beta range");
  t.caption("beta bounds");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.bounds.beta_rad_s.lower), "lower", kRadPerS,
           {0.0, 10.0, 3, 0.01},
           "Lowest Madgwick gain the optimiser may choose (>= 0; 0 is gyro integration alone).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.bounds.beta_rad_s.upper), "upper", kRadPerS,
           {0.0, 10.0, 3, 0.01},
           "Highest Madgwick gain the optimiser may choose; 0.5 follows the accelerometer "
           "within about a second, far past what a swing tolerates.");
  t.endCaption();
  t.number(PUTTKIN_NUMBER_FIELD(estimation.standardBeta_rad_s), "standard beta", kRadPerS,
           {0.0, 10.0, 3, 0.01},
           "The standard pipeline's fixed gain for every IMU (the reference implementations' "
           "published default).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.startBeta_rad_s), "start beta", kRadPerS,
           {0.0, 10.0, 3, 0.01},
           "The partial and proposed pipelines' starting gain, clipped into the beta bounds. "
           "0 as in the thesis: a high gain lets the swing tilt the filter.");
  t.choice(PUTTKIN_NUMBER_FIELD(estimation.gyroIntegration), "gyro integration",
           {option(GyroIntegration::IntervalMean, "interval-mean"),
            option(GyroIntegration::LatestSample, "latest-sample")},
           "How Madgwick propagates between samples. interval-mean: the mean of samples k-1 "
           "and k (right for MTw interval-mean samples); latest-sample: the published "
           "algorithm exactly.");

  t.group("Bias bounds");
  t.caption("gyro bias (per axis)");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.bounds.gyroBias_rad_s.lower), "lower", kRadPerS,
           {-1.0, 1.0, 3, 0.001}, "Lowest gyroscope bias per axis the optimiser may choose.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.bounds.gyroBias_rad_s.upper), "upper", kRadPerS,
           {-1.0, 1.0, 3, 0.001},
           "Highest gyroscope bias per axis: room for a poor sensor (an MTw's turn-on bias is "
           "about 0.0035 rad/s) without trading a large bias for the objective.");
  t.caption("accelerometer bias (per axis)");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.bounds.accBias_m_s2.lower), "lower", kMPerS2,
           {-10.0, 10.0, 2, 0.01}, "Lowest accelerometer bias per axis the optimiser may choose.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.bounds.accBias_m_s2.upper), "upper", kMPerS2,
           {-10.0, 10.0, 2, 0.01},
           "Highest accelerometer bias per axis (0.2 m/s\u00b2 is 20 mg, ten times a "
           "calibrated MTw's residual).");

  t.group("Static-phase constraints");
  t.caption("gravity norm");
  t.toggle(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.gravityNorm_m_s2.enabled),
           "|mean(f) - b_a| over each static window lies in the band: the bias-corrected "
           "specific force is gravity.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.gravityNorm_m_s2.lower), "lower", kMPerS2,
           {0.0, 20.0, 3, 0.001}, "Lower end of the gravity band (>= 0).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.gravityNorm_m_s2.upper), "upper", kMPerS2,
           {0.0, 20.0, 3, 0.001},
           "Upper end of the gravity band (thesis: [9.80, 9.82]); on the window mean, since "
           "per-sample noise alone would leave the band.");
  t.caption("mean acceleration");
  t.toggle(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.meanAcceleration_m_s2.enabled),
           "|mean gravity-free acceleration| over each static window is at most the tolerance "
           "(the thesis' equality = 0).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.meanAcceleration_m_s2.tolerance),
           "tolerance", kMPerS2, {0.0, 10.0, 3, 0.001},
           "Tolerance of the mean acceleration (> 0): ten times the noise of a 1-s mean.");
  t.caption("mean velocity");
  t.toggle(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.meanVelocity_m_s.enabled),
           "|mean velocity| over each static window is at most the tolerance (the thesis' "
           "equality = 0).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.meanVelocity_m_s.tolerance), "tolerance",
           kMPerS, {0.0, 10.0, 4, 0.0001}, "Tolerance of the mean velocity (> 0).");
  t.caption("speed");
  t.toggle(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.speed_m_s.enabled),
           "The speed |v| of every sample of each static window lies in the band.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.speed_m_s.lower), "lower", kMPerS,
           {0.0, 10.0, 4, 0.0005}, "Lower end of the speed band (>= 0); any speed meets 0.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.staticPhases.speed_m_s.upper), "upper", kMPerS,
           {0.0, 10.0, 4, 0.0005}, "Upper end of the speed band (thesis: max speed 0.005).");

  t.group("Swing constraint");
  t.caption("height");
  t.toggle(PUTTKIN_NUMBER_FIELD(estimation.swing.height_m.enabled),
           "The height of the sensor above its mean height in the first static window lies in "
           "the band at every swing sample.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.swing.height_m.lower), "lower", kMetre,
           {-2.0, 2.0, 3, 0.005}, "Lower end of the height band (may be negative).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.swing.height_m.upper), "upper", kMetre,
           {-2.0, 2.0, 3, 0.005}, "Upper end of the height band (thesis: [0, 0.1] for the head).");
  t.text(PUTTKIN_TEXT_FIELD(estimation.swing.sensor), "sensor",
         "The model sensor the height band applies to (not empty).");

  t.group("Objective and optimiser");
  t.caption("objective");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.objective.relativeOrientationSigma_deg),
           "orientation \u03c3", kDegree, {0.0, 90.0, 3, 0.01},
           "sigma_J (> 0): the relative-orientation error worth one unit of prior.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.objective.gyroBiasPriorSigma_rad_s), "gyro bias \u03c3",
           kRadPerS, {0.0, 1.0, 4, 0.0001},
           "sigma_w per axis (0: prior off): how far the gyro bias may stray from the "
           "static-window mean at the cost of one unit.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.objective.accBiasPriorSigma_m_s2), "acc bias \u03c3",
           kMPerS2, {0.0, 10.0, 3, 0.005},
           "sigma_a per axis (0: prior off): the accelerometer bias worth one unit.");
  t.caption("optimiser");
  t.integer(PUTTKIN_NUMBER_FIELD(estimation.optimiser.maxEvaluations), "max evaluations", 1.0, 1e6,
            10.0, "Evaluations of objective and constraints (with gradients) at most.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.optimiser.parameterTolerance), "parameter tol.", "",
           {0.0, 1.0, 4, 0.0001},
           "Stop when a step changes every scaled parameter by less than this (scales: "
           "0.05 rad/s beta, 0.005 rad/s gyro bias, 0.02 m/s\u00b2 acc bias).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.optimiser.relativeObjectiveTolerance), "objective tol.",
           "", {0.0, 1.0, 6, 0.000001},
           "Stop when a step changes the objective by less than this fraction.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.optimiser.feasibilityTolerance), "feasibility tol.", "",
           {0.0, 1.0, 4, 0.0001},
           "A constraint counts as met within this, in units of its own band width.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.optimiser.violationPenalty), "violation penalty", "",
           {0.0, 1e6, 2, 0.1},
           "Elastic mode (> 0): cost of one band width of constraint violation, in objective "
           "units. 0.3 to 3 give the same accuracy; 100 lets infeasible constraints tilt the "
           "filters.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.optimiser.constraintBlock_s), "constraint block",
           kSecond, {0.0, 10.0, 3, 0.01},
           "Per-sample bounds (speed, height) are checked as the extreme of each block of this "
           "duration; 0: one row per sample.");

  t.group("Fused smoother");
  t.caption("sensor errors");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.gyroNoiseDensity_rad_s_rtHz), "gyro noise",
           "rad/s/\u221aHz", {0.0, 1.0, 6, 0.00001},
           "Gyroscope white-noise density (> 0); a sample's sigma is density x sqrt(rate). MTw: "
           "0.01 deg/s/\u221aHz.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.accNoiseDensity_m_s2_rtHz), "acc noise",
           "m/s\u00b2/\u221aHz", {0.0, 1.0, 5, 0.0001},
           "Accelerometer white-noise density (> 0). MTw: 200 \u00b5g/\u221aHz.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.gyroScaleError), "gyro scale error", "",
           {0.0, 1.0, 4, 0.0001},
           "Scale-factor error, a fraction (>= 0): adds this times |w| to each gyro residual's "
           "sigma.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.accScaleError), "acc scale error", "",
           {0.0, 1.0, 4, 0.0001},
           "Scale-factor error, a fraction (>= 0): adds this times |f| to each accelerometer "
           "residual's sigma.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.axisAlignmentSigma_rad), "axis alignment \u03c3",
           "rad", {0.0, 1.0, 5, 0.0001},
           "Prior sigma (> 0) of each gyroscope's and accelerometer's axes within its housing "
           "(MTw: 0.1 deg).");
  t.caption("rest and priors");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.staticVelocitySigma_m_s), "static velocity \u03c3",
           kMPerS, {0.0, 1.0, 4, 0.0005},
           "Sigma (> 0) of the zero velocity in the static windows: a still hand trembles at a "
           "few mm/s.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.staticRateSigma_rad_s), "static rate \u03c3",
           kRadPerS, {0.0, 1.0, 4, 0.0005},
           "Sigma (> 0) of the zero body rate in the static windows.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.accBiasPriorSigma_m_s2), "acc bias \u03c3",
           kMPerS2, {0.0, 10.0, 3, 0.005},
           "Prior sigma (> 0) of every accelerometer bias about zero, per axis.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.mountRotationPriorSigma_rad), "mount \u03c3",
           "rad", {0.0, 1.0, 4, 0.001},
           "Prior sigma (> 0) of each sensor's mount rotation about the model's (taped plates "
           "sit 0.5-1 deg off).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.leverArmPriorSigma_m), "lever arm \u03c3", kMetre,
           {0.0, 1.0, 4, 0.0005},
           "Prior sigma (>= 0) of each sensor's lever-arm change; 0 (the default) holds the "
           "model's: the data observe it weakly.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.heightBandSigma_m), "height band \u03c3", kMetre,
           {0.0, 10.0, 3, 0.005},
           "Softness (> 0) of the swing height band: a guard against drift, not a measurement.");
  t.caption("impact and solver");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.impactWindow_s), "impact window", kSecond,
           {0.0, 10.0, 3, 0.01},
           "Sensor residuals from one sample before the impact to this long after it get a "
           "Huber loss (>= 0): the head's ring is not motion.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.impactHuberScale), "Huber scale", "\u03c3",
           {0.0, 100.0, 2, 0.5}, "Where the impact's Huber loss turns linear, in sigmas (> 0).");
  t.integer(PUTTKIN_NUMBER_FIELD(estimation.fused.maxIterations), "max iterations", 1.0, 1e6, 10.0,
            "Ceres iterations at most.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.fused.functionTolerance), "cost tol.", "",
           {0.0, 1.0, 10, 1e-10},
           "Stop when an iteration lowers the cost by less than this fraction (>= 0).");

  t.group("Phase detection");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.phases.rateSmoothingWindow_s), "rate smoothing", kSecond,
           {0.0, 10.0, 3, 0.01},
           "Length (> 0) of the centred moving mean of the gyro norm the static and swing "
           "tests look at.");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.phases.staticRateThreshold_rad_s), "static rate",
           kRadPerS, {0.0, 10.0, 3, 0.005},
           "A sample is static when the smoothed gyro norm of both IMUs is below this (> 0).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.phases.staticMargin_s), "static margin", kSecond,
           {0.0, 10.0, 2, 0.05},
           "Trimmed off each static window on the side towards the swing (>= 0).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.phases.minimumStaticDuration_s), "min static", kSecond,
           {0.0, 60.0, 2, 0.1},
           "Shortest static window (after the trim) accepted before and after the swing (> 0).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.phases.minimumSwingRate_rad_s), "min swing rate",
           kRadPerS, {0.0, 20.0, 3, 0.01},
           "A recording holds a swing when its fastest smoothed shaft rate exceeds this "
           "(> static rate).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.phases.impactSearchHalfWidth_s), "impact search",
           kSecond, {0.0, 5.0, 3, 0.01},
           "The impact is looked for within this time of the fastest forward rate (> 0).");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.phases.impactOnsetFraction), "onset fraction", "",
           {0.0, 1.0, 2, 0.05},
           "The impact's onset is the earliest sample whose jerk is at least this fraction of "
           "the largest, in (0, 1].");
  t.number(PUTTKIN_NUMBER_FIELD(estimation.phases.impactOnsetLookback_s), "onset lookback", kSecond,
           {0.0, 1.0, 3, 0.005}, "How far before the largest jerk its onset may lie (>= 0).");

  t.group("Validation");
  t.caption("reference");
  t.choice(PUTTKIN_NUMBER_FIELD(validation.reference.mode), "mode",
           {option(ReferenceMode::PlateOnly, "plate-only"),
            option(ReferenceMode::WholePutterOnly, "whole-putter-only"),
            option(ReferenceMode::PlateThenWholePutter, "plate-then-whole-putter")},
           "Which markers may be fitted: the sensor's plate, the whole rigid putter, or the "
           "plate when its fit is acceptable, else the whole putter.");
  t.number(PUTTKIN_NUMBER_FIELD(validation.reference.maxFitRms_m), "max fit RMS", kMetre,
           {0.0, 1.0, 4, 0.0005},
           "A fit whose RMS marker residual exceeds this is refused (> 0); 0.002 is the "
           "calibration's usable limit.");
  t.integer(PUTTKIN_NUMBER_FIELD(validation.reference.minMarkers), "min markers", 3.0, 1000.0, 1.0,
            "Visible markers a fit needs (>= 3).");
  t.number(PUTTKIN_NUMBER_FIELD(validation.reference.lowPassCutoff_hz), "low-pass cutoff", kHertz,
           {0.0, 1000.0, 1, 1.0},
           "-3 dB frequency of the zero-phase low-pass of the fitted poses (>= 0; 0 keeps "
           "each frame's own fit). 12 Hz keeps a stroke and halves the markers' noise.");
  t.caption("time sync");
  t.number(PUTTKIN_NUMBER_FIELD(validation.sync.minOffset_s), "min offset", kSecond,
           {-3600.0, 3600.0, 2, 0.1},
           "Lower end of the clock offsets searched (< max offset); a peak at either end is "
           "reported as \"peak at search limit\".");
  t.number(PUTTKIN_NUMBER_FIELD(validation.sync.maxOffset_s), "max offset", kSecond,
           {-3600.0, 3600.0, 2, 0.1}, "Upper end of the clock offsets searched (> min offset).");
  t.number(PUTTKIN_NUMBER_FIELD(validation.sync.minOverlap_s), "min overlap", kSecond,
           {0.0, 3600.0, 2, 0.1},
           "An offset counts only if the recordings overlap at least this long (>= 0)...");
  t.number(PUTTKIN_NUMBER_FIELD(validation.sync.minOverlapFraction), "overlap fraction", "",
           {0.0, 1.0, 2, 0.05}, "...and at least this fraction of the shorter one, in [0, 1].");
  t.number(PUTTKIN_NUMBER_FIELD(validation.sync.minSpeedStd_rad_s), "min speed std", kRadPerS,
           {0.0, 10.0, 3, 0.005},
           "A signal whose standard deviation is below this has nothing to correlate (>= 0).");
  t.number(PUTTKIN_NUMBER_FIELD(validation.sync.minPeakSeparation_s), "peak separation", kSecond,
           {0.0, 60.0, 2, 0.05},
           "Another correlation maximum at least this far from the best competes (>= 0)...");
  t.number(PUTTKIN_NUMBER_FIELD(validation.sync.minPeakMargin), "peak margin", "",
           {0.0, 1.0, 3, 0.01},
           "...and if it comes within this of the best, the sync is ambiguous (>= 0).");
  t.number(PUTTKIN_NUMBER_FIELD(validation.syncSpeedBaseline_s), "speed baseline", kSecond,
           {0.0, 10.0, 3, 0.01},
           "Baseline of the marker angular speed fed to the sync (> 0): wider than a frame, "
           "since a plate fit's noise differentiated frame to frame drowns the stroke.");
  t.caption("resample");
  t.number(PUTTKIN_NUMBER_FIELD(validation.resample.maxGap_s), "max gap", kSecond,
           {0.0, 10.0, 3, 0.01},
           "Longest time between valid marker samples across which to interpolate (> 0).");
  return t.take();
}

#undef PUTTKIN_NUMBER_FIELD
#undef PUTTKIN_TEXT_FIELD

/// "0.5", "1e-06": the shortest form that reads back to the same double.
std::string numberText(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

}  // namespace

const SettingsFieldTable& settingsFieldTable() {
  static const SettingsFieldTable table = buildTable();
  return table;
}

const SettingsField* findSettingsField(std::string_view key) {
  for (const SettingsField& field : settingsFieldTable().fields) {
    if (key == field.key()) return &field;
  }
  return nullptr;
}

bool sameValue(const SettingsField& field, const io::AnalysisSettings& a,
               const io::AnalysisSettings& b) {
  if (field.kind == FieldKind::Text) return field.access.text(a) == field.access.text(b);
  return field.access.number(a) == field.access.number(b);
}

bool sameSettings(const io::AnalysisSettings& a, const io::AnalysisSettings& b) {
  for (const SettingsField& field : settingsFieldTable().fields) {
    if (!sameValue(field, a, b)) return false;
  }
  return true;
}

void copyValue(const SettingsField& field, const io::AnalysisSettings& from,
               io::AnalysisSettings& to) {
  if (field.kind == FieldKind::Text) {
    field.access.setText(to, field.access.text(from));
  } else {
    field.access.setNumber(to, field.access.number(from));
  }
}

std::string findInvertedBand(const io::AnalysisSettings& settings) {
  constexpr std::string_view kLower = ".lower";
  for (const SettingsField& lower : settingsFieldTable().fields) {
    const std::string_view key = lower.key();
    if (key.size() <= kLower.size() || key.substr(key.size() - kLower.size()) != kLower) {
      continue;
    }
    const std::string band(key.substr(0, key.size() - kLower.size()));
    const SettingsField* upper = findSettingsField(band + ".upper");
    if (upper == nullptr) continue;
    const double lowerValue = lower.access.number(settings);
    const double upperValue = upper->access.number(settings);
    if (lowerValue > upperValue) {
      return band + ": lower " + numberText(lowerValue) + " is above upper " +
             numberText(upperValue);
    }
  }
  return {};
}

const char* choiceName(const SettingsField& field, int value) {
  for (const ChoiceOption& choice : field.choices) {
    if (choice.value == value) return choice.fileName;
  }
  return nullptr;
}

}  // namespace puttkin::ui
