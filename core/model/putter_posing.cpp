#include "core/model/putter_posing.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace puttkin::model {
namespace {

// Link origins closer than this (m) count as one point: the joint rows of a DH chain stack
// several frames on one origin, and their pieces have no length to draw.
constexpr double kSamePoint_m = 1e-6;
// Half the smallest head box edge (m), so that a degenerate head is still visible.
constexpr double kMinHeadHalfSize_m = 0.005;

/// A sample holds a pose: marked valid and finite (a marker reference fills gaps with NaN).
bool holdsPose(const Trajectory& trajectory, std::size_t sample) {
  const auto row = static_cast<Eigen::Index>(sample);
  return trajectory.isValid(sample) && trajectory.position_m.row(row).allFinite() &&
         trajectory.orientation[sample].coeffs().allFinite();
}

Eigen::Isometry3d poseOfSample(const Trajectory& trajectory, std::size_t sample) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = trajectory.orientation[sample].normalized().toRotationMatrix();
  pose.translation() = trajectory.position_m.row(static_cast<Eigen::Index>(sample)).transpose();
  return pose;
}

/// Sensor to base (link 0) with every joint angle zero.
Eigen::Isometry3d sensorInBase(const PutterModel& model, std::size_t sensor) {
  const PutterFrames frames = forwardKinematics(model, zeroPose(model));
  return frames.sensors.at(sensor);
}

}  // namespace

Eigen::Isometry3d basePoseFromSensor(const PutterModel& model, std::size_t sensor,
                                     const Eigen::Isometry3d& sensorToWorld) {
  // sensorToWorld = base * sensorToBase, so base = sensorToWorld * sensorToBase^-1.
  return sensorToWorld * sensorInBase(model, sensor).inverse(Eigen::Isometry);
}

Eigen::Isometry3d sensorPoseAt(const Trajectory& trajectory, double time_s) {
  if (trajectory.size() == 0) throw std::invalid_argument("sensorPoseAt: empty trajectory");
  requireConsistentShape(trajectory, "sensorPoseAt: the trajectory",
                         kOrientationPart | kPositionPart);
  if (!std::isfinite(time_s)) throw std::invalid_argument("sensorPoseAt: time is not finite");

  // The valid samples around time_s: `before` at or before it, `after` after it.
  const auto firstLater =
      std::upper_bound(trajectory.time_s.begin(), trajectory.time_s.end(), time_s);
  const auto split = static_cast<std::size_t>(firstLater - trajectory.time_s.begin());
  std::optional<std::size_t> before, after;
  for (std::size_t i = split; i-- > 0;) {
    if (holdsPose(trajectory, i)) {
      before = i;
      break;
    }
  }
  for (std::size_t i = split; i < trajectory.size(); ++i) {
    if (holdsPose(trajectory, i)) {
      after = i;
      break;
    }
  }
  if (!before && !after) throw std::invalid_argument("sensorPoseAt: no valid sample");
  if (!before) return poseOfSample(trajectory, *after);
  if (!after) return poseOfSample(trajectory, *before);

  const double beginTime_s = trajectory.time_s[*before];
  const double endTime_s = trajectory.time_s[*after];
  if (!(endTime_s > beginTime_s)) return poseOfSample(trajectory, *before);
  const double fraction = std::clamp((time_s - beginTime_s) / (endTime_s - beginTime_s), 0.0, 1.0);

  const Eigen::Quaterniond beginOrientation = trajectory.orientation[*before].normalized();
  const Eigen::Quaterniond endOrientation = trajectory.orientation[*after].normalized();
  const Eigen::Vector3d beginPosition_m =
      trajectory.position_m.row(static_cast<Eigen::Index>(*before)).transpose();
  const Eigen::Vector3d endPosition_m =
      trajectory.position_m.row(static_cast<Eigen::Index>(*after)).transpose();

  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Eigen's slerp takes the shorter arc, so q and -q at neighbouring samples do no harm.
  pose.linear() = beginOrientation.slerp(fraction, endOrientation).toRotationMatrix();
  pose.translation() = beginPosition_m + fraction * (endPosition_m - beginPosition_m);
  return pose;
}

