#include "core/estimation/pipeline_settings.h"

#include <cmath>

namespace puttkin::estimation {
namespace {

std::string rangeProblem(const char* name, const ValueRange& range) {
  if (!std::isfinite(range.lower) || !std::isfinite(range.upper) || range.lower > range.upper) {
    return std::string(name) + ": lower must be <= upper, both finite";
  }
  return {};
}

std::string bandProblem(const char* name, const BandConstraint& band, bool positiveUpper) {
  if (!std::isfinite(band.lower) || !std::isfinite(band.upper) || !(band.lower < band.upper)) {
    return std::string(name) + ": lower must be < upper, both finite";
  }
  if (positiveUpper && !(band.lower >= 0.0)) {
    return std::string(name) + ": bounds on a magnitude must be >= 0";
  }
  return {};
}

std::string toleranceProblem(const char* name, const ToleranceConstraint& constraint) {
  if (!(constraint.tolerance > 0.0 && std::isfinite(constraint.tolerance))) {
    return std::string(name) + ": the tolerance must be finite and > 0";
  }
  return {};
}

}  // namespace

std::string findProblem(const PipelineSettings& settings) {
  const ParameterBounds& bounds = settings.bounds;
  const StaticPhaseConstraints& still = settings.staticPhases;
  for (std::string problem : {
           rangeProblem("bounds.beta_rad_s", bounds.beta_rad_s),
           rangeProblem("bounds.gyroBias_rad_s", bounds.gyroBias_rad_s),
           rangeProblem("bounds.accBias_m_s2", bounds.accBias_m_s2),
           bandProblem("staticPhases.gravityNorm_m_s2", still.gravityNorm_m_s2, true),
           toleranceProblem("staticPhases.meanAcceleration_m_s2", still.meanAcceleration_m_s2),
           toleranceProblem("staticPhases.meanVelocity_m_s", still.meanVelocity_m_s),
           bandProblem("staticPhases.speed_m_s", still.speed_m_s, true),
           bandProblem("swing.height_m", settings.swing.height_m, false),
       }) {
    if (!problem.empty()) return problem;
  }
  if (bounds.beta_rad_s.lower < 0.0) return "bounds.beta_rad_s: beta must be >= 0";
  if (!(settings.standardBeta_rad_s >= 0.0 && std::isfinite(settings.standardBeta_rad_s))) {
    return "standardBeta_rad_s: must be finite and >= 0";
  }
  if (!(settings.startBeta_rad_s >= 0.0 && std::isfinite(settings.startBeta_rad_s))) {
    return "startBeta_rad_s: must be finite and >= 0";
  }
  if (settings.swing.sensor.empty()) return "swing.sensor: empty";
  const ObjectiveSettings& objective = settings.objective;
  if (!(objective.relativeOrientationSigma_deg > 0.0 &&
        std::isfinite(objective.relativeOrientationSigma_deg))) {
    return "objective.relativeOrientationSigma_deg: must be finite and > 0";
  }
  if (!(objective.gyroBiasPriorSigma_rad_s >= 0.0 &&
        std::isfinite(objective.gyroBiasPriorSigma_rad_s)) ||
      !(objective.accBiasPriorSigma_m_s2 >= 0.0 &&
        std::isfinite(objective.accBiasPriorSigma_m_s2))) {
    return "objective: prior sigmas must be finite and >= 0";
  }
  const OptimiserSettings& optimiser = settings.optimiser;
  if (optimiser.maxEvaluations <= 0) return "optimiser.maxEvaluations: must be > 0";
  if (!(optimiser.parameterTolerance >= 0.0) || !(optimiser.relativeObjectiveTolerance >= 0.0) ||
      !(optimiser.feasibilityTolerance >= 0.0)) {
    return "optimiser: tolerances must be >= 0";
  }
  if (!(optimiser.violationPenalty > 0.0 && std::isfinite(optimiser.violationPenalty))) {
    return "optimiser.violationPenalty: must be finite and > 0";
  }
  if (!(optimiser.constraintBlock_s >= 0.0 && std::isfinite(optimiser.constraintBlock_s))) {
    return "optimiser.constraintBlock_s: must be finite and >= 0";
  }
  const FusedSettings& fused = settings.fused;
  const auto positive = [](double value) { return value > 0.0 && std::isfinite(value); };
  const auto nonNegative = [](double value) { return value >= 0.0 && std::isfinite(value); };
  if (!positive(fused.gyroNoiseDensity_rad_s_rtHz) || !positive(fused.accNoiseDensity_m_s2_rtHz) ||
      !positive(fused.staticVelocitySigma_m_s) || !positive(fused.staticRateSigma_rad_s) ||
      !positive(fused.accBiasPriorSigma_m_s2) || !positive(fused.mountRotationPriorSigma_rad) ||
      !positive(fused.axisAlignmentSigma_rad) || !positive(fused.heightBandSigma_m) ||
      !positive(fused.impactHuberScale)) {
    return "fused: noise densities, sigmas and the Huber scale must be finite and > 0";
  }
  if (!nonNegative(fused.gyroScaleError) || !nonNegative(fused.accScaleError) ||
      !nonNegative(fused.leverArmPriorSigma_m) || !nonNegative(fused.impactWindow_s) ||
      !nonNegative(fused.functionTolerance)) {
    return "fused: scale errors, leverArmPriorSigma_m, impactWindow_s and functionTolerance must "
           "be finite and >= 0";
  }
  if (fused.maxIterations <= 0) return "fused.maxIterations: must be > 0";
  return {};
}

}  // namespace puttkin::estimation
