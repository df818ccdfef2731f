#pragma once
// Posing the rigid putter from one sensor's trajectory, and the geometry the 3D view draws:
// the putter is shown at zero joint angles (rigid), placed so that one sensor sits where its
// trajectory says. SI units (m, s, rad); quaternions sensor-to-frame; z up. Pure functions,
// safe on any thread.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

#include "core/data/trajectory.h"
#include "core/model/putter_model.h"

namespace puttkin::model {

/// The world pose of the model's base (link 0, x_world = base * x_0) that puts sensor `sensor`
/// at `sensorToWorld` with every joint angle zero. Throws std::out_of_range for a sensor index
/// past model.sensors and std::invalid_argument for a model that forwardKinematics() rejects.
Eigen::Isometry3d basePoseFromSensor(const PutterModel& model, std::size_t sensor,
                                     const Eigen::Isometry3d& sensorToWorld);

/// The sensor's pose (sensor to the trajectory's frame) at `time_s`: orientation slerped and
/// position linearly interpolated between the valid samples around it, so invalid samples (and
/// samples holding a non-finite number) are skipped and a gap is bridged by its valid ends.
/// Before the first valid sample it is that sample's pose, after the last valid one that
/// one's (clamped). Times are expected in increasing order. Throws std::invalid_argument for
/// an empty trajectory, one without a valid sample, containers of different sizes or a
/// non-finite time_s.
Eigen::Isometry3d sensorPoseAt(const Trajectory& trajectory, double time_s);

/// The main horizontal direction of a path (a unit x-y vector): the principal axis of the
/// positions' x and y (the eigenvector of the largest eigenvalue of their 2x2 covariance),
/// signed so that the last position lies ahead of the first (a putting stroke ends past its
/// address, towards the target). Rows holding a non-finite number are ignored. Throws
/// std::invalid_argument when fewer than two such rows remain or they do not spread in x-y
/// (all within 1 um of one another).
Eigen::Vector2d mainHorizontalDirection(const Eigen::MatrixX3d& positions_m);

/// The centre of the head (the last link's origin) in the trajectory's frame at every valid
/// sample of `trajectory`, a trajectory of sensor `sensor` (rows in sample order, invalid
/// samples left out; the putter rigid at zero joint angles). Throws as basePoseFromSensor() and
/// std::invalid_argument for containers of different sizes.
Eigen::MatrixX3d headCentrePath(const PutterModel& model, std::size_t sensor,
                                const Trajectory& trajectory);

/// The base pose, with zero joint angles, of the putter standing at address on the mat: the
/// last link's axes (the head: x out of the face, y heel to toe, z up) along the world's, so
/// the face looks along +x, the head centre above the world origin and the lowest link origin
/// or marker centre (the sole) at z = 0. Throws as forwardKinematics().
Eigen::Isometry3d standingBasePose(const PutterModel& model);

/// What the 3D view draws of a putter, in base (link 0) coordinates at zero joint angles.
struct PutterShape {
  /// A straight piece between two consecutive link origins of non-zero length.
  struct Segment {
    Eigen::Vector3d from_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d to_m = Eigen::Vector3d::Zero();
    bool isGrip = false;  ///< the chain's first piece (the grip, from the top)
  };
  /// Grip, shaft and hosel: every piece except those inside the head.
  std::vector<Segment> segments;
  /// The head as a box: its centre and axes (those of the last link, whose origin is the head
  /// centre) in base coordinates, and its size along those axes.
  Eigen::Isometry3d headBoxToBase = Eigen::Isometry3d::Identity();
  Eigen::Vector3d headBoxSize_m = Eigen::Vector3d::Zero();
};

/// The shape of `model`. The head is made of the links after the chain's longest piece (the
/// shaft), except those at the shaft's lower end (the hosel top); its box is centred on the
/// last link's origin and just holds those links' origins (at least 10 mm along each axis).
/// A model whose last link ends the longest piece gets a 10 mm head. Throws as
/// forwardKinematics().
PutterShape putterShape(const PutterModel& model);

}  // namespace puttkin::model
