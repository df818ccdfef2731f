#pragma once
// A bounded, inequality-constrained smooth minimisation by sequential quadratic programming
// (NLopt's LD_SLSQP, Kraft's SLSQP) with exact gradients, which never throws its work away:
// it keeps the best point it evaluated (the feasible one with the lowest objective, else the
// least infeasible), reports progress after every evaluation and stops on a cancel request
// within one evaluation.
//
// Scaling: the solver works on x / typicalScale, so that parameters of very different
// magnitudes (a gain of 0.1 rad/s, a bias of 0.001 rad/s) take comparable steps.
//
// Elastic mode (always on when there are constraints): every constraint group g gets a slack
// s_g >= 0, its constraints become c_i(x) <= s_g, and the objective pays penalty * s_g. The
// extended problem is always feasible, so SLSQP never stalls on inconsistent linearised
// constraints; when the original problem is feasible and the penalty exceeds its multipliers
// the slacks end at 0 and the solution is the constrained one (an exact L1 penalty). "Best"
// is judged on that same merit, f + penalty * sum_g max(0, max_{i in g} c_i).

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

#include "core/common/run_control.h"

namespace puttkin::estimation {

/// Stopping rules of the SQP (NLopt LD_SLSQP) and of the unconstrained fit, and its elastic
/// mode. The optimiser owns them; the settings file's keys, units, ranges and meanings are
/// their descriptors in pipeline_settings.cpp (docs/SETTINGS.md, `estimation.optimiser`).
struct OptimiserSettings {
  int maxEvaluations = 150;
  double parameterTolerance = 1e-3;
  double relativeObjectiveTolerance = 1e-5;
  double feasibilityTolerance = 1e-3;
  double violationPenalty = 1.0;
  double constraintBlock_s = 0.1;
};

/// What the optimiser minimises: f(x) subject to c(x) <= 0 and lower <= x <= upper.
struct SmoothProblem {
  Eigen::VectorXd start;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  Eigen::VectorXd typicalScale;  ///< > 0 per parameter
  Eigen::Index constraintCount = 0;
  /// The group (in [0, groupCount)) of every constraint; empty puts all in one group.
  std::vector<std::size_t> constraintGroups;
  std::size_t groupCount = 0;
  /// Fills f, its gradient, c (constraintCount) and dc/dx (constraintCount x n) at x.
  std::function<void(const Eigen::VectorXd& x, double& f, Eigen::VectorXd& gradient,
                     Eigen::VectorXd& constraints, Eigen::MatrixXd& jacobian)>
      evaluate;
};

/// Why a solve stopped. Every status keeps the best point (see the header comment).
enum class SqpStatus {
  Converged,       ///< a tolerance was met with every constraint met
  Stalled,         ///< no further progress (round-off), every constraint met
  MaxEvaluations,  ///< the evaluation budget ran out
  Infeasible,      ///< converged with some constraint violated
  Cancelled,       ///< stopped on request
  Failed,          ///< NLopt failed or an evaluation threw; the message says which
};

struct SqpResult {
  Eigen::VectorXd x;  ///< the best point (see the header comment); the start if none was evaluated
  double objective = 0.0;
  double maxViolation = 0.0;  ///< max(0, max c) at x
  int evaluations = 0;
  SqpStatus status = SqpStatus::Failed;
  std::string message;
};

/// Minimises `problem`. The start is clipped into the bounds. A constraint counts as met when
/// c <= settings.feasibilityTolerance. Progress: one report per evaluation, with the fraction
/// evaluations / settings.maxEvaluations of the budget and no stage (the caller names it,
/// RunControl::named). Exceptions thrown by
/// problem.evaluate stop the solve and come back as status Failed with their message (the
/// best point so far kept). Throws std::invalid_argument when sizes disagree or a bound pair
/// is inverted.
SqpResult minimiseSqp(const SmoothProblem& problem, const OptimiserSettings& settings,
                      const RunControl& control);

}  // namespace puttkin::estimation
