#pragma once
// The pose of one sensor over time: what pipelines estimate and what the marker reference
// gives. The same shape as the trajectory CSV contract (time_s, qw..qz, x_m.., vx_m_s..).

#include <Eigen/Core>
#include <Eigen/Geometry>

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

}  // namespace puttkin
