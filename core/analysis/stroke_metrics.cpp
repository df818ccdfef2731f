#include "core/analysis/stroke_metrics.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/common/rotation.h"
#include "core/common/units.h"

namespace puttkin::analysis {
namespace {

[[noreturn]] void refuse(const std::string& reason) {
  throw std::invalid_argument("stroke metrics: " + reason);
}

std::string seconds(double t_s) {
  std::ostringstream text;
  text.precision(3);
  text << std::fixed << t_s << " s";
  return text.str();
}

void checkShape(const Trajectory& trajectory, const char* name) {
  requireConsistentShape(trajectory, std::string("stroke metrics: the ") + name + " trajectory");
  const std::size_t n = trajectory.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(trajectory.time_s[k]) ||
        (k > 0 && !(trajectory.time_s[k] > trajectory.time_s[k - 1]))) {
      refuse(std::string("the ") + name +
             " trajectory's times are not finite and increasing at sample " + std::to_string(k));
    }
  }
}

// The head centre and the two sensors' orientations of every sample, with the head centre's
// velocity from the head sensor's velocity and the angular velocity of its orientation.
struct Kinematics {
  const std::vector<double>& time_s;
  std::vector<bool> usable;                 // valid and finite in both trajectories
  std::vector<Eigen::Matrix3d> head;        // head sensor to frame
  std::vector<Eigen::Matrix3d> shaft;       // shaft sensor to frame
  std::vector<Eigen::Vector3d> centre_m;    // head centre position
  std::vector<Eigen::Vector3d> centre_m_s;  // head centre velocity

  explicit Kinematics(const std::vector<double>& times) : time_s(times) {}
  std::size_t size() const { return time_s.size(); }

  void require(std::size_t k, const char* what) const {
    if (!usable[k]) {
      refuse("no valid, finite pose at sample " + std::to_string(k) + " (" + seconds(time_s[k]) +
             "), needed for " + what);
    }
  }
};

bool finiteRow(const Eigen::MatrixX3d& matrix, std::size_t k) {
  return matrix.row(static_cast<Eigen::Index>(k)).allFinite();
}

bool finiteQuaternion(const Eigen::Quaterniond& q) {
  return q.coeffs().allFinite() && q.norm() > 0.5;
}

// `contact` splits the samples: the angular velocity of a sample before it is taken from
// samples before it only, and of one at or after it from those at or after it, so that the
// ball contact's jump does not leak into the state just before it.
Kinematics kinematicsOf(const Trajectory& head, const Trajectory& shaft,
                        const StrokeGeometry& geometry, std::size_t contact) {
  const std::size_t n = head.size();
  Kinematics kinematics(head.time_s);
  kinematics.usable.assign(n, false);
  kinematics.head.assign(n, Eigen::Matrix3d::Identity());
  kinematics.shaft.assign(n, Eigen::Matrix3d::Identity());
  kinematics.centre_m.assign(n, Eigen::Vector3d::Zero());
  kinematics.centre_m_s.assign(n, Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < n; ++k) {
    kinematics.usable[k] = head.isValid(k) && shaft.isValid(k) &&
                           finiteQuaternion(head.orientation[k]) &&
                           finiteQuaternion(shaft.orientation[k]) &&
                           finiteRow(head.position_m, k) && finiteRow(head.velocity_m_s, k);
    if (!kinematics.usable[k]) continue;
    kinematics.head[k] = head.orientation[k].normalized().toRotationMatrix();
    kinematics.shaft[k] = shaft.orientation[k].normalized().toRotationMatrix();
    kinematics.centre_m[k] = head.position_m.row(static_cast<Eigen::Index>(k)).transpose() +
                             kinematics.head[k] * geometry.headCentre_head_m;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!kinematics.usable[k]) continue;
    const std::size_t low = k < contact ? 0 : contact;
    const std::size_t high = k < contact ? contact - 1 : n - 1;
    std::size_t before = k > low && kinematics.usable[k - 1] ? k - 1 : k;
    std::size_t after = k < high && kinematics.usable[k + 1] ? k + 1 : k;
    Eigen::Vector3d rate_rad_s = Eigen::Vector3d::Zero();
    if (after != before) {
      // R_after = exp(w dt) R_before for w in the trajectory's frame.
      rate_rad_s = rotationVector(kinematics.head[after] * kinematics.head[before].transpose()) /
                   (kinematics.time_s[after] - kinematics.time_s[before]);
    }
    kinematics.centre_m_s[k] = head.velocity_m_s.row(static_cast<Eigen::Index>(k)).transpose() +
                               rate_rad_s.cross(kinematics.head[k] * geometry.headCentre_head_m);
  }
  return kinematics;
}

// The last sample at or before t_s (0 when t_s precedes them all).
std::size_t sampleAtOrBefore(const std::vector<double>& time_s, double t_s) {
  const auto after = std::upper_bound(time_s.begin(), time_s.end(), t_s);
  return after == time_s.begin() ? 0 : static_cast<std::size_t>(after - time_s.begin()) - 1;
}

std::size_t nearestSample(const std::vector<double>& time_s, double t_s) {
  const std::size_t k = sampleAtOrBefore(time_s, t_s);
  if (k + 1 < time_s.size() && time_s[k + 1] - t_s < t_s - time_s[k]) return k + 1;
  return k;
}

