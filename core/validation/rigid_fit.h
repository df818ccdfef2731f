#pragma once
// Rigid fit (rotation and translation, no scale) of points known in a body frame to their
// measured positions in the world: the least-squares solution of Kabsch and Umeyama
// (S. Umeyama, "Least-squares estimation of transformation parameters between two point
// patterns", IEEE PAMI 13(4), 1991, without the scale). SI units (m).
//
// Used for the marker reference (marker_reference.h) and for any rigid marker cluster. Pure
// functions, safe on any thread.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <limits>

namespace puttkin::validation {

enum class RigidFitStatus {
  Ok,
  /// Fewer than 3 points with both a body position and a measurement: the pose is not
  /// determined.
  TooFewPoints,
  /// The usable body points lie on a line (or on one point): the rotation about that line is
  /// free.
  Collinear,
};

/// "ok", "too few points", "collinear" (for messages).
const char* toString(RigidFitStatus status);

struct RigidFitResult {
  RigidFitStatus status = RigidFitStatus::TooFewPoints;
  /// Body to world, x_world = bodyToWorld * x_body. Identity when the fit failed.
  Eigen::Isometry3d bodyToWorld = Eigen::Isometry3d::Identity();
  /// RMS over the used points of |bodyToWorld * body - measured| (m); NaN when the fit failed.
  double rms_m = std::numeric_limits<double>::quiet_NaN();
  /// Points with finite body and measured positions (also set when the fit failed).
  std::size_t pointsUsed = 0;

  bool ok() const { return status == RigidFitStatus::Ok; }
};

/// Fits the pose that maps `body_m` (3 x N, one point per column, body frame) onto
/// `measured_m` (3 x N, world frame, the same points in the same order). A point whose body or
/// measured position has a non-finite coordinate (an occluded marker is NaN) is left out.
/// Points count as collinear when the second principal spread of the used body points is
/// below 1e-5 of the first (or the first is below 1e-9 m): noise would then turn the rotation
/// about their line at random. Degenerate sets are a status, not an exception. Throws
/// std::invalid_argument when the two matrices have different column counts.
RigidFitResult fitRigid(const Eigen::Matrix3Xd& body_m, const Eigen::Matrix3Xd& measured_m);

}  // namespace puttkin::validation
