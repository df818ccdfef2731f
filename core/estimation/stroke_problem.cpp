#include "core/estimation/stroke_problem.h"

#include <ceres/jet.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/common/units.h"
#include "core/estimation/strapdown.h"

namespace puttkin::estimation {
namespace {

constexpr int kParametersPerSensor = 7;
using SensorJet = ceres::Jet<double, kParametersPerSensor>;
using PairJet = ceres::Jet<double, 2 * kParametersPerSensor>;

/// angle(e)^2 of a unit quaternion, smooth at e = identity (where |vec| has no derivative).
template <typename T>
T squaredAngle(const Eigen::Quaternion<T>& e) {
  using std::abs;
  using std::atan2;
  using std::sqrt;
  const T vectorSquared = e.vec().squaredNorm();
  const T scalar = abs(e.w());
  if (vectorSquared > T(1e-24)) {
    const T angle = 2.0 * atan2(sqrt(vectorSquared), scalar);
    return angle * angle;
  }
  return 4.0 * vectorSquared / (scalar * scalar);
}

/// Sensor parameters as Jets whose derivative slots are the 7 parameters of that sensor.
SensorParameters<SensorJet> seeded(const SensorParameters<double>& p) {
  SensorParameters<SensorJet> seededParameters;
  seededParameters.beta_rad_s = SensorJet(p.beta_rad_s, 0);
  for (int axis = 0; axis < 3; ++axis) {
    seededParameters.gyroBias_rad_s[axis] = SensorJet(p.gyroBias_rad_s[axis], 1 + axis);
    seededParameters.accBias_m_s2[axis] = SensorJet(p.accBias_m_s2[axis], 4 + axis);
  }
  return seededParameters;
}

/// A sensor Jet lifted into the pair's derivative space: slots [0, 7) (first sensor) or
/// [7, 14) (second).
PairJet lifted(const SensorJet& value, bool second) {
  PairJet pair(value.a);
  pair.v.setZero();
  pair.v.segment<kParametersPerSensor>(second ? kParametersPerSensor : 0) = value.v;
  return pair;
}

Eigen::Quaternion<PairJet> lifted(const Eigen::Quaternion<SensorJet>& q, bool second) {
  return Eigen::Quaternion<PairJet>(lifted(q.w(), second), lifted(q.x(), second),
                                    lifted(q.y(), second), lifted(q.z(), second));
}

template <typename T>
Eigen::Matrix<T, 1, 3> windowMean(const Eigen::Matrix<T, Eigen::Dynamic, 3>& rows,
                                  const SampleRange& window) {
  return rows.middleRows(static_cast<Eigen::Index>(window.begin),
                         static_cast<Eigen::Index>(window.size()))
             .colwise()
             .sum() /
         T(static_cast<double>(window.size()));
}

/// `range` cut into consecutive blocks of about `blockDuration_s` (the last one takes the
/// remainder); one block per sample when blockDuration_s is 0.
std::vector<SampleRange> blocks(const SampleRange& range, double blockDuration_s) {
  const double period_s =
      range.duration_s() / static_cast<double>(std::max<std::size_t>(range.size(), 1));
  const auto samplesPerBlock =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(blockDuration_s / period_s)));
  std::vector<SampleRange> result;
  for (std::size_t begin = range.begin; begin < range.end; begin += samplesPerBlock) {
    std::size_t end = begin + samplesPerBlock;
    if (end > range.end || range.end - end < samplesPerBlock / 2) end = range.end;
    const double begin_s = range.begin_s + period_s * static_cast<double>(begin - range.begin);
    result.push_back({begin, end, begin_s, begin_s + period_s * static_cast<double>(end - begin)});
    if (end == range.end) break;
  }
  return result;
}

double componentValue(const SensorParameters<double>& p, int component) {
  if (component == 0) return p.beta_rad_s;
  if (component <= 3) return p.gyroBias_rad_s[component - 1];
  return p.accBias_m_s2[component - 4];
}

double& componentValue(SensorParameters<double>& p, int component) {
  if (component == 0) return p.beta_rad_s;
  if (component <= 3) return p.gyroBias_rad_s[component - 1];
  return p.accBias_m_s2[component - 4];
}

}  // namespace