// The head's pose and the head centre's position at t_s, interpolated between the samples
// around it (linear for the position, slerp for the orientations).
/// The head centre's velocity and the two sensors' orientations at the impact.
struct ImpactState {
  Eigen::Vector3d velocity_m_s;
  Eigen::Matrix3d head;
  Eigen::Matrix3d shaft;
};

// Through the last three samples up to `last`: the velocity as a parabola (a line would add
// twice the curvature of the speed's approach to its peak, about 1 % of the speed), the
// orientations along their last rotation.
ImpactState extrapolateToImpact(const Kinematics& kinematics, double impact_s, std::size_t last) {
  const std::size_t k1 = last, k2 = last - 1, k3 = last - 2;
  for (std::size_t k : {k1, k2, k3}) kinematics.require(k, "the impact");
  const std::vector<double>& time_s = kinematics.time_s;
  const double reach = (impact_s - time_s[k1]) / (time_s[k1] - time_s[k2]);  // in samples
  ImpactState state;
  state.velocity_m_s = 0.5 * (reach + 1.0) * (reach + 2.0) * kinematics.centre_m_s[k1] -
                       reach * (reach + 2.0) * kinematics.centre_m_s[k2] +
                       0.5 * reach * (reach + 1.0) * kinematics.centre_m_s[k3];
  state.head = rotationMatrixFromVector(
                   reach * rotationVector(kinematics.head[k1] * kinematics.head[k2].transpose())) *
               kinematics.head[k1];
  state.shaft = rotationMatrixFromVector(reach * rotationVector(kinematics.shaft[k1] *
                                                                kinematics.shaft[k2].transpose())) *
                kinematics.shaft[k1];
  return state;
}

// Least squares over the `count` samples up to `last`, in time from the impact: a cubic of the
// head centre's position (its slope at the impact is the velocity) and a quadratic of each
// orientation's rotation vector from its value at `last`.
ImpactState fitToImpact(const Kinematics& kinematics, double impact_s, std::size_t last,
                        std::size_t count) {
  const auto rows = static_cast<Eigen::Index>(count);
  Eigen::MatrixXd cubic(rows, 4);
  Eigen::MatrixXd centre(rows, 3);
  Eigen::MatrixXd headRotation(rows, 3);
  Eigen::MatrixXd shaftRotation(rows, 3);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const std::size_t k = last + 1 - count + static_cast<std::size_t>(i);
    kinematics.require(k, "the impact");
    const double tau_s = kinematics.time_s[k] - impact_s;
    cubic.row(i) << 1.0, tau_s, tau_s * tau_s, tau_s * tau_s * tau_s;
    centre.row(i) = kinematics.centre_m[k].transpose();
    headRotation.row(i) =
        rotationVector(kinematics.head[k] * kinematics.head[last].transpose()).transpose();
    shaftRotation.row(i) =
        rotationVector(kinematics.shaft[k] * kinematics.shaft[last].transpose()).transpose();
  }
  const auto qr = cubic.colPivHouseholderQr();
  const auto quadratic = cubic.leftCols(3).colPivHouseholderQr();
  ImpactState state;
  state.velocity_m_s = qr.solve(centre).row(1).transpose();
  state.head = rotationMatrixFromVector(quadratic.solve(headRotation).row(0).transpose()) *
               kinematics.head[last];
  state.shaft = rotationMatrixFromVector(quadratic.solve(shaftRotation).row(0).transpose()) *
                kinematics.shaft[last];
  return state;
}

struct State {
  Eigen::Matrix3d head = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d shaft = Eigen::Matrix3d::Identity();
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
};

State interpolate(const Kinematics& kinematics, double t_s, const char* what) {
  std::size_t k = sampleAtOrBefore(kinematics.time_s, t_s);
  if (k + 1 >= kinematics.size()) k = kinematics.size() - 2;
  kinematics.require(k, what);
  kinematics.require(k + 1, what);
  const double u = std::clamp(
      (t_s - kinematics.time_s[k]) / (kinematics.time_s[k + 1] - kinematics.time_s[k]), 0.0, 1.0);
  State state;
  state.centre_m = (1.0 - u) * kinematics.centre_m[k] + u * kinematics.centre_m[k + 1];
  state.head = Eigen::Quaterniond(kinematics.head[k])
                   .slerp(u, Eigen::Quaterniond(kinematics.head[k + 1]))
                   .toRotationMatrix();
  state.shaft = Eigen::Quaterniond(kinematics.shaft[k])
                    .slerp(u, Eigen::Quaterniond(kinematics.shaft[k + 1]))
                    .toRotationMatrix();
  return state;
}

// Time at which `speed` crosses `level` between samples a and b (linear interpolation).
double crossing(const Kinematics& kinematics, const std::vector<double>& speed, std::size_t a,
                std::size_t b, double level) {
  const double fraction = std::clamp((level - speed[a]) / (speed[b] - speed[a]), 0.0, 1.0);
  return kinematics.time_s[a] + fraction * (kinematics.time_s[b] - kinematics.time_s[a]);
}

