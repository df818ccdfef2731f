#include "core/validation/resample.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/common/rotation.h"

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A target this close (s) to an end of the reference counts as inside it, so that equal clocks
// do not lose their first or last sample to rounding.
constexpr double kTimeTolerance_s = 1e-9;

/// Samples around one target time: a and b bracket it (a == b on a sample), before and after
/// are their outer neighbours when valid and close enough.
struct Support {
  std::size_t a = 0, b = 0;
  std::optional<std::size_t> before, after;
};

/// Slope at the middle of three samples (t0, v0), (t1, v1), (t2, v2): that of the parabola
/// through them, second-order accurate also for uneven spacing (across a gap); for even spacing
/// it is the central difference, Catmull-Rom's tangent.
Eigen::Vector3d middleSlope(double t0, const Eigen::Vector3d& v0, double t1,
                            const Eigen::Vector3d& v1, double t2, const Eigen::Vector3d& v2) {
  const double before = t1 - t0, after = t2 - t1;
  return ((v1 - v0) * (after / before) + (v2 - v1) * (before / after)) / (before + after);
}

/// Value at time t of the cubic Hermite through (t_a, atA) and (t_b, atB) with the slopes of
/// the parabolas through their neighbours (the chord where a neighbour is missing).
Eigen::Vector3d cubic(const std::vector<double>& time_s, const Support& support, double t_s,
                      const std::optional<Eigen::Vector3d>& atBefore, const Eigen::Vector3d& atA,
                      const Eigen::Vector3d& atB, const std::optional<Eigen::Vector3d>& atAfter) {
  if (support.a == support.b) return atA;
  const double tA = time_s[support.a], tB = time_s[support.b], h = tB - tA;
  const Eigen::Vector3d chord = (atB - atA) / h;
  const Eigen::Vector3d slopeA =
      atBefore ? middleSlope(time_s[*support.before], *atBefore, tA, atA, tB, atB) : chord;
  const Eigen::Vector3d slopeB =
      atAfter ? middleSlope(tA, atA, tB, atB, time_s[*support.after], *atAfter) : chord;
  const double u = (t_s - tA) / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * atA + (u3 - 2 * u2 + u) * h * slopeA + (-2 * u3 + 3 * u2) * atB +
         (u3 - u2) * h * slopeB;
}

void validate(const Trajectory& reference, const ResampleOptions& options) {
  requireConsistentShape(reference, "resample: the reference");
  for (std::size_t j = 1; j < reference.size(); ++j) {
    if (!(reference.time_s[j] > reference.time_s[j - 1])) {
      throw std::invalid_argument("resample: reference times do not increase at sample " +
                                  std::to_string(j));
    }
  }
  settings::requireValid(resampleOptionsSchema(), options, "resample");
}

}  // namespace

Trajectory resampleOntoImuClock(const Trajectory& reference, const std::vector<double>& imuTime_s,
                                double offset_s, const ResampleOptions& options) {
  validate(reference, options);
  const std::vector<double>& time_s = reference.time_s;
  const std::size_t n = reference.size();
  // Nearest valid sample at or before / at or after each sample.
  std::vector<std::optional<std::size_t>> validAtOrBefore(n), validAtOrAfter(n);
  for (std::size_t j = 0; j < n; ++j) {
    if (reference.isValid(j)) {
      validAtOrBefore[j] = j;
    } else if (j > 0) {
      validAtOrBefore[j] = validAtOrBefore[j - 1];
    }
  }
  for (std::size_t j = n; j-- > 0;) {
    if (reference.isValid(j)) {
      validAtOrAfter[j] = j;
    } else if (j + 1 < n) {
      validAtOrAfter[j] = validAtOrAfter[j + 1];
    }
  }
  const auto closeEnough = [&time_s, &options](std::size_t first, std::size_t second) {
    return time_s[second] - time_s[first] <= options.maxGap_s;
  };

  Trajectory resampled;
  resampled.time_s = imuTime_s;
  const std::size_t targets = imuTime_s.size();
  resampled.orientation.assign(targets, Eigen::Quaterniond(kNaN, kNaN, kNaN, kNaN));
  resampled.position_m.setConstant(static_cast<Eigen::Index>(targets), 3, kNaN);
  resampled.velocity_m_s.setConstant(static_cast<Eigen::Index>(targets), 3, kNaN);
  resampled.valid.assign(targets, false);
  if (n == 0) return resampled;

  for (std::size_t k = 0; k < targets; ++k) {
    double t_s = imuTime_s[k] - offset_s;
    if (t_s < time_s.front() - kTimeTolerance_s || t_s > time_s.back() + kTimeTolerance_s) continue;
    t_s = std::clamp(t_s, time_s.front(), time_s.back());
    // The last sample at or before t_s, and the first at or after it.
    const auto upper = std::upper_bound(time_s.begin(), time_s.end(), t_s);
    const auto atOrBefore = static_cast<std::size_t>(upper - time_s.begin()) - 1;
    const std::size_t atOrAfter = time_s[atOrBefore] == t_s ? atOrBefore : atOrBefore + 1;
    if (!validAtOrBefore[atOrBefore] || !validAtOrAfter[atOrAfter]) continue;
    Support support;
    support.a = *validAtOrBefore[atOrBefore];
    support.b = *validAtOrAfter[atOrAfter];
    if (!closeEnough(support.a, support.b)) continue;
    if (support.a > 0 && validAtOrBefore[support.a - 1] &&
        closeEnough(*validAtOrBefore[support.a - 1], support.a)) {
      support.before = validAtOrBefore[support.a - 1];
    }
    if (support.b + 1 < n && validAtOrAfter[support.b + 1] &&
        closeEnough(support.b, *validAtOrAfter[support.b + 1])) {
      support.after = validAtOrAfter[support.b + 1];
    }
    const auto at = [&support, t_s, &time_s](const auto& valueOf) {
      const auto optionalValue = [&valueOf](const std::optional<std::size_t>& j) {
        return j ? std::optional<Eigen::Vector3d>(valueOf(*j)) : std::nullopt;
      };
      return cubic(time_s, support, t_s, optionalValue(support.before), valueOf(support.a),
                   valueOf(support.b), optionalValue(support.after));
    };

    const auto row = static_cast<Eigen::Index>(k);
    resampled.position_m.row(row) =
        at([&reference](std::size_t j) -> Eigen::Vector3d {
          return reference.position_m.row(static_cast<Eigen::Index>(j)).transpose();
        }).transpose();
    const Eigen::Quaterniond& startOrientation = reference.orientation[support.a];
    resampled.orientation[k] =
        (startOrientation * quaternionFromRotationVectorViaAngleAxis(at([&](std::size_t j) {
           return rotationVector(startOrientation.conjugate() * reference.orientation[j]);
         })))
            .normalized();
    resampled.valid[k] = true;
    // The reference's velocity may be missing (NaN) where its pose is not: then it needs its
    // own support.
    const auto velocityOf = [&reference](std::size_t j) -> Eigen::Vector3d {
      return reference.velocity_m_s.row(static_cast<Eigen::Index>(j)).transpose();
    };
    if (!velocityOf(support.a).allFinite() || !velocityOf(support.b).allFinite()) continue;
    if (support.before && !velocityOf(*support.before).allFinite()) support.before.reset();
    if (support.after && !velocityOf(*support.after).allFinite()) support.after.reset();
    resampled.velocity_m_s.row(row) = at(velocityOf).transpose();
  }
  return resampled;
}

}  // namespace puttkin::validation