std::vector<SensorParameters<double>> fitAccelerometerBiasesToStaticWindows(
    const EstimationInput& input, const PipelineSettings& settings,
    std::vector<SensorParameters<double>> parameters) {
  constexpr int kGaussNewtonSteps = 3;
  const StaticPhaseConstraints& still = settings.staticPhases;
  const double accelerationWeight = 1.0 / still.meanAcceleration_m_s2.tolerance;
  const double velocityWeight = 1.0 / still.meanVelocity_m_s.tolerance;
  const double priorWeight = settings.objective.accBiasPriorSigma_m_s2 > 0.0
                                 ? 1.0 / settings.objective.accBiasPriorSigma_m_s2
                                 : 0.0;
  const SampleRange windows[2] = {input.phases.staticBefore, input.phases.staticAfter};
  for (std::size_t sensor = 0; sensor < parameters.size(); ++sensor) {
    for (int step = 0; step < kGaussNewtonSteps; ++step) {
      const SensorParameters<SensorJet> jetParameters = seeded(parameters[sensor]);
      const SensorPass<SensorJet> pass = runSensorPass<SensorJet>(
          input.imus[sensor], jetParameters, input.phases.staticBefore, settings.gyroIntegration);
      // Rows: 3 mean accelerations and 3 mean velocities per window, then the prior.
      Eigen::Matrix<double, 15, 3> jacobian;
      Eigen::Matrix<double, 15, 1> residual;
      int row = 0;
      for (const SampleRange& window : windows) {
        const Eigen::Matrix<SensorJet, 1, 3> acceleration =
            windowMean<SensorJet>(pass.navigation.acceleration_m_s2, window);
        const Eigen::Matrix<SensorJet, 1, 3> velocity =
            windowMean<SensorJet>(pass.navigation.velocity_m_s, window);
        for (int axis = 0; axis < 3; ++axis, ++row) {
          residual[row] = accelerationWeight * acceleration[axis].a;
          jacobian.row(row) = accelerationWeight * acceleration[axis].v.segment<3>(4).transpose();
          residual[row + 3] = velocityWeight * velocity[axis].a;
          jacobian.row(row + 3) = velocityWeight * velocity[axis].v.segment<3>(4).transpose();
        }
        row += 3;
      }
      for (int axis = 0; axis < 3; ++axis, ++row) {
        residual[row] = priorWeight * parameters[sensor].accBias_m_s2[axis];
        jacobian.row(row) = Eigen::RowVector3d::Unit(axis) * priorWeight;
      }
      const Eigen::Vector3d delta = jacobian.colPivHouseholderQr().solve(-residual);
      if (!delta.allFinite()) break;
      parameters[sensor].accBias_m_s2 = (parameters[sensor].accBias_m_s2 + delta)
                                            .cwiseMax(settings.bounds.accBias_m_s2.lower)
                                            .cwiseMin(settings.bounds.accBias_m_s2.upper);
    }
  }
  return parameters;
}

struct StrokeProblem::Workspace {
  std::vector<SensorPass<SensorJet>> passes;
  std::vector<SensorJet> values;
};

StrokeProblem::~StrokeProblem() = default;