// Mean head-centre velocity over a static window (the reference the head speed is measured
// from, so that an estimate's slow velocity drift does not read as motion).
Eigen::Vector3d restVelocity(const Kinematics& kinematics, const estimation::SampleRange& window,
                             const char* name) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (std::size_t k = 0; k < kinematics.size(); ++k) {
    const double t_s = kinematics.time_s[k];
    if (t_s >= window.begin_s && t_s < window.end_s && kinematics.usable[k]) {
      sum += kinematics.centre_m_s[k];
      ++count;
    }
  }
  if (count == 0) {
    refuse(std::string("no valid sample in the static window ") + name + " (" +
           seconds(window.begin_s) + " to " + seconds(window.end_s) + ")");
  }
  return sum / count;
}

std::vector<double> speedsFrom(const Kinematics& kinematics, const Eigen::Vector3d& rest_m_s) {
  std::vector<double> speed(kinematics.size(), StrokeMetrics::kNaN);
  for (std::size_t k = 0; k < kinematics.size(); ++k) {
    if (kinematics.usable[k]) speed[k] = (kinematics.centre_m_s[k] - rest_m_s).norm();
  }
  return speed;
}

// RMS of the speed over the usable samples of a static window: how far from zero a resting
// head's speed is (tremor, an estimate's noise). 0 when no sample is usable.
double restSpeedRms(const Kinematics& kinematics, const std::vector<double>& speed,
                    const estimation::SampleRange& window) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < kinematics.size(); ++k) {
    const double t_s = kinematics.time_s[k];
    if (t_s >= window.begin_s && t_s < window.end_s && kinematics.usable[k]) {
      sum += speed[k] * speed[k];
      ++count;
    }
  }
  return count == 0 ? 0.0 : std::sqrt(sum / count);
}

// Where the speed, rising from rest as the square of the time since its start (a smooth
// start: zero velocity and acceleration), would be zero, from the times t_rest and t_moving at
// which it crosses the two levels: sqrt(v) grows linearly.
double extrapolateToRest(double t_rest, double t_moving, const StrokeMetricsSettings& settings) {
  const double rootRest = std::sqrt(settings.restSpeed_m_s);
  const double rootMoving = std::sqrt(settings.movingSpeed_m_s);
  return t_rest - (t_moving - t_rest) * rootRest / (rootMoving - rootRest);
}

// How a rest edge is fitted: the signal (a speed or a displacement, zero at rest) is taken as
// (a + b t)^n near rest, n in [lowestPower, highestPower].
struct EdgeShape {
  double lowestPower, highestPower;
};

// The time at which values = (a + b t)^n is zero, a and b fitted to the samples `band` (least
// squares of values^(1/n) on t for each n of a 0.05 grid; the n whose curve has the smallest
// relative error wins). `step` +1: the values fall with time (a finish), -1: they rise. Empty
// when no n gives a line heading to zero that way.
std::optional<double> fitPowerLawEdge(const Kinematics& kinematics,
                                      const std::vector<double>& values,
                                      const std::vector<std::size_t>& band, int step,
                                      const EdgeShape& shape) {
  constexpr double kPowerStep = 0.05;
  const auto rows = static_cast<Eigen::Index>(band.size());
  Eigen::MatrixXd line(rows, 2);
  for (Eigen::Index i = 0; i < rows; ++i) {
    line.row(i) << 1.0, kinematics.time_s[band[static_cast<std::size_t>(i)]];
  }
  const auto qr = line.colPivHouseholderQr();
  std::optional<double> best_s;
  double bestError = std::numeric_limits<double>::infinity();
  const int powers =
      static_cast<int>(std::lround((shape.highestPower - shape.lowestPower) / kPowerStep));
  for (int p = 0; p <= powers; ++p) {
    const double power = shape.lowestPower + p * kPowerStep;
    Eigen::VectorXd root(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
      root(i) = std::pow(values[band[static_cast<std::size_t>(i)]], 1.0 / power);
    }
    const Eigen::Vector2d ab = qr.solve(root);
    if (!(ab(1) * step < 0.0)) continue;  // not heading to rest
    double error = 0.0;
    for (Eigen::Index i = 0; i < rows; ++i) {
      const double v = values[band[static_cast<std::size_t>(i)]];
      const double fitted = std::pow(std::max(0.0, ab(0) + ab(1) * line(i, 1)), power);
      error += (fitted - v) * (fitted - v) / (v * v);
    }
    if (error < bestError) {
      bestError = error;
      best_s = -ab(0) / ab(1);
    }
  }
  return best_s;
}

// Walks over one side of a stroke: from `peak` (the fastest sample) one sample at a time in
// direction `step` (-1: back to the takeaway, +1: forward to the finish), `bound` the last
// sample it may reach. Samples it does not reach may be unusable (a marker reference starts
// later than the IMUs, or has gaps).
struct SideWalk {
  const Kinematics& kinematics;
  std::size_t peak, bound;
  int step;
  const char* what;

  std::size_t next(std::size_t k) const { return step < 0 ? k - 1 : k + 1; }
  std::size_t back(std::size_t k) const { return step < 0 ? k + 1 : k - 1; }

