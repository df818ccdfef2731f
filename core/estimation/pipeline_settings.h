#pragma once
// Every number the estimation pipelines use (METHOD sections 4-6 and 11), with the thesis'
// values as defaults. The settings file (core/session/settings_file.h, docs/SETTINGS.md) holds
// exactly these fields; the GUI edits the same file. SI units; names carry them.

#include <string>

#include "core/estimation/madgwick.h"
#include "core/estimation/phase_segmentation.h"

namespace puttkin::estimation {

/// A closed interval [lower, upper].
struct ValueRange {
  double lower = 0.0;
  double upper = 0.0;
};

/// Bounds of the optimised parameters, the same for every IMU. Thesis section 3.3.2: "for each
/// parameter, an upper and lower limit". Each bias bound applies to every axis.
struct ParameterBounds {
  /// Madgwick gain, rad/s. Default [0, 0.5]: 0 is gyro integration alone, 0.5 follows the
  /// accelerometer within about a second, far past what a swing tolerates.
  ValueRange beta_rad_s{0.0, 0.5};
  /// Gyroscope bias per axis, rad/s. Default +-0.05 (2.9 deg/s): an MTw's turn-on bias after
  /// warm-up is about 0.2 deg/s, so this leaves room for a poor sensor without letting the
  /// optimiser trade a large bias for the objective.
  ValueRange gyroBias_rad_s{-0.05, 0.05};
  /// Accelerometer bias per axis, m/s^2. Default +-0.2 (20 mg), ten times a calibrated MTw's
  /// residual.
  ValueRange accBias_m_s2{-0.2, 0.2};
};

/// A constraint g with lower <= g <= upper that can be switched off.
struct BandConstraint {
  bool enabled = true;
  double lower = 0.0;
  double upper = 0.0;
};

/// A constraint |g| <= tolerance standing for the thesis' equality g = 0 (METHOD section 11:
/// the equalities over-determine the problem, so they are narrow bands).
struct ToleranceConstraint {
  bool enabled = true;
  double tolerance = 0.0;
};

/// Applied to each IMU in each static window (before and after the swing).
struct StaticPhaseConstraints {
  /// |mean(f) - b_a| over the window, m/s^2: the bias-corrected specific force is gravity.
  /// Thesis: [9.80, 9.82]. On the window mean, not per sample: per-sample noise of an MTw at
  /// 100 Hz (about 0.014 m/s^2 per axis) alone would leave the band.
  BandConstraint gravityNorm_m_s2{true, 9.80, 9.82};
  /// |mean gravity-free acceleration| over the window, m/s^2 (thesis: = 0). Default 0.01:
  /// ten times the noise of a 1-s mean.
  ToleranceConstraint meanAcceleration_m_s2{true, 0.01};
  /// |mean velocity| over the window, m/s (thesis: = 0). Default 0.001.
  ToleranceConstraint meanVelocity_m_s{true, 0.001};
  /// Speed |v| of every sample of the window, m/s. Thesis: max speed within [0, 0.005]. The
  /// lower bound is met by any speed; only upper binds.
  BandConstraint speed_m_s{true, 0.0, 0.005};
};

/// Applied over the swing.
struct SwingPhaseConstraints {
  /// Height of `sensor` above its mean height in the first static window (navigation z, up),
  /// every swing sample, m. Thesis: [0, 0.1] for the head.
  BandConstraint height_m{true, 0.0, 0.1};
  /// The model sensor the height band applies to. Default "head".
  std::string sensor = "head";
};

/// What the partial and proposed pipelines minimise besides the constraints:
///   J / sigma_J^2 + sum over IMUs |b_w - b_w,static|^2 / sigma_w^2 + |b_a|^2 / sigma_a^2
/// J is the thesis' relative-orientation objective (pipeline.h). The two priors are ours: J
/// cannot see a gyro bias that both IMUs share (a common rotation rate leaves their relative
/// orientation unchanged), nor most of an accelerometer bias, so without them the optimiser
/// drifts along those directions wherever J is flat. b_w,static is the mean gyro over both
/// static windows, the measurement of the bias the thesis starts from. A sigma of 0 turns its
/// prior off (the thesis' objective alone).
struct ObjectiveSettings {
  /// sigma_J, deg (> 0): the relative-orientation error worth one unit of prior. Default 0.1.
  double relativeOrientationSigma_deg = 0.1;
  /// sigma_w, rad/s per axis (>= 0). Default 0.001 (0.06 deg/s): the error of a static-window
  /// mean with hand tremor.
  double gyroBiasPriorSigma_rad_s = 0.001;
  /// sigma_a, m/s^2 per axis (>= 0). Default 0.05 (5 mg), a few times an MTw's residual.
  double accBiasPriorSigma_m_s2 = 0.05;
};

/// Stopping rules of the SQP (NLopt LD_SLSQP) and of the unconstrained fit.
struct OptimiserSettings {
  /// Evaluations of objective and constraints (each with its gradient) at most. Default 150.
  int maxEvaluations = 150;
  /// Stop when a step changes every scaled parameter (StrokeProblem::typicalScale: 0.05 rad/s
  /// for beta, 0.005 rad/s and 0.02 m/s^2 for the biases) by less than this. Default 1e-3.
  double parameterTolerance = 1e-3;
  /// Stop when a step changes the objective by less than this fraction. Default 1e-5: on
  /// simulated trials tighter tolerances (down to 1e-9 and 1e-6) change the position RMSE by
  /// less than 0.1 mm and cost twice the evaluations.
  double relativeObjectiveTolerance = 1e-5;
  /// A constraint counts as met within this, in units of its own band width (tolerance or
  /// upper - lower). Default 1e-3.
  double feasibilityTolerance = 1e-3;
  /// Elastic mode (METHOD section 11: on honest data a constraint can be infeasible, and the
  /// solver must still return its best point). Each constraint group g may be exceeded by a
  /// slack s_g >= 0, in band widths, which costs violationPenalty * s_g in the objective: an
  /// exact penalty, so a feasible problem keeps its constrained solution when the penalty
  /// exceeds the constraint's multiplier. In units of the objective (a band width of
  /// violation costs as much as J = sigma_J^2). Default 1: on simulated trials with honest
  /// tremor and MTw errors, penalties from 0.3 to 3 give the same accuracy, while 100 lets
  /// constraints that the data cannot meet (tremor above the speed bound, unmodelled scale
  /// and misalignment errors) tilt the filters by degrees to shave their violations.
  double violationPenalty = 1.0;
  /// Bounds that hold at every sample (static-phase speed, swing height) are checked as the
  /// extreme of each block of this duration, s: exact, with one constraint row per block
  /// instead of per sample. 0 gives one row per sample. Default 0.1: SLSQP's subproblems with
  /// per-sample rows (about 1100 on a 6 s trial) took 40 % of the proposed pipeline's time;
  /// on simulated trials blocks of 0.05 to 0.2 s give the same accuracy.
  double constraintBlock_s = 0.1;
};

/// The fused smoother (fused_smoother.h, docs/FUSED_SMOOTHER.md). It also reads
/// gyroIntegration, swing.height_m and swing.sensor. Each sigma is one standard deviation of
/// its residual; what the sensors measure is weighted by their noise densities, what they do
/// not (rest, priors) by how well it is known.
struct FusedSettings {
  /// Gyroscope white-noise density, rad/s/sqrt(Hz) (> 0). A sample is an interval mean, so its
  /// sigma is density * sqrt(rate). Default 1.75e-4 (0.01 deg/s/sqrt(Hz), the MTw datasheet).
  double gyroNoiseDensity_rad_s_rtHz = 1.75e-4;
  /// Accelerometer white-noise density, m/s^2/sqrt(Hz) (> 0). Default 1.96e-3 (200 ug/sqrt(Hz),
  /// the MTw datasheet).
  double accNoiseDensity_m_s2_rtHz = 1.96e-3;
  /// Scale-factor error of the gyroscope, a fraction (>= 0): each gyro residual's sigma is the
  /// root sum of squares of the noise and this times the measured |w|. Default 0.001 (the
  /// MTw's 0.1 %): at a swing's 3 rad/s it is twice the noise.
  double gyroScaleError = 0.001;
  /// The same for the accelerometer, on the measured |f| (gravity included). Default 0.001.
  double accScaleError = 0.001;
  /// Sigma of the prior of the rotation of each gyroscope's and accelerometer's axes within
  /// its housing, per axis, rad (> 0). Default 0.00175 (0.1 deg, the MTw's alignment error).
  double axisAlignmentSigma_rad = 0.00175;
  /// Sigma of the reference sensor's zero velocity at every sample of both static windows,
  /// m/s (> 0). Default 0.003: a still hand trembles at a few mm/s (METHOD section 11).
  double staticVelocitySigma_m_s = 0.003;
  /// Sigma of its zero body rate over every interval of both static windows, rad/s (> 0).
  /// Default 0.005: tremor of a few mm/s about a pivot a metre away, with margin.
  double staticRateSigma_rad_s = 0.005;
  /// Sigma of the prior of every accelerometer bias about zero, per axis, m/s^2 (> 0). Default
  /// 0.05 (5 mg), a few times a calibrated MTw's residual: two static orientations do not
  /// observe all of it.
  double accBiasPriorSigma_m_s2 = 0.05;
  /// Sigma of the prior of each sensor's mount rotation about the model's, per axis, rad
  /// (> 0). Default 0.026 (1.5 deg): taped plates sit 0.5-1 deg off, relative to each other up
  /// to about 2 deg.
  double mountRotationPriorSigma_rad = 0.026;
  /// Sigma of the prior of each sensor's lever-arm change, per axis, m (>= 0; 0 holds the
  /// model's lever arm). Default 0: a calibrated model's lever arm is known to about a
  /// millimetre, and the data observe it weakly (through the rotational terms of the head's
  /// specific force, against its accelerometer bias). On the 22 simulated trials of the
  /// sample session a sigma of 0.005 found changes of 2-5 mm where the truth has none and
  /// moved the mount's rotation by up to 0.4 deg, for no gain (swing position RMSE medians
  /// 2.3 / 2.8 mm against 2.3 / 2.7 held).
  double leverArmPriorSigma_m = 0.0;
  /// Softness of the swing height band (swing.height_m), m (> 0): a sample this far outside
  /// the band costs one unit. Default 0.05: a guard against gross drift, not a measurement.
  /// The band is not exact (a head with forward shaft lean at address passes up to about 8 mm
  /// below its address height at the bottom of the stroke, simulated): at 0.005 the band pulled
  /// perfect-sensor estimates 5 mm and 0.17 deg off, at 0.05 by less than 0.5 mm.
  double heightBandSigma_m = 0.05;
  /// The accelerometer and gyroscope residuals from one sample before the impact to this long
  /// after it get a Huber loss, s (>= 0). Default 0.06: the head's ring decays in 12 ms, five
  /// time constants.
  double impactWindow_s = 0.06;
  /// Where the Huber loss turns linear, in sigmas (> 0). Default 3.
  double impactHuberScale = 3.0;
  /// Ceres iterations at most (> 0). Default 50.
  int maxIterations = 50;
  /// Stop when an iteration lowers the cost by less than this fraction (>= 0). Default 1e-6:
  /// the cost is half a chi-square of tens of thousands of residuals (about 10^4 at the end),
  /// so this stops when a step gains less than 0.01 of it. At 1e-9, 3 of 22 trials at 3x the
  /// MTw's errors ran out of iterations creeping by 1e-9 per step, for changes below 0.05 mm
  /// and 0.001 deg (docs/FUSED_SMOOTHER.md, "Speed").
  double functionTolerance = 1e-6;
};

/// Everything the pipelines read.
struct PipelineSettings {
  PhaseSegmentationSettings phases;
  /// How Madgwick propagates between samples (madgwick.h). Default IntervalMean (MTw).
  GyroIntegration gyroIntegration = GyroIntegration::IntervalMean;
  /// The standard pipeline's fixed gain for every IMU, rad/s. Default 0.1, the published
  /// default of the reference implementations.
  double standardBeta_rad_s = 0.1;
  /// The partial and proposed pipelines' starting gain, rad/s (clipped into the beta bounds).
  /// Default 0, as the thesis (section 3.3.2: "beta and b_a were initialised to null values"):
  /// a high gain lets the swing's accelerations tilt the filter, which puts the start far from
  /// the constraints.
  double startBeta_rad_s = 0.0;
  ParameterBounds bounds;
  StaticPhaseConstraints staticPhases;
  SwingPhaseConstraints swing;
  ObjectiveSettings objective;
  OptimiserSettings optimiser;
  FusedSettings fused;
};

/// The first problem with `settings`, or an empty string: ranges with lower > upper,
/// negative gains, tolerances or sigmas, a non-positive evaluation
/// budget, an empty swing sensor name. (Phase settings are checked by segmentPhases().)
std::string findProblem(const PipelineSettings& settings);

}  // namespace puttkin::estimation
