#pragma once
// The pose of one sensor over time: what pipelines estimate and what the marker reference
// gives. The same shape as the trajectory CSV contract (time_s, qw..qz, x_m.., vx_m_s..).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <stdexcept>
#include <string>
#include <vector>

namespace puttkin {

/// Orientation is sensor-to-frame (Hamilton, w-x-y-z), position and velocity are of the
/// sensor's origin, all in one frame (the navigation frame of an estimate, or the lab frame
/// of the marker system). Every container has size() rows; `valid` may be empty (all valid)
/// or say which samples hold a pose (a marker reference has gaps).
struct Trajectory {
  std::vector<double> time_s;
  std::vector<Eigen::Quaterniond> orientation;
  Eigen::MatrixX3d position_m;
  Eigen::MatrixX3d velocity_m_s;
  std::vector<bool> valid;

  std::size_t size() const { return time_s.size(); }
  bool isValid(std::size_t sample) const { return valid.empty() || valid[sample]; }
};

/// The parts of a trajectory that requireConsistentShape() checks, besides its times and
/// validity flags (always checked); combine them with |.
enum TrajectoryParts : unsigned {
  kOrientationPart = 1u << 0,
  kPositionPart = 1u << 1,
  kVelocityPart = 1u << 2,
  kEveryPart = kOrientationPart | kPositionPart | kVelocityPart,
};

/// Throws std::invalid_argument unless `trajectory` holds one orientation, position row and
/// velocity row per time, of those named in `parts` (a caller that reads no velocity leaves it
/// out), and one validity flag per time, or none. `what` starts the message and names the
/// caller and the trajectory, e.g. "metrics: the estimate".
inline void requireConsistentShape(const Trajectory& trajectory, const std::string& what,
                                   unsigned parts = kEveryPart) {
  const std::size_t n = trajectory.size();
  const auto rows = static_cast<Eigen::Index>(n);
  const bool orientationFits = !(parts & kOrientationPart) || trajectory.orientation.size() == n;
  const bool positionFits = !(parts & kPositionPart) || trajectory.position_m.rows() == rows;
  const bool velocityFits = !(parts & kVelocityPart) || trajectory.velocity_m_s.rows() == rows;
  const bool validFits = trajectory.valid.empty() || trajectory.valid.size() == n;
  if (orientationFits && positionFits && velocityFits && validFits) return;
  std::string counts;
  if (parts & kOrientationPart) {
    counts += std::to_string(trajectory.orientation.size()) + " orientations, ";
  }
  if (parts & kPositionPart) {
    counts += std::to_string(trajectory.position_m.rows()) + " positions, ";
  }
  if (parts & kVelocityPart) {
    counts += std::to_string(trajectory.velocity_m_s.rows()) + " velocities, ";
  }
  if (!counts.empty()) counts.replace(counts.size() - 2, 2, " and ");
  throw std::invalid_argument(what + " has " + std::to_string(n) + " times but " + counts +
                              std::to_string(trajectory.valid.size()) +
                              " validity flags (one per time, or no flags)");
}

}  // namespace puttkin