StrokeProblem::StrokeProblem(const EstimationInput& input, const PipelineSettings& settings,
                             std::vector<SensorParameters<double>> start, FreeParameters free,
                             bool constrained)
    : workspace_(std::make_unique<Workspace>()),
      input_(input),
      settings_(settings),
      start_(std::move(start)) {
  const std::size_t sensorCount = input.imus.size();
  checkSensorCount(input.model, sensorCount);
  if (start_.size() != sensorCount) {
    throw std::invalid_argument("stroke problem: " + std::to_string(start_.size()) +
                                " start points for " + std::to_string(sensorCount) + " sensors");
  }
  for (std::size_t sensor = 0; sensor < sensorCount; ++sensor) {
    for (int component = 0; component < kParametersPerSensor; ++component) {
      const bool isFree =
          component == 0 ? free.beta : (component <= 3 ? free.gyroBias : free.accBias);
      if (isFree) slots_.push_back({sensor, component});
    }
    toFirstSensor_.push_back(
        sensor == 0 ? Eigen::Matrix3d::Identity()
                    : model::relativeSensorPose(input.model, input.model.sensors[0].name,
                                                input.model.sensors[sensor].name)
                          .rotation);
  }
  const SampleRange windows[2] = {input.phases.staticBefore, input.phases.staticAfter};
  for (int w = 0; w < 2; ++w) {
    for (std::size_t sensor = 0; sensor < sensorCount; ++sensor) {
      meanStaticForce_m_s2_[w].push_back(
          windowMean<double>(input.imus[sensor].acc_m_s2, windows[w]).transpose());
    }
  }
  for (std::size_t sensor = 0; sensor < sensorCount; ++sensor) {
    const Eigen::MatrixX3d& gyro = input.imus[sensor].gyro_rad_s;
    Eigen::Vector3d sum_rad_s = Eigen::Vector3d::Zero();
    for (const SampleRange& window : windows) {
      sum_rad_s += gyro.middleRows(static_cast<Eigen::Index>(window.begin),
                                   static_cast<Eigen::Index>(window.size()))
                       .colwise()
                       .sum()
                       .transpose();
    }
    staticGyroMean_rad_s_.push_back(sum_rad_s /
                                    static_cast<double>(windows[0].size() + windows[1].size()));
  }
  if (!constrained) return;

  const StaticPhaseConstraints& still = settings.staticPhases;
  const SwingPhaseConstraints& swing = settings.swing;
  const double blockDuration_s = settings.optimiser.constraintBlock_s;
  bool swingSensorFound = false;
  for (std::size_t sensor = 0; sensor < sensorCount; ++sensor) {
    const std::string& name = input.model.sensors[sensor].name;
    for (int w = 0; w < 2; ++w) {
      const SampleRange& window = windows[w];
      const std::string prefix = name + (w == 0 ? ".staticBefore." : ".staticAfter.");
      auto addGroup = [&](const std::string& suffix, double lower, double upper, bool squared) {
        groups_.push_back({prefix + suffix, lower, upper, squared});
        return groups_.size() - 1;
      };
      if (still.gravityNorm_m_s2.enabled) {
        const std::size_t group = addGroup("gravityNorm_m_s2", still.gravityNorm_m_s2.lower,
                                           still.gravityNorm_m_s2.upper, false);
        terms_.push_back({sensor, Quantity::GravityNorm, window, group, w, Side::Both});
      }
      if (still.meanAcceleration_m_s2.enabled) {
        const std::size_t group =
            addGroup("meanAcceleration_m_s2", 0.0, still.meanAcceleration_m_s2.tolerance, true);
        terms_.push_back({sensor, Quantity::MeanAccelerationSquared, window, group, w, Side::Both});
      }
      if (still.meanVelocity_m_s.enabled) {
        const std::size_t group =
            addGroup("meanVelocity_m_s", 0.0, still.meanVelocity_m_s.tolerance, true);
        terms_.push_back({sensor, Quantity::MeanVelocitySquared, window, group, w, Side::Both});
      }
      if (still.speed_m_s.enabled) {
        const std::size_t group =
            addGroup("speed_m_s", still.speed_m_s.lower, still.speed_m_s.upper, true);
        for (const SampleRange& block : blocks(window, blockDuration_s)) {
          terms_.push_back({sensor, Quantity::MaxSpeedSquared, block, group, w, Side::Upper});
          terms_.push_back({sensor, Quantity::MinSpeedSquared, block, group, w, Side::Lower});
        }
      }
    }
    if (swing.height_m.enabled && name == swing.sensor) {
      swingSensorFound = true;
      groups_.push_back(
          {name + ".swing.height_m", swing.height_m.lower, swing.height_m.upper, false});
      const std::size_t group = groups_.size() - 1;
      for (const SampleRange& block : blocks(input.phases.swing, blockDuration_s)) {
        terms_.push_back({sensor, Quantity::MaxHeight, block, group, -1, Side::Upper});
        terms_.push_back({sensor, Quantity::MinHeight, block, group, -1, Side::Lower});
      }
    }
  }
  if (swing.height_m.enabled && !swingSensorFound) {
    throw std::invalid_argument("swing height constraint: '" + swing.sensor +
                                "' is not a sensor of the model");
  }
}