  // The first sample from the peak whose `values` are below `level` (`unit` names it in
  // the refusal when there is none).
  std::size_t firstBelow(const std::vector<double>& values, double level,
                         const std::string& unit) const {
    std::size_t k = peak;
    while (k != bound && kinematics.usable[k] && values[k] >= level) k = next(k);
    kinematics.require(k, what);
    if (values[k] >= level) {
      refuse(std::string("the head does not rest below ") + std::to_string(level) + " " + unit +
             (step < 0 ? " before its takeaway (from " : " after the impact (up to ") +
             seconds(kinematics.time_s[bound]) + ")");
    }
    return k;
  }

  // Where `values` reach zero, fitted (fitPowerLawEdge) to the samples from `level` up to 4
  // times it (doubled, to at most `highest`, while fewer than `minSamples`); empty when too
  // few samples, or when the zero lies behind the band or farther beyond it than a power of 4
  // would reach.
  std::optional<double> fitEdge(const std::vector<double>& values, double level, double highest,
                                std::size_t minSamples, const EdgeShape& shape,
                                const std::string& unit) const {
    const std::size_t rest = firstBelow(values, level, unit);
    if (rest == peak) return std::nullopt;  // the level is above the motion itself
    std::vector<std::size_t> band;
    double top = 4.0 * level;
    for (std::size_t k = back(rest); k != peak; k = back(k)) {
      while (values[k] >= top && band.size() < minSamples && top < highest) top *= 2.0;
      if (values[k] >= top) break;
      band.push_back(k);
    }
    if (band.size() < minSamples) return std::nullopt;
    const double lastMoving_s = kinematics.time_s[band.front()];
    const double reach_s = 3.0 * std::abs(kinematics.time_s[band.back()] - lastMoving_s) +
                           std::abs(kinematics.time_s[rest] - lastMoving_s);
    const std::optional<double> edge_s = fitPowerLawEdge(kinematics, values, band, step, shape);
    if (edge_s && (*edge_s - lastMoving_s) * step > 0.0 &&
        std::abs(*edge_s - lastMoving_s) <= reach_s) {
      return edge_s;
    }
    return std::nullopt;
  }
};

// The head centre's distance from its mean position over `window`, and that distance's RMS
// over the window.
struct Displacement {
  std::vector<double> distance_m;
  double restRms_m = 0.0;
};

Displacement displacementFromRest(const Kinematics& kinematics,
                                  const estimation::SampleRange& window) {
  const auto inWindow = [&](std::size_t k) {
    return kinematics.usable[k] && kinematics.time_s[k] >= window.begin_s &&
           kinematics.time_s[k] < window.end_s;
  };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (std::size_t k = 0; k < kinematics.size(); ++k) {
    if (inWindow(k)) {
      sum += kinematics.centre_m[k];
      ++count;
    }
  }
  Displacement result;
  result.distance_m.assign(kinematics.size(), StrokeMetrics::kNaN);
  if (count == 0) return result;  // restVelocity() has refused such a window already
  const Eigen::Vector3d rest_m = sum / count;
  double squares = 0.0;
  for (std::size_t k = 0; k < kinematics.size(); ++k) {
    if (!kinematics.usable[k]) continue;
    result.distance_m[k] = (kinematics.centre_m[k] - rest_m).norm();
    if (inWindow(k)) squares += result.distance_m[k] * result.distance_m[k];
  }
  result.restRms_m = std::sqrt(squares / count);
  return result;
}

// Where the head leaves rest (takeaway) or comes to rest (finish) on the side `walk` covers;
// `window` is that side's static window, `speed` relative to its rest velocity. By how the
// rest's speed trembles (docs/STROKE_METRICS.md says why each):
// - quiet (restNoiseMargin times its RMS below restSpeed_m_s): the speed's own shape fitted
//   near rest, as a power of the time from 2 to 4;
// - noisier than the crossings allow (noisySpeedMargin times its RMS above restSpeed_m_s, a
//   marker reference's differentiated positions): the displacement from the rest position,
//   fitted as a cube of the time (a start with a jerk);
// - else the crossings of restSpeed_m_s and movingSpeed_m_s, extrapolated as a square.
double findRestEdge(const SideWalk& walk, const std::vector<double>& speed,
                    const estimation::SampleRange& window, const StrokeMetricsSettings& settings) {
  const Kinematics& kinematics = walk.kinematics;
  if (!kinematics.usable[walk.peak] || !(speed[walk.peak] >= settings.movingSpeed_m_s)) {
    refuse(std::string("the head never moves faster than ") +
           std::to_string(settings.movingSpeed_m_s) + " m/s " +
           (walk.step < 0 ? "between the static window before and the top" : "after the impact"));
  }
  const double restNoise_m_s = restSpeedRms(kinematics, speed, window);
  if (settings.noisySpeedMargin * restNoise_m_s > settings.restSpeed_m_s) {
    const Displacement displacement = displacementFromRest(kinematics, window);
    const double level = std::max(settings.noisyRestDisplacement_m,
                                  settings.noisyDisplacementMargin * displacement.restRms_m);
    if (const std::optional<double> edge_s =
            walk.fitEdge(displacement.distance_m, level, 64.0 * level, settings.stopFitSamples,
                         {3.0, 3.0}, "m from the rest position")) {
      return *edge_s;
    }
  }
  const double quietLevel =
      std::max(settings.quietRestSpeed_m_s, settings.restNoiseMargin * restNoise_m_s);
  if (quietLevel < settings.restSpeed_m_s) {
    if (const std::optional<double> edge_s =
            walk.fitEdge(speed, quietLevel, 4.0 * settings.movingSpeed_m_s, settings.stopFitSamples,
                         {2.0, 4.0}, "m/s")) {
      return *edge_s;
    }
  }
  const std::size_t k = walk.firstBelow(speed, settings.restSpeed_m_s, "m/s");
  const double rest_s = crossing(kinematics, speed, walk.back(k), k, settings.restSpeed_m_s);
  std::size_t m = k;
  while (speed[walk.back(m)] < settings.movingSpeed_m_s) m = walk.back(m);
  const double moving_s = crossing(kinematics, speed, walk.back(m), m, settings.movingSpeed_m_s);
  return extrapolateToRest(rest_s, moving_s, settings);
}

