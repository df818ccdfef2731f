#pragma once
// Every number the estimation pipelines read, with the thesis' values as defaults: the
// "estimation" section of the settings file. SI units; names carry them. Each field's unit,
// range and meaning are declared once, in pipelineSettingsSchema(); docs/SETTINGS.md shows
// them (its key tables are generated from the schema) and says why each default is what it is.

#include <string>

#include "core/common/settings_schema.h"
#include "core/estimation/madgwick.h"
#include "core/estimation/phase_segmentation.h"
#include "core/estimation/sqp_optimiser.h"

namespace puttkin::estimation {

/// A closed interval [lower, upper] (lower <= upper).
struct ValueRange {
  double lower = 0.0;
  double upper = 0.0;
};

/// Bounds of the optimised parameters, the same for every IMU; a bias bound applies to every
/// axis.
struct ParameterBounds {
  ValueRange beta_rad_s{0.0, 0.5};
  ValueRange gyroBias_rad_s{-0.05, 0.05};
  ValueRange accBias_m_s2{-0.2, 0.2};
};

/// A constraint lower <= g <= upper (lower < upper) that can be switched off.
struct BandConstraint {
  bool enabled = true;
  double lower = 0.0;
  double upper = 0.0;
};

/// A constraint |g| <= tolerance (> 0) standing for an equality g = 0, which would
/// over-determine the problem (docs/PIPELINES.md), that can be switched off.
struct ToleranceConstraint {
  bool enabled = true;
  double tolerance = 0.0;
};

/// Applied to each IMU in each static window (before and after the swing).
struct StaticPhaseConstraints {
  BandConstraint gravityNorm_m_s2{true, 9.80, 9.82};
  ToleranceConstraint meanAcceleration_m_s2{true, 0.01};
  ToleranceConstraint meanVelocity_m_s{true, 0.001};
  BandConstraint speed_m_s{true, 0.0, 0.005};
};

/// Applied over the swing: the height band of one model sensor.
struct SwingPhaseConstraints {
  BandConstraint height_m{true, 0.0, 0.1};
  std::string sensor = "head";
};

/// The sigmas of what the partial and proposed pipelines minimise besides the constraints
/// (docs/SETTINGS.md, `estimation.objective`).
struct ObjectiveSettings {
  double relativeOrientationSigma_deg = 0.1;
  double gyroBiasPriorSigma_rad_s = 0.001;
  double accBiasPriorSigma_m_s2 = 0.05;
};

/// The fused smoother (fused_smoother.h, docs/FUSED_SMOOTHER.md); it also reads
/// gyroIntegration, swing.height_m and swing.sensor.
struct FusedSettings {
  double gyroNoiseDensity_rad_s_rtHz = 1.75e-4;
  double accNoiseDensity_m_s2_rtHz = 1.96e-3;
  double gyroScaleError = 0.001;
  double accScaleError = 0.001;
  double axisAlignmentSigma_rad = 0.00175;
  double staticVelocitySigma_m_s = 0.003;
  double staticRateSigma_rad_s = 0.005;
  double accBiasPriorSigma_m_s2 = 0.05;
  double mountRotationPriorSigma_rad = 0.026;
  double leverArmPriorSigma_m = 0.0;
  double heightBandSigma_m = 0.05;
  double impactWindow_s = 0.06;
  double impactHuberScale = 3.0;
  int maxIterations = 50;
  double functionTolerance = 1e-6;
};

/// Everything the pipelines read.
struct PipelineSettings {
  PhaseSegmentationSettings phases;
  GyroIntegration gyroIntegration = GyroIntegration::IntervalMean;
  double standardBeta_rad_s = 0.1;
  double startBeta_rad_s = 0.0;
  ParameterBounds bounds;
  StaticPhaseConstraints staticPhases;
  SwingPhaseConstraints swing;
  ObjectiveSettings objective;
  OptimiserSettings optimiser;
  FusedSettings fused;
};

/// The descriptor of every field of PipelineSettings, in file order, with the checks across
/// fields (a range's lower <= upper, a band's lower < upper, ...).
const settings::Schema<PipelineSettings>& pipelineSettingsSchema();

/// The first problem of `settings` against pipelineSettingsSchema() (key paths relative to
/// PipelineSettings: "bounds.beta_rad_s"), or nothing.
std::optional<settings::Problem> findSettingsProblem(const PipelineSettings& settings);

/// findSettingsProblem() as "key.path: reason", or an empty string.
std::string findProblem(const PipelineSettings& settings);

}  // namespace puttkin::estimation
