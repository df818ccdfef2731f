#include "core/estimation/sqp_optimiser.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace puttkin::estimation {
namespace {

/// Shared by NLopt's objective and constraint callbacks. NLopt asks for f and c separately at
/// the same point, so one evaluation of the problem serves both; the slacks do not enter it.
struct SolveState {
  const SmoothProblem* problem = nullptr;
  const OptimiserSettings* settings = nullptr;
  const RunControl* control = nullptr;
  nlopt_opt optimiser = nullptr;
  Eigen::Index parameterCount = 0;
  std::vector<std::size_t> groupOf;  ///< per constraint
  std::size_t groupCount = 0;

  Eigen::VectorXd lastScaled;
  bool lastValid = false;
  double f = 0.0;
  Eigen::VectorXd gradient;
  Eigen::VectorXd constraints;
  Eigen::MatrixXd jacobian;

  int evaluations = 0;
  bool haveBest = false;
  Eigen::VectorXd bestX;
  double bestObjective = 0.0;
  double bestViolation = 0.0;
  double bestMerit = 0.0;
  std::string error;

  /// max(0, max c_i) per group at the last evaluation.
  std::vector<double> groupViolations() const {
    std::vector<double> violation(groupCount, 0.0);
    for (Eigen::Index i = 0; i < constraints.size(); ++i) {
      double& worst = violation[groupOf[static_cast<std::size_t>(i)]];
      worst = std::max(worst, constraints[i]);
    }
    return violation;
  }