/// The fastest usable sample of [first, last]; `first` when none is usable.
std::size_t fastestSample(const Kinematics& kinematics, const std::vector<double>& speed,
                          std::size_t first, std::size_t last) {
  std::size_t peak = first;
  for (std::size_t k = first; k <= last; ++k) {
    if (kinematics.usable[k] && (!kinematics.usable[peak] || speed[k] > speed[peak])) peak = k;
  }
  return peak;
}

// The horizontal frame of the address: the target line and its toe side.
struct Ground {
  Eigen::Vector3d target;   // unit, horizontal
  Eigen::Vector3d toeSide;  // unit, horizontal, perpendicular to target, towards the toe
  double yaw(const Eigen::Vector3d& v) const { return std::atan2(v.dot(toeSide), v.dot(target)); }
};

double elevation(const Eigen::Vector3d& unit) {
  return std::asin(std::clamp(unit.z() / unit.norm(), -1.0, 1.0));
}

}  // namespace

StrokeGeometry strokeGeometry(const model::PutterModel& model) {
  model::requireValid(model);
  const std::optional<std::size_t> head = model.findSensor("head");
  const std::optional<std::size_t> shaft = model.findSensor("shaft");
  if (!head) refuse("the putter model has no sensor named 'head'");
  if (!shaft) refuse("the putter model has no sensor named 'shaft'");
  const model::PutterFrames frames = model::forwardKinematics(model, model::zeroPose(model));
  const Eigen::Isometry3d& headFrame = frames.links.back();
  const Eigen::Isometry3d& headSensor = frames.sensors[*head];
  const Eigen::Isometry3d& shaftSensor = frames.sensors[*shaft];
  const Eigen::Matrix3d headFromWorld = headSensor.linear().transpose();

  StrokeGeometry geometry;
  geometry.headSensor = *head;
  geometry.shaftSensor = *shaft;
  geometry.faceNormal_head = headFromWorld * headFrame.linear().col(0);
  geometry.heelToToe_head = headFromWorld * headFrame.linear().col(1);
  geometry.soleUp_head = headFromWorld * headFrame.linear().col(2);
  geometry.headCentre_head_m = headFromWorld * (headFrame.translation() - headSensor.translation());
  Eigen::Vector3d shaftAxis = frames.links[model.sensors[*shaft].link].linear().col(2);
  if (shaftAxis.dot(frames.links.front().translation() - headFrame.translation()) < 0.0) {
    shaftAxis = -shaftAxis;
  }
  geometry.shaftUp_shaft = shaftSensor.linear().transpose() * shaftAxis;
  return geometry;
}

