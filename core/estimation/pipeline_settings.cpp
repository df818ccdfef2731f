#include "core/estimation/pipeline_settings.h"

namespace puttkin::estimation {
namespace {

using settings::Bound;
using settings::Description;
using settings::Range;
using settings::SchemaBuilder;

constexpr const char* kRadPerS = "rad/s";
constexpr const char* kMPerS2 = "m/s^2";
constexpr const char* kMPerS = "m/s";
constexpr const char* kMetre = "m";
constexpr const char* kSecond = "s";

std::string aboveText(double lower, double upper) {
  return "lower " + settings::numberText(lower) + " is above upper " + settings::numberText(upper);
}

/// The fields "lower" and "upper" of the ValueRange at `key`, and its lower <= upper.
template <typename Access>
void addValueRange(SchemaBuilder<PipelineSettings>& b, const std::string& key, Access range,
                   const char* caption, const char* unit, double step, const char* lowerMeaning,
                   const char* upperMeaning) {
  b.caption(caption);
  b.add(key + ".lower", [range](auto& s) -> auto& { return range(s).lower; },
        {"lower", unit, Range::any(), step, lowerMeaning});
  b.add(key + ".upper", [range](auto& s) -> auto& { return range(s).upper; },
        {"upper", unit, Range::any(), step, upperMeaning});
  b.rule(key, "lower <= upper", [range](const PipelineSettings& s) -> std::optional<std::string> {
    const ValueRange& r = range(s);
    if (r.lower > r.upper) return aboveText(r.lower, r.upper);
    return std::nullopt;
  });
  b.endCaption();
}

/// The fields of the BandConstraint at `key`, its lower < upper and, for a magnitude,
/// lower >= 0.
template <typename Access>
void addBand(SchemaBuilder<PipelineSettings>& b, const std::string& key, Access band,
             const char* caption, const char* unit, bool magnitude, double step,
             const char* enabledMeaning, const char* lowerMeaning, const char* upperMeaning) {
  b.caption(caption);
  b.add(key + ".enabled", [band](auto& s) -> auto& { return band(s).enabled; },
        {"enabled", "", Range::any(), 0.0, enabledMeaning});
  b.add(key + ".lower", [band](auto& s) -> auto& { return band(s).lower; },
        {"lower", unit, Range::any(), step, lowerMeaning});
  b.add(key + ".upper", [band](auto& s) -> auto& { return band(s).upper; },
        {"upper", unit, Range::any(), step, upperMeaning});
  b.rule(key, magnitude ? "lower < upper, lower >= 0" : "lower < upper",
         [band, magnitude](const PipelineSettings& s) -> std::optional<std::string> {
           const BandConstraint& c = band(s);
           if (c.lower > c.upper) return aboveText(c.lower, c.upper);
           if (!(c.lower < c.upper)) return std::string("lower must be < upper, both finite");
           if (magnitude && !(c.lower >= 0.0)) {
             return std::string("bounds on a magnitude must be >= 0");
           }
           return std::nullopt;
         });
  b.endCaption();
}

/// The fields of the ToleranceConstraint at `key`.
template <typename Access>
void addTolerance(SchemaBuilder<PipelineSettings>& b, const std::string& key, Access constraint,
                  const char* caption, const char* unit, double step, const char* enabledMeaning,
                  const char* toleranceMeaning) {
  b.caption(caption);
  b.add(key + ".enabled", [constraint](auto& s) -> auto& { return constraint(s).enabled; },
        {"enabled", "", Range::any(), 0.0, enabledMeaning});
  b.add(key + ".tolerance", [constraint](auto& s) -> auto& { return constraint(s).tolerance; },
        {"tolerance", unit, Range::positive(), step, toleranceMeaning});
  b.endCaption();
}

settings::Schema<PhaseSegmentationSettings> buildPhaseSchema() {
  SchemaBuilder<PhaseSegmentationSettings> b;
  const Range positive = Range::positive();
  const Range nonNegative = Range::nonNegative();
  b.group("", "Phase detection",
          "`PhaseSegmentationSettings` (`core/estimation/phase_segmentation.h`): the thresholds "
          "and margins of the phase segmentation.");
  b.add(PUTTKIN_SETTING(rateSmoothingWindow_s),
        {"rate smoothing", kSecond, positive, 0.01,
         "Length of the centred moving mean of the gyro norm the static and swing tests look "
         "at."});
  b.add(PUTTKIN_SETTING(staticRateThreshold_rad_s),
        {"static rate", kRadPerS, positive, 0.005,
         "A sample is static when the smoothed gyro norm of both IMUs is below this."});
  b.add(PUTTKIN_SETTING(staticMargin_s),
        {"static margin", kSecond, nonNegative, 0.05,
         "Trimmed off each static window on the side towards the swing."});
  b.add(PUTTKIN_SETTING(minimumStaticDuration_s),
        {"min static", kSecond, positive, 0.1,
         "Shortest static window (after the trim) accepted before and after the swing."});
  b.add(PUTTKIN_SETTING(minimumSwingRate_rad_s),
        {"min swing rate", kRadPerS, Range::any(), 0.01,
         "A recording holds a swing when its fastest smoothed shaft rate exceeds this."});
  b.rule("minimumSwingRate_rad_s", "> `staticRateThreshold_rad_s`",
         [](const PhaseSegmentationSettings& p) -> std::optional<std::string> {
           if (p.minimumSwingRate_rad_s > p.staticRateThreshold_rad_s) return std::nullopt;
           return "must exceed staticRateThreshold_rad_s (" +
                  settings::numberText(p.staticRateThreshold_rad_s) + "), found " +
                  settings::numberText(p.minimumSwingRate_rad_s);
         });
  b.add(PUTTKIN_SETTING(impactSearchHalfWidth_s),
        {"impact search", kSecond, positive, 0.01,
         "The impact is looked for within this time of the fastest forward rate."});
  b.add(PUTTKIN_SETTING(impactOnsetFraction),
        {"onset fraction", "", Range::between(Bound{0.0, false}, Bound{1.0, true}), 0.05,
         "The impact's onset is the earliest sample, at most `impactOnsetLookback_s` before the "
         "largest jerk, whose jerk is at least this fraction of the largest."});
  b.add(PUTTKIN_SETTING(impactOnsetLookback_s),
        {"onset lookback", kSecond, nonNegative, 0.005,
         "How far before the largest jerk its onset may lie."});
  return b.take();
}

settings::Schema<PipelineSettings> buildSchema() {
  SchemaBuilder<PipelineSettings> b;
  const Range positive = Range::positive();
  const Range nonNegative = Range::nonNegative();

  b.section("phases", &PipelineSettings::phases, phaseSegmentationSettingsSchema());

  b.group("", "Pipelines", "What the standard, partial and proposed pipelines share.");
  b.add(PUTTKIN_SETTING(gyroIntegration),
        {"gyro integration", "", Range::any(), 0.0,
         "How Madgwick propagates between samples (`madgwick.h`): `interval-mean`, the mean of "
         "samples k-1 and k (MTw samples are interval means); `latest-sample`, the rate of "
         "sample k, the published algorithm exactly."},
        {{static_cast<int>(GyroIntegration::IntervalMean), "interval-mean"},
         {static_cast<int>(GyroIntegration::LatestSample), "latest-sample"}});
  b.add(PUTTKIN_SETTING(standardBeta_rad_s),
        {"standard beta", kRadPerS, nonNegative, 0.01,
         "The standard pipeline's fixed gain for every IMU (the reference implementations' "
         "published default)."});
  b.add(PUTTKIN_SETTING(startBeta_rad_s),
        {"start beta", kRadPerS, nonNegative, 0.01,
         "The partial and proposed pipelines' starting gain, clipped into `bounds.beta_rad_s`. "
         "0 as in the thesis: a high gain lets the swing tilt the filter."});

  b.group("bounds", "Parameter bounds",
          "`ParameterBounds`: bounds of the optimised parameters, the same for every IMU; each "
          "bias bound applies to every axis.");
  addValueRange(
      b, "bounds.beta_rad_s", [](auto& s) -> auto& { return s.bounds.beta_rad_s; }, "beta bounds",
      kRadPerS, 0.01, "Lowest Madgwick gain the optimiser may choose (0: gyro integration alone).",
      "Highest Madgwick gain the optimiser may choose.");
  b.rule("bounds.beta_rad_s", "lower >= 0",
         [](const PipelineSettings& s) -> std::optional<std::string> {
           if (s.bounds.beta_rad_s.lower < 0.0) return std::string("beta must be >= 0");
           return std::nullopt;
         });
  addValueRange(
      b, "bounds.gyroBias_rad_s", [](auto& s) -> auto& { return s.bounds.gyroBias_rad_s; },
      "gyro bias (per axis)", kRadPerS, 0.001,
      "Lowest gyroscope bias per axis the optimiser may choose.",
      "Highest gyroscope bias per axis: room for a poor sensor without trading a large "
      "bias for the objective.");
  addValueRange(
      b, "bounds.accBias_m_s2", [](auto& s) -> auto& { return s.bounds.accBias_m_s2; },
      "accelerometer bias (per axis)", kMPerS2, 0.01,
      "Lowest accelerometer bias per axis the optimiser may choose.",
      "Highest accelerometer bias per axis.");

  b.group("staticPhases", "Static-phase constraints",
          "`StaticPhaseConstraints`: applied to each IMU in each static window (before and "
          "after the swing). The ranges are checked also when a constraint is disabled.");
  addBand(
      b, "staticPhases.gravityNorm_m_s2",
      [](auto& s) -> auto& { return s.staticPhases.gravityNorm_m_s2; }, "gravity norm", kMPerS2,
      true, 0.001,
      "|mean(f) - b_a| over each static window lies in the band: the bias-corrected specific "
      "force is gravity.",
      "Lower end of the gravity band.",
      "Upper end of the gravity band; on the window mean, since per-sample noise alone "
      "would leave the band.");
  addTolerance(
      b, "staticPhases.meanAcceleration_m_s2",
      [](auto& s) -> auto& { return s.staticPhases.meanAcceleration_m_s2; }, "mean acceleration",
      kMPerS2, 0.001,
      "|mean gravity-free acceleration| over each static window is at most the "
      "tolerance (the thesis' equality = 0).",
      "Tolerance of the mean acceleration: ten times the noise of a 1-s mean.");
  addTolerance(
      b, "staticPhases.meanVelocity_m_s",
      [](auto& s) -> auto& { return s.staticPhases.meanVelocity_m_s; }, "mean velocity", kMPerS,
      0.0001,
      "|mean velocity| over each static window is at most the tolerance (the thesis' "
      "equality = 0).",
      "Tolerance of the mean velocity.");
  addBand(
      b, "staticPhases.speed_m_s", [](auto& s) -> auto& { return s.staticPhases.speed_m_s; },
      "speed", kMPerS, true, 0.0005,
      "The speed |v| of every sample of each static window lies in the band.",
      "Lower end of the speed band; any speed meets 0.", "Upper end of the speed band.");

  b.group("swing", "Swing constraint", "`SwingPhaseConstraints`: applied over the swing.");
  addBand(
      b, "swing.height_m", [](auto& s) -> auto& { return s.swing.height_m; }, "height", kMetre,
      false, 0.005,
      "The height of `sensor` above its mean height in the first static window (navigation "
      "z, up) lies in the band at every swing sample.",
      "Lower end of the height band (may be negative).", "Upper end of the height band.");
  b.add(PUTTKIN_SETTING(swing.sensor),
        {"sensor", "", Range::any(), 0.0, "The model sensor the height band applies to."});
  b.rule("swing.sensor", "not empty", [](const PipelineSettings& s) -> std::optional<std::string> {
    if (s.swing.sensor.empty()) return std::string("empty");
    return std::nullopt;
  });

  b.group("objective", "Objective",
          "`ObjectiveSettings`: the sigmas of what the partial and proposed pipelines minimise "
          "besides the constraints (see below).");
  b.add(PUTTKIN_SETTING(objective.relativeOrientationSigma_deg),
        {"orientation \u03c3", "deg", positive, 0.01,
         "sigma_J: the relative-orientation error worth one unit of prior."});
  b.add(PUTTKIN_SETTING(objective.gyroBiasPriorSigma_rad_s),
        {"gyro bias \u03c3", kRadPerS, nonNegative, 0.0001,
         "sigma_w per axis (0: prior off): how far the gyro bias may stray from the "
         "static-window mean at the cost of one unit."});
  b.add(PUTTKIN_SETTING(objective.accBiasPriorSigma_m_s2),
        {"acc bias \u03c3", kMPerS2, nonNegative, 0.005,
         "sigma_a per axis (0: prior off): the accelerometer bias worth one unit."});

  b.group("optimiser", "Optimiser",
          "`OptimiserSettings`: stopping rules of the SQP (NLopt LD_SLSQP) and of the "
          "unconstrained fit, and its elastic mode.");
  b.add(PUTTKIN_SETTING(optimiser.maxEvaluations),
        {"max evaluations", "", positive, 10.0,
         "Evaluations of objective and constraints (each with its gradient) at most."});
  b.add(PUTTKIN_SETTING(optimiser.parameterTolerance),
        {"parameter tol.", "", nonNegative, 0.0001,
         "Stop when a step changes every scaled parameter by less than this (scales: 0.05 rad/s "
         "beta, 0.005 rad/s gyro bias, 0.02 m/s^2 acc bias)."});
  b.add(PUTTKIN_SETTING(optimiser.relativeObjectiveTolerance),
        {"objective tol.", "", nonNegative, 0.000001,
         "Stop when a step changes the objective by less than this fraction."});
  b.add(PUTTKIN_SETTING(optimiser.feasibilityTolerance),
        {"feasibility tol.", "", nonNegative, 0.0001,
         "A constraint counts as met within this, in units of its own band width."});
  b.add(PUTTKIN_SETTING(optimiser.violationPenalty),
        {"violation penalty", "", positive, 0.1,
         "Elastic mode: the cost of one band width of constraint violation, in objective "
         "units."});
  b.add(PUTTKIN_SETTING(optimiser.constraintBlock_s),
        {"constraint block", kSecond, nonNegative, 0.01,
         "Per-sample bounds (static speed, swing height) are checked as the extreme of each "
         "block of this duration; 0: one row per sample."});

  b.group("fused", "Fused smoother",
          "`FusedSettings`: the fused smoother (docs/FUSED_SMOOTHER.md), which also reads "
          "`gyroIntegration`, `swing.height_m` and `swing.sensor`. Each sigma is one standard "
          "deviation of its residual.");
  b.caption("sensor errors");
  b.add(PUTTKIN_SETTING(fused.gyroNoiseDensity_rad_s_rtHz),
        {"gyro noise", "rad/s/sqrt(Hz)", positive, 0.00001,
         "Gyroscope white-noise density; a sample's sigma is density x sqrt(rate)."});
  b.add(PUTTKIN_SETTING(fused.accNoiseDensity_m_s2_rtHz),
        {"acc noise", "m/s^2/sqrt(Hz)", positive, 0.0001, "Accelerometer white-noise density."});
  b.add(PUTTKIN_SETTING(fused.gyroScaleError),
        {"gyro scale error", "", nonNegative, 0.0001,
         "Scale-factor error, a fraction: adds this times |w| to each gyro residual's sigma."});
  b.add(PUTTKIN_SETTING(fused.accScaleError),
        {"acc scale error", "", nonNegative, 0.0001,
         "Scale-factor error, a fraction: adds this times |f| to each accelerometer residual's "
         "sigma."});
  b.add(PUTTKIN_SETTING(fused.axisAlignmentSigma_rad),
        {"axis alignment \u03c3", "rad", positive, 0.0001,
         "Prior sigma of the rotation of each gyroscope's and accelerometer's axes within its "
         "housing, per axis."});
  b.caption("rest and priors");
  b.add(PUTTKIN_SETTING(fused.staticVelocitySigma_m_s),
        {"static velocity \u03c3", kMPerS, positive, 0.0005,
         "Sigma of the zero velocity in the static windows: a still hand trembles at a few "
         "mm/s."});
  b.add(PUTTKIN_SETTING(fused.staticRateSigma_rad_s),
        {"static rate \u03c3", kRadPerS, positive, 0.0005,
         "Sigma of the zero body rate in the static windows."});
  b.add(PUTTKIN_SETTING(fused.accBiasPriorSigma_m_s2),
        {"acc bias \u03c3", kMPerS2, positive, 0.005,
         "Prior sigma of every accelerometer bias about zero, per axis."});
  b.add(PUTTKIN_SETTING(fused.mountRotationPriorSigma_rad),
        {"mount \u03c3", "rad", positive, 0.001,
         "Prior sigma of each sensor's mount rotation about the model's, per axis."});
  b.add(PUTTKIN_SETTING(fused.leverArmPriorSigma_m),
        {"lever arm \u03c3", kMetre, nonNegative, 0.0005,
         "Prior sigma of each sensor's lever-arm change, per axis; 0 holds the model's lever "
         "arm."});
  b.add(PUTTKIN_SETTING(fused.heightBandSigma_m),
        {"height band \u03c3", kMetre, positive, 0.005,
         "Softness of the swing height band: a sample this far outside costs one unit."});
  b.caption("impact and solver");
  b.add(PUTTKIN_SETTING(fused.impactWindow_s),
        {"impact window", kSecond, nonNegative, 0.01,
         "Sensor residuals from one sample before the impact to this long after it get a Huber "
         "loss: the head's ring is not motion."});
  b.add(PUTTKIN_SETTING(fused.impactHuberScale),
        {"Huber scale", "sigmas", positive, 0.5, "Where the impact's Huber loss turns linear."});
  b.add(PUTTKIN_SETTING(fused.maxIterations),
        {"max iterations", "", positive, 10.0, "Ceres iterations at most."});
  b.add(PUTTKIN_SETTING(fused.functionTolerance),
        {"cost tol.", "", nonNegative, 1e-10,
         "Stop when an iteration lowers the cost by less than this fraction."});
  return b.take();
}

}  // namespace

const settings::Schema<PhaseSegmentationSettings>& phaseSegmentationSettingsSchema() {
  static const settings::Schema<PhaseSegmentationSettings> schema = buildPhaseSchema();
  return schema;
}

const settings::Schema<PipelineSettings>& pipelineSettingsSchema() {
  static const settings::Schema<PipelineSettings> schema = buildSchema();
  return schema;
}

std::optional<settings::Problem> findSettingsProblem(const PipelineSettings& settings) {
  return settings::firstProblem(pipelineSettingsSchema(), settings);
}

std::string findProblem(const PipelineSettings& settings) {
  const std::optional<settings::Problem> problem = findSettingsProblem(settings);
  return problem ? problem->text() : std::string();
}

}  // namespace puttkin::estimation