  void evaluateAt(const double* scaled) {
    const Eigen::Map<const Eigen::VectorXd> xs(scaled, parameterCount);
    if (lastValid && xs == lastScaled) return;
    const Eigen::VectorXd x = xs.cwiseProduct(problem->typicalScale);
    problem->evaluate(x, f, gradient, constraints, jacobian);
    if (constraints.size() != problem->constraintCount || gradient.size() != parameterCount ||
        jacobian.rows() != problem->constraintCount || jacobian.cols() != parameterCount) {
      throw std::logic_error("SQP: the problem returned values of the wrong size");
    }
    lastScaled = xs;
    lastValid = true;
    ++evaluations;
    const std::vector<double> violations = groupViolations();
    double violation = 0.0;
    double penalty = 0.0;
    for (double v : violations) {
      violation = std::max(violation, v);
      penalty += v;
    }
    const double merit = f + settings->violationPenalty * penalty;
    if (std::isfinite(merit) && (!haveBest || merit < bestMerit)) {
      haveBest = true;
      bestX = x;
      bestObjective = f;
      bestViolation = violation;
      bestMerit = merit;
    }
    const double budgetUsed =
        settings->maxEvaluations > 0
            ? std::min(1.0, static_cast<double>(evaluations) / settings->maxEvaluations)
            : 1.0;
    control->report({{}, budgetUsed, evaluations, f, violation});
    if (control->cancelRequested()) nlopt_force_stop(optimiser);
  }
};

/// Evaluates the problem at `x`; a throwing evaluation stops the solve with its message.
bool evaluateOrStop(SolveState* state, const double* x) {
  try {
    state->evaluateAt(x);
    return true;
  } catch (const std::exception& error) {
    state->error = error.what();
    nlopt_force_stop(state->optimiser);
    return false;
  }
}

double objectiveCallback(unsigned n, const double* x, double* gradient, void* data) {
  auto* state = static_cast<SolveState*>(data);
  if (!evaluateOrStop(state, x)) return std::numeric_limits<double>::quiet_NaN();
  const auto parameters = static_cast<unsigned>(state->parameterCount);
  double value = state->f;
  for (unsigned j = parameters; j < n; ++j) value += state->settings->violationPenalty * x[j];
  if (gradient != nullptr) {
    for (unsigned j = 0; j < parameters; ++j) {
      gradient[j] = state->gradient[j] * state->problem->typicalScale[j];
    }
    for (unsigned j = parameters; j < n; ++j) gradient[j] = state->settings->violationPenalty;
  }
  return value;
}

void constraintCallback(unsigned m, double* result, unsigned n, const double* x, double* gradient,
                        void* data) {
  auto* state = static_cast<SolveState*>(data);
  if (!evaluateOrStop(state, x)) {
    std::fill(result, result + m, std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const auto parameters = static_cast<unsigned>(state->parameterCount);
  for (unsigned i = 0; i < m; ++i) {
    const unsigned slack = parameters + static_cast<unsigned>(state->groupOf[i]);
    result[i] = state->constraints[i] - x[slack];
    if (gradient == nullptr) continue;
    double* row = gradient + static_cast<std::size_t>(i) * n;
    for (unsigned j = 0; j < parameters; ++j) {
      row[j] = state->jacobian(i, j) * state->problem->typicalScale[j];
    }
    std::fill(row + parameters, row + n, 0.0);
    row[slack] = -1.0;
  }
}

struct OptimiserDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};

}  // namespace

SqpResult minimiseSqp(const SmoothProblem& problem, const OptimiserSettings& settings,
                      const RunControl& control) {
  const Eigen::Index n = problem.start.size();
  if (n == 0 || problem.lower.size() != n || problem.upper.size() != n ||
      problem.typicalScale.size() != n || !(problem.typicalScale.array() > 0.0).all() ||
      !(problem.lower.array() <= problem.upper.array()).all() || !problem.evaluate) {
    throw std::invalid_argument(
        "SQP: start, bounds and scales must have one entry per parameter, scales > 0, lower <= "
        "upper");
  }
  SolveState state;
  state.problem = &problem;
  state.settings = &settings;
  state.control = &control;
  state.parameterCount = n;
  const auto m = static_cast<std::size_t>(problem.constraintCount);
  if (problem.constraintGroups.empty()) {
    state.groupOf.assign(m, 0);
    state.groupCount = m > 0 ? 1 : 0;
  } else {
    if (problem.constraintGroups.size() != m) {
      throw std::invalid_argument("SQP: one group per constraint needed");
    }
    state.groupOf = problem.constraintGroups;
    state.groupCount = problem.groupCount;
    for (std::size_t group : state.groupOf) {
      if (group >= state.groupCount)
        throw std::invalid_argument("SQP: constraint group out of range");
    }
  }
  const auto slackCount = static_cast<Eigen::Index>(state.groupCount);
  const std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptimiserDeleter> optimiser(
      nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n + slackCount)));
  state.optimiser = optimiser.get();

  Eigen::VectorXd lower(n + slackCount);
  Eigen::VectorXd upper(n + slackCount);
  lower.head(n) = problem.lower.cwiseQuotient(problem.typicalScale);
  upper.head(n) = problem.upper.cwiseQuotient(problem.typicalScale);
  lower.tail(slackCount).setZero();
  upper.tail(slackCount).setConstant(HUGE_VAL);
  Eigen::VectorXd x(n + slackCount);
  x.head(n) = problem.start.cwiseQuotient(problem.typicalScale)
                  .cwiseMax(lower.head(n))
                  .cwiseMin(upper.head(n));
  try {
    state.evaluateAt(x.data());
  } catch (const std::exception& error) {
    SqpResult failed;
    failed.x = x.head(n).cwiseProduct(problem.typicalScale);
    failed.status = SqpStatus::Failed;
    failed.message = std::string("evaluation at the start point failed: ") + error.what();
    return failed;
  }
  // Slacks start at the start point's violations: the extended problem starts feasible.
  const std::vector<double> startViolations = state.groupViolations();
  for (Eigen::Index g = 0; g < slackCount; ++g) {
    x[n + g] = startViolations[static_cast<std::size_t>(g)];
  }

  nlopt_set_lower_bounds(optimiser.get(), lower.data());
  nlopt_set_upper_bounds(optimiser.get(), upper.data());
  nlopt_set_min_objective(optimiser.get(), objectiveCallback, &state);
  if (m > 0) {
    const std::vector<double> tolerances(m, settings.feasibilityTolerance);
    nlopt_add_inequality_mconstraint(optimiser.get(), static_cast<unsigned>(m), constraintCallback,
                                     &state, tolerances.data());
  }
  nlopt_set_maxeval(optimiser.get(), settings.maxEvaluations);
  nlopt_set_xtol_abs1(optimiser.get(), settings.parameterTolerance);
  nlopt_set_ftol_rel(optimiser.get(), settings.relativeObjectiveTolerance);

  nlopt_result code = NLOPT_FORCED_STOP;
  if (!control.cancelRequested()) {
    double finalValue = 0.0;
    code = nlopt_optimize(optimiser.get(), x.data(), &finalValue);
  }

  SqpResult result;
  result.evaluations = state.evaluations;
  result.x = state.bestX;
  result.objective = state.bestObjective;
  result.maxViolation = state.bestViolation;
  const bool feasible = state.bestViolation <= settings.feasibilityTolerance;
  if (!state.error.empty()) {
    result.status = SqpStatus::Failed;
    result.message = "evaluation failed: " + state.error;
  } else if (code == NLOPT_FORCED_STOP) {
    result.status = SqpStatus::Cancelled;
    result.message = "cancelled after " + std::to_string(state.evaluations) + " evaluations";
  } else if (code == NLOPT_MAXEVAL_REACHED) {
    result.status = SqpStatus::MaxEvaluations;
    result.message = "stopped after " + std::to_string(settings.maxEvaluations) + " evaluations";
  } else if (code < 0 && code != NLOPT_ROUNDOFF_LIMITED) {
    result.status = SqpStatus::Failed;
    result.message = std::string("NLopt: ") + nlopt_result_to_string(code);
  } else if (!feasible) {
    result.status = SqpStatus::Infeasible;
    result.message = "converged with constraints violated by up to " +
                     std::to_string(state.bestViolation) + " band widths";
  } else if (code == NLOPT_ROUNDOFF_LIMITED) {
    result.status = SqpStatus::Stalled;
    result.message = "no further progress (round-off) after " + std::to_string(state.evaluations) +
                     " evaluations";
  } else {
    result.status = SqpStatus::Converged;
    result.message = "converged after " + std::to_string(state.evaluations) + " evaluations";
  }
  if (result.status == SqpStatus::MaxEvaluations && !feasible) {
    result.message +=
        "; constraints violated by up to " + std::to_string(state.bestViolation) + " band widths";
  }
  return result;
}

}  // namespace puttkin::estimation