namespace {

/// The fields of one way of finding the state at impact: `lookback` and `fitSamples`, and
/// the fit's 0 or >= 6.
template <typename Lookback, typename FitSamples>
void addImpactFit(settings::SchemaBuilder<StrokeMetricsSettings>& b, const std::string& lookbackKey,
                  Lookback lookback, const std::string& fitKey, FitSamples fitSamples,
                  const char* lookbackMeaning, const char* fitMeaning) {
  using settings::Range;
  b.add(lookbackKey, lookback, {"impact lookback", "", Range::atLeast(1.0), 1.0, lookbackMeaning});
  b.add(fitKey, fitSamples, {"impact fit samples", "", Range::nonNegative(), 1.0, fitMeaning});
  b.rule(fitKey, "0 or >= 6",
         [fitSamples](const StrokeMetricsSettings& s) -> std::optional<std::string> {
           const int samples = fitSamples(s);
           if (samples == 0 || samples >= 6) return std::nullopt;
           return "must be 0 or at least 6, found " + std::to_string(samples);
         });
}

settings::Schema<StrokeMetricsSettings> buildSettingsSchema() {
  using settings::Range;
  settings::SchemaBuilder<StrokeMetricsSettings> b;
  const Range positive = Range::positive();
  b.group("", "Stroke metrics",
          "`StrokeMetricsSettings` (`core/analysis/stroke_metrics.h`): how the takeaway, the "
          "finish and the state at impact are found (docs/STROKE_METRICS.md, \"Events\").");
  b.caption("rest and motion");
  b.add(PUTTKIN_SETTING(restSpeed_m_s),
        {"rest speed", "m/s", positive, 0.001, "The head rests below this speed."});
  b.add(PUTTKIN_SETTING(movingSpeed_m_s),
        {"moving speed", "m/s", Range::any(), 0.001, "The head clearly moves above this speed."});
  b.rule("movingSpeed_m_s", "> `restSpeed_m_s`",
         [](const StrokeMetricsSettings& s) -> std::optional<std::string> {
           if (s.movingSpeed_m_s > s.restSpeed_m_s) return std::nullopt;
           return "must exceed restSpeed_m_s (" + settings::numberText(s.restSpeed_m_s) +
                  "), found " + settings::numberText(s.movingSpeed_m_s);
         });
  b.caption("quiet rest");
  b.add(PUTTKIN_SETTING(restNoiseMargin),
        {"noise margin", "", positive, 1.0,
         "A rest is quiet when this times its RMS speed is below `restSpeed_m_s`: the events "
         "are then fitted to the stop's own shape."});
  b.add(PUTTKIN_SETTING(quietRestSpeed_m_s), {"quiet fit from", "m/s", positive, 0.0005,
                                              "The quiet fit starts at this speed at least."});
  b.add(PUTTKIN_SETTING(stopFitSamples),
        {"fit samples", "", Range::atLeast(3.0), 1.0,
         "Samples the quiet and the noisy fits need at least; fewer falls back to the "
         "crossings."});
  b.caption("noisy rest");
  b.add(PUTTKIN_SETTING(noisySpeedMargin),
        {"noisy margin", "", positive, 0.5,
         "A rest is too noisy for the speed's crossings when this times its RMS speed is above "
         "`restSpeed_m_s`: the events then come from the head's displacement."});
  b.add(PUTTKIN_SETTING(noisyDisplacementMargin),
        {"displacement margin", "", positive, 0.5,
         "The displacement fit starts at this times the displacement's rest RMS..."});
  b.add(PUTTKIN_SETTING(noisyRestDisplacement_m),
        {"displacement from", "m", positive, 0.0005, "...and at this displacement at least."});
  b.caption("impact");
  addImpactFit(b, PUTTKIN_SETTING(impactLookback_samples), PUTTKIN_SETTING(impactFitSamples),
               "The state at impact comes from the samples before sample impact - this + 1.",
               "0: the state at impact is extrapolated through the last three samples; N >= 6: "
               "fitted over the last N (a cubic of the position, a quadratic of the rotation).");
  b.caption("impact from the markers");
  addImpactFit(b, PUTTKIN_SETTING(referenceImpactLookback_samples),
               PUTTKIN_SETTING(referenceImpactFitSamples),
               "`impactLookback_samples` for the marker reference's metrics.",
               "`impactFitSamples` for the marker reference's metrics.");
  return b.take();
}

}  // namespace

const settings::Schema<StrokeMetricsSettings>& strokeMetricsSettingsSchema() {
  static const settings::Schema<StrokeMetricsSettings> schema = buildSettingsSchema();
  return schema;
}