std::size_t StrokeProblem::rowCount(const Term& term) const {
  const Group& group = groups_[term.group];
  // A norm's lower bound of 0 always holds: no row.
  const std::size_t lowerRows = group.squared && group.lower <= 0.0 ? 0 : 1;
  switch (term.side) {
    case Side::Upper: return 1;
    case Side::Lower: return lowerRows;
    case Side::Both: return 1 + lowerRows;
  }
  return 0;
}

std::vector<std::size_t> StrokeProblem::constraintGroups() const {
  std::vector<std::size_t> groups;
  for (const Term& term : terms_) groups.insert(groups.end(), rowCount(term), term.group);
  return groups;
}

std::size_t StrokeProblem::constraintCount() const {
  std::size_t count = 0;
  for (const Term& term : terms_) count += rowCount(term);
  return count;
}

Eigen::VectorXd StrokeProblem::startPoint() const {
  Eigen::VectorXd x(static_cast<Eigen::Index>(slots_.size()));
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    x[static_cast<Eigen::Index>(j)] = componentValue(start_[slots_[j].sensor], slots_[j].component);
  }
  return x;
}

Eigen::VectorXd StrokeProblem::lowerBounds() const {
  Eigen::VectorXd bound(static_cast<Eigen::Index>(slots_.size()));
  const ParameterBounds& b = settings_.bounds;
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    const int c = slots_[j].component;
    bound[static_cast<Eigen::Index>(j)] =
        c == 0 ? b.beta_rad_s.lower : (c <= 3 ? b.gyroBias_rad_s.lower : b.accBias_m_s2.lower);
  }
  return bound;
}

Eigen::VectorXd StrokeProblem::upperBounds() const {
  Eigen::VectorXd bound(static_cast<Eigen::Index>(slots_.size()));
  const ParameterBounds& b = settings_.bounds;
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    const int c = slots_[j].component;
    bound[static_cast<Eigen::Index>(j)] =
        c == 0 ? b.beta_rad_s.upper : (c <= 3 ? b.gyroBias_rad_s.upper : b.accBias_m_s2.upper);
  }
  return bound;
}

Eigen::VectorXd StrokeProblem::typicalScale() const {
  Eigen::VectorXd scale(static_cast<Eigen::Index>(slots_.size()));
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    const int c = slots_[j].component;
    scale[static_cast<Eigen::Index>(j)] = c == 0 ? 0.05 : (c <= 3 ? 0.005 : 0.02);
  }
  return scale;
}

std::vector<SensorParameters<double>> StrokeProblem::unpack(const Eigen::VectorXd& x) const {
  if (static_cast<std::size_t>(x.size()) != slots_.size()) {
    throw std::invalid_argument("stroke problem: parameter vector of the wrong size");
  }
  std::vector<SensorParameters<double>> parameters = start_;
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    componentValue(parameters[slots_[j].sensor], slots_[j].component) =
        x[static_cast<Eigen::Index>(j)];
  }
  return parameters;
}

template <typename T, typename SampleValue>
T StrokeProblem::extreme(const Term& term, const SampleValue& valueAt) {
  const bool largest = term.side == Side::Upper;
  T best = valueAt(term.window.begin);
  for (std::size_t k = term.window.begin + 1; k < term.window.end; ++k) {
    T value = valueAt(k);
    if (largest ? value > best : value < best) best = value;
  }
  return best;
}

template <typename T>
void StrokeProblem::quantities(std::size_t sensor, const SensorPass<T>& pass,
                               const SensorParameters<T>& parameters,
                               std::vector<T>& values) const {
  values.clear();
  const auto& navigation = pass.navigation;
  T addressHeight_m(0.0);
  bool addressHeightKnown = false;
  for (const Term& term : terms_) {
    if (term.sensor != sensor) continue;
    switch (term.quantity) {
      case Quantity::GravityNorm: {
        using std::sqrt;
        const Eigen::Matrix<T, 3, 1> corrected =
            meanStaticForce_m_s2_[term.staticWindow][sensor].cast<T>() - parameters.accBias_m_s2;
        values.push_back(sqrt(corrected.squaredNorm()));
        break;
      }
      case Quantity::MeanAccelerationSquared:
        values.push_back(windowMean<T>(navigation.acceleration_m_s2, term.window).squaredNorm());
        break;
      case Quantity::MeanVelocitySquared:
        values.push_back(windowMean<T>(navigation.velocity_m_s, term.window).squaredNorm());
        break;
      case Quantity::MaxSpeedSquared:
      case Quantity::MinSpeedSquared:
        values.push_back(extreme<T>(term, [&](std::size_t k) {
          return T(navigation.velocity_m_s.row(static_cast<Eigen::Index>(k)).squaredNorm());
        }));
        break;
      case Quantity::MaxHeight:
      case Quantity::MinHeight:
        if (!addressHeightKnown) {
          addressHeight_m = windowMean<T>(navigation.position_m, input_.phases.staticBefore)(2);
          addressHeightKnown = true;
        }
        values.push_back(extreme<T>(term,
                                    [&](std::size_t k) {
                                      return T(
                                          navigation.position_m(static_cast<Eigen::Index>(k), 2));
                                    }) -
                         addressHeight_m);
        break;
    }
  }
}

