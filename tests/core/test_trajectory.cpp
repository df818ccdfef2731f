// The shape check of core/data/trajectory.h: one orientation, position, velocity (and
// validity flag, if any) per time, and a message that names the caller's trajectory.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/data/trajectory.h"

namespace puttkin {
namespace {

Trajectory threeSamples() {
  Trajectory trajectory;
  trajectory.time_s = {0.0, 0.01, 0.02};
  trajectory.orientation.assign(3, Eigen::Quaterniond::Identity());
  trajectory.position_m = Eigen::MatrixX3d::Zero(3, 3);
  trajectory.velocity_m_s = Eigen::MatrixX3d::Zero(3, 3);
  return trajectory;
}

void expectRefused(const Trajectory& trajectory) {
  try {
    requireConsistentShape(trajectory, "test: the estimate");
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind("test: the estimate has 3 times but ", 0), 0u)
        << error.what();
  }
}

TEST(TrajectoryShape, OneOfEachPerTimeIsAccepted) {
  Trajectory trajectory = threeSamples();
  EXPECT_NO_THROW(requireConsistentShape(trajectory, "test"));
  trajectory.valid = {true, false, true};
  EXPECT_NO_THROW(requireConsistentShape(trajectory, "test"));
  EXPECT_NO_THROW(requireConsistentShape(Trajectory{}, "test"));
}

TEST(TrajectoryShape, EveryMismatchIsRefused) {
  Trajectory orientations = threeSamples();
  orientations.orientation.pop_back();
  expectRefused(orientations);
  Trajectory positions = threeSamples();
  positions.position_m = Eigen::MatrixX3d::Zero(2, 3);
  expectRefused(positions);
  Trajectory velocities = threeSamples();
  velocities.velocity_m_s = Eigen::MatrixX3d::Zero(0, 3);
  expectRefused(velocities);
  Trajectory flags = threeSamples();
  flags.valid = {true, true};
  expectRefused(flags);
}

}  // namespace
}  // namespace puttkin