StrokeMetrics computeStrokeMetrics(const model::PutterModel& model,
                                   const estimation::PhaseSegmentation& phases,
                                   const std::vector<Trajectory>& sensors,
                                   const StrokeMetricsSettings& settings) {
  if (const auto problem = settings::firstProblem(strokeMetricsSettingsSchema(), settings)) {
    refuse("settings: " + problem->text());
  }
  const auto lookback = static_cast<std::size_t>(settings.impactLookback_samples);
  const StrokeGeometry geometry = strokeGeometry(model);
  if (sensors.size() != model.sensors.size()) {
    refuse(std::to_string(sensors.size()) + " trajectories for a model of " +
           std::to_string(model.sensors.size()) + " sensors");
  }
  const Trajectory& head = sensors[geometry.headSensor];
  const Trajectory& shaft = sensors[geometry.shaftSensor];
  checkShape(head, "head");
  checkShape(shaft, "shaft");
  if (shaft.time_s != head.time_s) {
    refuse("the shaft and head trajectories do not share their sample times");
  }
  const std::vector<double>& time_s = head.time_s;
  if (time_s.size() < 8) refuse("the trajectories hold fewer than 8 samples");

  // The phases, in order and within the trajectories.
  const double first_s = time_s.front(), last_s = time_s.back();
  const double events[] = {phases.staticBefore.begin_s, phases.staticBefore.end_s,
                           phases.top.time_s,           phases.impact.time_s,
                           phases.staticAfter.begin_s,  phases.staticAfter.end_s};
  for (std::size_t i = 0; i < std::size(events); ++i) {
    if (!std::isfinite(events[i]) || (i > 0 && !(events[i] >= events[i - 1]))) {
      refuse("the phases are not finite and in order (static before, top, impact, static after)");
    }
  }
  if (!(phases.top.time_s > phases.staticBefore.end_s) ||
      !(phases.impact.time_s > phases.top.time_s)) {
    refuse("the top must follow the static window before and precede the impact");
  }
  if (phases.staticBefore.begin_s < first_s - 1e-9 || phases.staticAfter.begin_s > last_s) {
    refuse("the phases (" + seconds(phases.staticBefore.begin_s) + " to " +
           seconds(phases.staticAfter.begin_s) + ") are not within the trajectories (" +
           seconds(first_s) + " to " + seconds(last_s) + ")");
  }

  const std::size_t impact = nearestSample(time_s, phases.impact.time_s);
  const std::size_t needed =
      lookback + std::max<std::size_t>(2, static_cast<std::size_t>(settings.impactFitSamples));
  if (impact < needed) {
    refuse("the impact is within " + std::to_string(needed) +
           " samples of the trajectories' start");
  }
  const Kinematics kinematics = kinematicsOf(head, shaft, geometry, impact);

  const std::size_t beforeFirst = sampleAtOrBefore(time_s, phases.staticBefore.begin_s);
  const std::size_t top = sampleAtOrBefore(time_s, phases.top.time_s);
  const std::size_t afterLast =
      std::max(impact, sampleAtOrBefore(time_s, phases.staticAfter.end_s - 1e-9));

  StrokeMetrics metrics;
  const std::vector<double> speedBefore =
      speedsFrom(kinematics, restVelocity(kinematics, phases.staticBefore, "before the swing"));
  const std::vector<double> speedAfter =
      speedsFrom(kinematics, restVelocity(kinematics, phases.staticAfter, "after the swing"));
  const SideWalk before{kinematics, fastestSample(kinematics, speedBefore, beforeFirst, top),
                        beforeFirst, -1, "the takeaway"};
  metrics.takeaway_s = findRestEdge(before, speedBefore, phases.staticBefore, settings);
  metrics.top_s = phases.top.time_s;
  metrics.impact_s = phases.impact.time_s;
  const SideWalk after{kinematics, fastestSample(kinematics, speedAfter, impact, afterLast),
                       afterLast, +1, "the finish"};
  metrics.finish_s = findRestEdge(after, speedAfter, phases.staticAfter, settings);
  if (!(metrics.takeaway_s < metrics.top_s) || !(metrics.finish_s > metrics.impact_s) ||
      metrics.takeaway_s < first_s || metrics.finish_s > last_s) {
    refuse("the takeaway (" + seconds(metrics.takeaway_s) + ") and the finish (" +
           seconds(metrics.finish_s) + ") found from the head speed do not enclose the top (" +
           seconds(metrics.top_s) + ") and the impact (" + seconds(metrics.impact_s) +
           ") within the trajectories");
  }

  metrics.backswingTime_s = metrics.top_s - metrics.takeaway_s;
  metrics.downswingTime_s = metrics.impact_s - metrics.top_s;
  metrics.followThroughTime_s = metrics.finish_s - metrics.impact_s;
  metrics.tempoRatio = metrics.backswingTime_s / metrics.downswingTime_s;

  // Address: the state as the head leaves it.
  const State address = interpolate(kinematics, metrics.takeaway_s, "the address");
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d faceAtAddress = address.head * geometry.faceNormal_head;
  Ground ground;
  ground.target = Eigen::Vector3d(faceAtAddress.x(), faceAtAddress.y(), 0.0);
  if (ground.target.norm() < 0.5) {
    refuse("the face normal at address is within 60 deg of the vertical: is z up?");
  }
  ground.target.normalize();
  ground.toeSide = up.cross(ground.target);
  if (ground.toeSide.dot(address.head * geometry.heelToToe_head) < 0.0) {
    ground.toeSide = -ground.toeSide;
  }
  const auto shaftLean = [&](const Eigen::Matrix3d& shaftToFrame) {
    const Eigen::Vector3d axis = shaftToFrame * geometry.shaftUp_shaft;
    return std::atan2(axis.dot(ground.target), axis.dot(up));
  };

  // The top and the finish.
  const State atTop = interpolate(kinematics, metrics.top_s, "the top");
  const State atFinish = interpolate(kinematics, metrics.finish_s, "the finish");
  metrics.backswingLength_m = -(atTop.centre_m - address.centre_m).dot(ground.target);
  metrics.followThroughLength_m = (atFinish.centre_m - address.centre_m).dot(ground.target);
  double highest_m = std::max({0.0, atTop.centre_m.z() - address.centre_m.z(),
                               atFinish.centre_m.z() - address.centre_m.z()});
  for (std::size_t k = 0; k < time_s.size(); ++k) {
    // A gap in a marker reference hides its samples from the maximum, nothing more.
    if (time_s[k] < metrics.takeaway_s || time_s[k] > metrics.finish_s || !kinematics.usable[k])
      continue;
    highest_m = std::max(highest_m, kinematics.centre_m[k].z() - address.centre_m.z());
  }
  metrics.maxHeadHeight_m = highest_m;
  metrics.faceRotationTop_rad = ground.yaw(atTop.head * geometry.faceNormal_head);

  // Impact: from the samples before the contact's sample (the contact lies in that sample's
  // interval; the samples before it are wholly before the ball), or further back by the
  // lookback.
  const std::size_t k1 = impact - lookback;
  const ImpactState atImpact =
      settings.impactFitSamples == 0
          ? extrapolateToImpact(kinematics, metrics.impact_s, k1)
          : fitToImpact(kinematics, metrics.impact_s, k1,
                        static_cast<std::size_t>(settings.impactFitSamples));
  const Eigen::Vector3d& velocity_m_s = atImpact.velocity_m_s;
  const Eigen::Matrix3d& headAtImpact = atImpact.head;
  const Eigen::Matrix3d& shaftAtImpact = atImpact.shaft;
  const Eigen::Vector3d horizontal(velocity_m_s.x(), velocity_m_s.y(), 0.0);
  const Eigen::Vector3d faceAtImpact = headAtImpact * geometry.faceNormal_head;
  metrics.impactHeadSpeed_m_s = velocity_m_s.norm();
  metrics.pathAngle_rad = ground.yaw(velocity_m_s);
  metrics.riseAngle_rad = std::atan2(velocity_m_s.z(), horizontal.norm());
  metrics.faceAngleImpact_rad = ground.yaw(faceAtImpact);
  metrics.faceToPath_rad = metrics.faceAngleImpact_rad - metrics.pathAngle_rad;
  metrics.loftChange_rad = elevation(faceAtImpact) - elevation(faceAtAddress);
  metrics.lieChange_rad = elevation(headAtImpact * geometry.heelToToe_head) -
                          elevation(address.head * geometry.heelToToe_head);
  metrics.shaftLeanAddress_rad = shaftLean(address.shaft);
  metrics.shaftLeanChange_rad = shaftLean(shaftAtImpact) - metrics.shaftLeanAddress_rad;
  return metrics;
}

