#pragma once
// The optimisation problem of the partial and proposed pipelines (pipeline.h): parameters,
// bounds, the relative-orientation objective and the constraints, evaluated with exact
// derivatives (each IMU's pass runs on ceres::Jet; the objective's pair terms on Jets of both
// IMUs' parameters).
//
// Parameters: per IMU in model order, the free ones of (beta, gyro bias xyz, acc bias xyz);
// fixed ones keep their start value. Natural units (rad/s, m/s^2).
//
// Constraints are returned as c(x) <= 0, each normalised by its band's width so that 1 means
// "violated by a whole band": for a band lower <= g <= upper, (g - upper) / (upper - lower)
// and (lower - g) / (upper - lower); for a bound on a norm, |g| <= tol, the smoothed norm
// (sqrt(|g|^2 + (tol/10)^2) - tol) / tol (its gradient exists at g = 0). Which constraints exist is
// fixed when the problem is built (phases and settings), so their count never changes between
// evaluations.
//
// Bounds that hold at every sample (static-phase speed, swing height) enter as one row per
// block of settings.optimiser.constraintBlock_s (the block's largest speed; its highest and
// lowest height): exact values, so a point the optimiser finds feasible is feasible sample by
// sample, with about a tenth of the rows that SLSQP's quadratic subproblems would otherwise
// carry (they cost more than the filter passes with one row per sample).

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/estimation/pipeline.h"
#include "core/estimation/sensor_pass.h"

namespace puttkin::estimation {

/// Which of the 7 parameters of every IMU are optimised.
struct FreeParameters {
  bool beta = true;
  bool gyroBias = true;
  bool accBias = true;
};

/// The proposed pipeline's start for the accelerometer biases (docs/PIPELINES.md, "Starts"):
/// with each IMU's gain and gyro bias fixed at `parameters`, Gauss-Newton steps on
/// b_a for the static windows' mean gravity-free acceleration and mean velocity (targets 0,
/// each weighted by its tolerance in settings.staticPhases) plus the accelerometer-bias
/// prior. Returns `parameters` with the fitted b_a, clipped into the bounds.
std::vector<SensorParameters<double>> fitAccelerometerBiasesToStaticWindows(
    const EstimationInput& input, const PipelineSettings& settings,
    std::vector<SensorParameters<double>> parameters);

class StrokeProblem {
 public:
  /// Values and derivatives at one point. `jacobian` is constraintCount x parameterCount.
  struct Evaluation {
    /// The minimised objective (ObjectiveSettings): J / sigma_J^2 plus the priors.
    double value = 0.0;
    /// J alone, deg^2 (the thesis' objective).
    double relativeOrientation_deg2 = 0.0;
    Eigen::VectorXd gradient;
    Eigen::VectorXd constraints;
    Eigen::MatrixXd jacobian;
  };

  /// `start` holds every IMU's parameters (model order); the free ones are the optimiser's
  /// start point. `constrained` adds the constraints of settings.staticPhases and
  /// settings.swing. Throws std::invalid_argument when the counts disagree, the input has
  /// fewer than two IMUs, or the swing sensor is not a model sensor.
  StrokeProblem(const EstimationInput& input, const PipelineSettings& settings,
                std::vector<SensorParameters<double>> start, FreeParameters free, bool constrained);
  ~StrokeProblem();
  StrokeProblem(const StrokeProblem&) = delete;
  StrokeProblem& operator=(const StrokeProblem&) = delete;

  std::size_t parameterCount() const { return slots_.size(); }
  std::size_t constraintCount() const;

  /// The constraint group (ConstraintReport order) of every constraint row.
  std::vector<std::size_t> constraintGroups() const;
  std::size_t constraintGroupCount() const { return groups_.size(); }

  Eigen::VectorXd startPoint() const;
  Eigen::VectorXd lowerBounds() const;
  Eigen::VectorXd upperBounds() const;
  /// Typical magnitude of each parameter (for the optimiser's scaling): 0.05 rad/s for beta,
  /// 0.005 rad/s for gyro biases, 0.02 m/s^2 for accelerometer biases.
  Eigen::VectorXd typicalScale() const;

  /// Every IMU's parameters at `x` (free ones from x, fixed ones from the start).
  std::vector<SensorParameters<double>> unpack(const Eigen::VectorXd& x) const;

  /// Fills `evaluation` (reusing its storage). Not thread-safe: the problem keeps the
  /// filter passes' storage between calls.
  void evaluate(const Eigen::VectorXd& x, Evaluation& evaluation) const;
  Evaluation evaluate(const Eigen::VectorXd& x) const;

  /// The constraint groups at `x`, in natural units (empty when unconstrained).
  std::vector<ConstraintReport> report(const Eigen::VectorXd& x) const;

 private:
  struct Slot {
    std::size_t sensor;
    int component;  ///< 0 beta, 1-3 gyro bias, 4-6 acc bias
  };
  /// One constrained quantity: a window statistic or one sample's value.
  enum class Quantity {
    GravityNorm,
    MeanAccelerationSquared,
    MeanVelocitySquared,
    MaxSpeedSquared,
    MinSpeedSquared,
    MaxHeight,
    MinHeight
  };
  /// Which side of its group's band a term is checked against (the Max quantities go with
  /// Upper, the Min ones with Lower).
  enum class Side { Both, Upper, Lower };
  struct Term {
    std::size_t sensor;
    Quantity quantity;
    SampleRange window;  ///< samples the statistic runs over (a window or a block)
    std::size_t group;   ///< index into groups_
    int staticWindow;    ///< 0 before, 1 after the swing; -1 for swing terms
    Side side;
  };
  struct Group {
    std::string name;
    double lower;  ///< natural units (not squared)
    double upper;
    bool squared;  ///< the terms hold squares of the natural value
  };

  /// Constraint rows of `term` (0 to 2).
  std::size_t rowCount(const Term& term) const;

  /// The largest (Side::Upper) or smallest (Side::Lower) valueAt(k) over the term's samples.
  template <typename T, typename SampleValue>
  static T extreme(const Term& term, const SampleValue& valueAt);

  /// The values of `sensor`'s terms, in term order, into `values`.
  template <typename T>
  void quantities(std::size_t sensor, const SensorPass<T>& pass,
                  const SensorParameters<T>& parameters, std::vector<T>& values) const;

  struct Workspace;  ///< the Jet passes, kept between evaluations
  std::unique_ptr<Workspace> workspace_;
  const EstimationInput& input_;
  const PipelineSettings& settings_;
  std::vector<SensorParameters<double>> start_;
  std::vector<Slot> slots_;
  std::vector<Term> terms_;
  std::vector<Group> groups_;
  std::vector<Eigen::Matrix3d> toFirstSensor_;  ///< R_1k per sensor (identity for the first)
  std::vector<Eigen::Vector3d> meanStaticForce_m_s2_[2];  ///< per window, per sensor
  std::vector<Eigen::Vector3d> staticGyroMean_rad_s_;     ///< per sensor, both windows
};

}  // namespace puttkin::estimation