StrokeProblem::Evaluation StrokeProblem::evaluate(const Eigen::VectorXd& x) const {
  Evaluation evaluation;
  evaluate(x, evaluation);
  return evaluation;
}

void StrokeProblem::evaluate(const Eigen::VectorXd& x, Evaluation& evaluation) const {
  const std::vector<SensorParameters<double>> parameters = unpack(x);
  const std::size_t sensorCount = parameters.size();
  const auto n = static_cast<Eigen::Index>(slots_.size());

  // slot index of each sensor's component, -1 when fixed
  std::vector<std::array<int, kParametersPerSensor>> slotOf(sensorCount);
  for (auto& row : slotOf) row.fill(-1);
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    slotOf[slots_[j].sensor][static_cast<std::size_t>(slots_[j].component)] = static_cast<int>(j);
  }

  evaluation.gradient.setZero(n);
  evaluation.constraints.resize(static_cast<Eigen::Index>(constraintCount()));
  evaluation.jacobian.setZero(evaluation.constraints.size(), n);

  const PhaseSegmentation& phases = input_.phases;
  std::vector<SensorPass<SensorJet>>& passes = workspace_->passes;
  passes.resize(sensorCount);
  Eigen::Index row = 0;
  auto addConstraint = [&](std::size_t sensor, const SensorJet& value) {
    evaluation.constraints[row] = value.a;
    for (std::size_t c = 0; c < kParametersPerSensor; ++c) {
      if (slotOf[sensor][c] >= 0)
        evaluation.jacobian(row, slotOf[sensor][c]) = value.v[static_cast<Eigen::Index>(c)];
    }
    ++row;
  };
  for (std::size_t sensor = 0; sensor < sensorCount; ++sensor) {
    const SensorParameters<SensorJet> jetParameters = seeded(parameters[sensor]);
    runSensorPass<SensorJet>(input_.imus[sensor], jetParameters, phases.staticBefore,
                             settings_.gyroIntegration, passes[sensor]);
    std::vector<SensorJet>& values = workspace_->values;
    quantities(sensor, passes[sensor], jetParameters, values);
    std::size_t next = 0;
    for (const Term& term : terms_) {
      if (term.sensor != sensor) continue;
      const Group& group = groups_[term.group];
      const SensorJet& g = values[next++];
      const bool upper = term.side != Side::Lower;
      const bool lower = term.side != Side::Upper;
      if (group.squared) {
        // A smoothed norm, sqrt(|v|^2 + eps^2) with eps a tenth of the band: differentiable
        // at 0, and growing linearly (not quadratically) far outside the band, which keeps
        // SLSQP's linearisation honest from a distant start.
        using std::sqrt;
        const double epsilon = 0.1 * group.upper;
        const SensorJet norm = sqrt(g + epsilon * epsilon);
        if (upper) addConstraint(sensor, (norm - group.upper) / group.upper);
        if (lower && group.lower > 0.0) addConstraint(sensor, (group.lower - norm) / group.upper);
      } else {
        const double width = group.upper - group.lower;
        if (upper) addConstraint(sensor, (g - group.upper) / width);
        if (lower) addConstraint(sensor, (group.lower - g) / width);
      }
    }
  }

  // Relative-orientation objective, each later IMU against the first.
  const std::size_t tieSample = phases.staticBefore.end - 1;
  const std::size_t firstSample = phases.staticBefore.begin;
  const std::size_t sampleCount = passes[0].orientation.size() - firstSample;
  PairJet objective(0.0);
  for (std::size_t sensor = 1; sensor < sensorCount; ++sensor) {
    const Eigen::Quaternion<PairJet> toFirst(toFirstSensor_[sensor].cast<PairJet>());
    const Eigen::Quaternion<PairJet> heading =
        headHeadingCorrection<PairJet>(lifted(passes[0].orientation[tieSample], false),
                                       lifted(passes[sensor].orientation[tieSample], true),
                                       toFirstSensor_[sensor].cast<PairJet>());
    PairJet sum(0.0);
    for (std::size_t k = firstSample; k < passes[0].orientation.size(); ++k) {
      const Eigen::Quaternion<PairJet> expected = lifted(passes[0].orientation[k], false) * toFirst;
      const Eigen::Quaternion<PairJet> estimated =
          heading * lifted(passes[sensor].orientation[k], true);
      sum += squaredAngle<PairJet>(expected.conjugate() * estimated);
    }
    objective += sum / static_cast<double>(sampleCount);
    for (std::size_t c = 0; c < kParametersPerSensor; ++c) {
      const double scale = kRadToDeg * kRadToDeg / static_cast<double>(sampleCount);
      if (slotOf[0][c] >= 0)
        evaluation.gradient[slotOf[0][c]] += scale * sum.v[static_cast<Eigen::Index>(c)];
      if (slotOf[sensor][c] >= 0) {
        evaluation.gradient[slotOf[sensor][c]] +=
            scale * sum.v[static_cast<Eigen::Index>(kParametersPerSensor + c)];
      }
    }
  }
  evaluation.relativeOrientation_deg2 = kRadToDeg * kRadToDeg * objective.a;
  const ObjectiveSettings& weights = settings_.objective;
  const double orientationWeight =
      1.0 / (weights.relativeOrientationSigma_deg * weights.relativeOrientationSigma_deg);
  evaluation.value = orientationWeight * evaluation.relativeOrientation_deg2;
  evaluation.gradient *= orientationWeight;
  // The priors: independent quadratic terms of single parameters.
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    const Slot& slot = slots_[j];
    double sigma = 0.0;
    double centre = 0.0;
    if (slot.component >= 1 && slot.component <= 3) {
      sigma = weights.gyroBiasPriorSigma_rad_s;
      centre = staticGyroMean_rad_s_[slot.sensor][slot.component - 1];
    } else if (slot.component >= 4) {
      sigma = weights.accBiasPriorSigma_m_s2;
    }
    if (sigma <= 0.0) continue;
    const double deviation = (x[static_cast<Eigen::Index>(j)] - centre) / sigma;
    evaluation.value += deviation * deviation;
    evaluation.gradient[static_cast<Eigen::Index>(j)] += 2.0 * deviation / sigma;
  }
}