const std::vector<StrokeMetricField>& strokeMetricFields() {
  static const std::vector<StrokeMetricField> fields = {
      {"backswing_time_s", "Backswing time", "s", 1.0, 3, &StrokeMetrics::backswingTime_s},
      {"downswing_time_s", "Downswing time", "s", 1.0, 3, &StrokeMetrics::downswingTime_s},
      {"follow_through_time_s", "Follow-through time", "s", 1.0, 3,
       &StrokeMetrics::followThroughTime_s},
      {"tempo_ratio", "Tempo ratio", "", 1.0, 2, &StrokeMetrics::tempoRatio},
      {"backswing_length_mm", "Backswing length", "mm", 1000.0, 1,
       &StrokeMetrics::backswingLength_m},
      {"follow_through_length_mm", "Follow-through length", "mm", 1000.0, 1,
       &StrokeMetrics::followThroughLength_m},
      {"max_head_height_mm", "Maximum head height", "mm", 1000.0, 1,
       &StrokeMetrics::maxHeadHeight_m},
      {"head_speed_impact_m_s", "Head speed at impact", "m/s", 1.0, 3,
       &StrokeMetrics::impactHeadSpeed_m_s},
      {"path_impact_deg", "Path at impact", "deg", kRadToDeg, 2, &StrokeMetrics::pathAngle_rad},
      {"rise_angle_impact_deg", "Rise angle at impact", "deg", kRadToDeg, 2,
       &StrokeMetrics::riseAngle_rad},
      {"face_angle_impact_deg", "Face angle at impact", "deg", kRadToDeg, 2,
       &StrokeMetrics::faceAngleImpact_rad},
      {"face_to_path_impact_deg", "Face to path at impact", "deg", kRadToDeg, 2,
       &StrokeMetrics::faceToPath_rad},
      {"loft_change_impact_deg", "Loft change at impact", "deg", kRadToDeg, 2,
       &StrokeMetrics::loftChange_rad},
      {"lie_change_impact_deg", "Lie change at impact", "deg", kRadToDeg, 2,
       &StrokeMetrics::lieChange_rad},
      {"shaft_lean_address_deg", "Shaft lean at address", "deg", kRadToDeg, 2,
       &StrokeMetrics::shaftLeanAddress_rad},
      {"shaft_lean_change_impact_deg", "Shaft lean change at impact", "deg", kRadToDeg, 2,
       &StrokeMetrics::shaftLeanChange_rad},
      {"face_rotation_top_deg", "Face rotation at the top", "deg", kRadToDeg, 2,
       &StrokeMetrics::faceRotationTop_rad},
  };
  return fields;
}

MetricStatistics metricStatistics(const std::vector<double>& values) {
  MetricStatistics statistics;
  double sum = 0.0;
  for (double value : values) {
    if (!std::isfinite(value)) continue;
    if (statistics.count == 0) {
      statistics.min = statistics.max = value;
    } else {
      statistics.min = std::min(statistics.min, value);
      statistics.max = std::max(statistics.max, value);
    }
    sum += value;
    ++statistics.count;
  }
  if (statistics.count == 0) return statistics;
  statistics.mean = sum / static_cast<double>(statistics.count);
  if (statistics.count < 2) return statistics;
  double squares = 0.0;
  for (double value : values) {
    if (std::isfinite(value)) squares += (value - statistics.mean) * (value - statistics.mean);
  }
  statistics.standardDeviation = std::sqrt(squares / static_cast<double>(statistics.count - 1));
  return statistics;
}

std::vector<MetricStatistics> strokeMetricStatistics(const std::vector<StrokeMetrics>& trials) {
  std::vector<MetricStatistics> statistics;
  for (const StrokeMetricField& field : strokeMetricFields()) {
    std::vector<double> values;
    values.reserve(trials.size());
    for (const StrokeMetrics& trial : trials) values.push_back(field.si(trial));
    statistics.push_back(metricStatistics(values));
  }
  return statistics;
}

}  // namespace puttkin::analysis