Eigen::Vector2d mainHorizontalDirection(const Eigen::MatrixX3d& positions_m) {
  std::vector<Eigen::Vector2d> points_m;
  points_m.reserve(static_cast<std::size_t>(positions_m.rows()));
  for (Eigen::Index row = 0; row < positions_m.rows(); ++row) {
    if (positions_m.row(row).allFinite()) {
      points_m.emplace_back(positions_m(row, 0), positions_m(row, 1));
    }
  }
  if (points_m.size() < 2) {
    throw std::invalid_argument("mainHorizontalDirection: fewer than two finite positions");
  }

  Eigen::Vector2d lowest_m = points_m.front(), highest_m = points_m.front();
  Eigen::Vector2d mean_m = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& point_m : points_m) {
    lowest_m = lowest_m.cwiseMin(point_m);
    highest_m = highest_m.cwiseMax(point_m);
    mean_m += point_m;
  }
  if ((highest_m - lowest_m).norm() < 1e-6) {
    throw std::invalid_argument("mainHorizontalDirection: the positions do not spread in x-y");
  }
  mean_m /= static_cast<double>(points_m.size());

  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& point_m : points_m) {
    const Eigen::Vector2d offset_m = point_m - mean_m;
    covariance += offset_m * offset_m.transpose();
  }
  // Eigenvalues come in increasing order: the last column is the principal axis.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  Eigen::Vector2d direction = solver.eigenvectors().col(1).normalized();

  const Eigen::Vector2d travel_m = points_m.back() - points_m.front();
  const double ahead_m = direction.dot(travel_m);
  if (std::abs(ahead_m) > 1e-12) {
    if (ahead_m < 0) direction = -direction;
  } else {
    // A path that ends where it began has no sign of its own: make the answer repeatable.
    const Eigen::Index larger = std::abs(direction.x()) >= std::abs(direction.y()) ? 0 : 1;
    if (direction(larger) < 0) direction = -direction;
  }
  return direction;
}

Eigen::MatrixX3d headCentrePath(const PutterModel& model, std::size_t sensor,
                                const Trajectory& trajectory) {
  requireConsistentShape(trajectory, "headCentrePath: the trajectory",
                         kOrientationPart | kPositionPart);
  const PutterFrames frames = forwardKinematics(model, zeroPose(model));
  const Eigen::Isometry3d baseToSensor = frames.sensors.at(sensor).inverse(Eigen::Isometry);
  const Eigen::Vector3d headCentreInBase_m = frames.links.back().translation();

  std::vector<std::size_t> samples;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    if (holdsPose(trajectory, i)) samples.push_back(i);
  }
  Eigen::MatrixX3d path_m(static_cast<Eigen::Index>(samples.size()), 3);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Eigen::Isometry3d base = poseOfSample(trajectory, samples[k]) * baseToSensor;
    path_m.row(static_cast<Eigen::Index>(k)) = (base * headCentreInBase_m).transpose();
  }
  return path_m;
}

Eigen::Isometry3d standingBasePose(const PutterModel& model) {
  const PutterFrames frames = forwardKinematics(model, zeroPose(model));
  const Eigen::Isometry3d& headToBase = frames.links.back();

  // Turn the base so that the head's axes are the world's, then slide it so that the head
  // centre is at the origin.
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = headToBase.linear().transpose();
  base.translation() = -(base.linear() * headToBase.translation());

  double lowest_m = std::numeric_limits<double>::infinity();
  for (const Eigen::Isometry3d& link : frames.links) {
    lowest_m = std::min(lowest_m, (base * link.translation()).z());
  }
  for (const Eigen::Vector3d& marker_m : frames.markers_m) {
    lowest_m = std::min(lowest_m, (base * marker_m).z());
  }
  base.translation().z() -= lowest_m;
  return base;
}

PutterShape putterShape(const PutterModel& model) {
  const PutterFrames frames = forwardKinematics(model, zeroPose(model));
  const std::size_t lastLink = frames.links.size() - 1;
  auto origin = [&](std::size_t link) -> Eigen::Vector3d {
    return frames.links[link].translation();
  };

  // Pieces of the chain are named by their first link: piece i runs from link i to i + 1.
  std::vector<std::size_t> pieces;
  for (std::size_t i = 0; i < lastLink; ++i) {
    if ((origin(i + 1) - origin(i)).norm() > kSamePoint_m) pieces.push_back(i);
  }
  std::optional<std::size_t> longest;
  for (std::size_t piece : pieces) {
    if (!longest || (origin(piece + 1) - origin(piece)).norm() >
                        (origin(*longest + 1) - origin(*longest)).norm()) {
      longest = piece;
    }
  }

  // The head's links: after the shaft's lower end and not on it, and always the last link.
  std::vector<bool> inHead(frames.links.size(), false);
  inHead[lastLink] = true;
  if (longest) {
    const std::size_t shaftEnd = *longest + 1;
    for (std::size_t link = shaftEnd + 1; link <= lastLink; ++link) {
      if ((origin(link) - origin(shaftEnd)).norm() > kSamePoint_m) inHead[link] = true;
    }
  }

  PutterShape shape;
  for (std::size_t piece : pieces) {
    if (inHead[piece] && inHead[piece + 1]) continue;
    PutterShape::Segment segment;
    segment.from_m = origin(piece);
    segment.to_m = origin(piece + 1);
    segment.isGrip = piece == pieces.front();
    shape.segments.push_back(segment);
  }

  shape.headBoxToBase = frames.links[lastLink];
  const Eigen::Isometry3d baseToHead = shape.headBoxToBase.inverse(Eigen::Isometry);
  Eigen::Vector3d halfSize_m = Eigen::Vector3d::Constant(kMinHeadHalfSize_m);
  for (std::size_t link = 0; link <= lastLink; ++link) {
    if (inHead[link]) halfSize_m = halfSize_m.cwiseMax((baseToHead * origin(link)).cwiseAbs());
  }
  shape.headBoxSize_m = 2.0 * halfSize_m;
  return shape;
}

}  // namespace puttkin::model