std::vector<ConstraintReport> StrokeProblem::report(const Eigen::VectorXd& x) const {
  const std::vector<SensorParameters<double>> parameters = unpack(x);
  std::vector<ConstraintReport> reports;
  for (const Group& group : groups_) {
    reports.push_back({group.name, group.lower, group.upper,
                       std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity(), 0.0});
  }
  for (std::size_t sensor = 0; sensor < parameters.size(); ++sensor) {
    const SensorPass<double> pass =
        runSensorPass<double>(input_.imus[sensor], parameters[sensor], input_.phases.staticBefore,
                              settings_.gyroIntegration);
    std::vector<double> values;
    quantities(sensor, pass, parameters[sensor], values);
    std::size_t next = 0;
    for (const Term& term : terms_) {
      if (term.sensor != sensor) continue;
      const double value = groups_[term.group].squared ? std::sqrt(values[next]) : values[next];
      ++next;
      ConstraintReport& r = reports[term.group];
      if (term.side != Side::Upper) r.minimum = std::min(r.minimum, value);
      if (term.side != Side::Lower) r.maximum = std::max(r.maximum, value);
    }
  }
  for (ConstraintReport& r : reports) {
    r.violation = std::max({0.0, r.maximum - r.upper, r.lower - r.minimum});
  }
  return reports;
}

}  // namespace puttkin::estimation
