#pragma once
// The exponential and logarithm maps of SO(3): rotation vectors (unit axis times angle, rad)
// and the rotations they stand for, as unit quaternions and as rotation matrices.
//
// The quaternion pair is templated so that one implementation serves doubles and Ceres Jets
// (the fused smoother's residuals): it uses only arithmetic, sqrt, sin, cos and atan2, found
// by argument-dependent lookup. The matrix pair is Eigen's AngleAxis; it is not written as the
// quaternion pair plus a conversion because that rounds differently in the last bit.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace puttkin {

/// The rotation vector (rad, angle within [0, pi]) of the unit quaternion `q`; q and -q give
/// the same vector. For T a ceres::Jet the derivative is exact to first order at the identity
/// too (as ceres::QuaternionToAngleAxis), where |q.vec()| has none.
template <typename T>
Eigen::Matrix<T, 3, 1> rotationVector(const Eigen::Quaternion<T>& q) {
  using std::atan2;
  using std::sqrt;
  const Eigen::Matrix<T, 3, 1> v = q.vec();
  const T sinSquared = v.squaredNorm();
  if (!(sinSquared > T(0))) return T(2) * v;
  const T sinHalf = sqrt(sinSquared);
  // The shorter of q and -q: an angle within [0, pi].
  const T angle = q.w() < T(0) ? T(2) * atan2(-sinHalf, -q.w()) : T(2) * atan2(sinHalf, q.w());
  return (angle / sinHalf) * v;
}

/// The unit quaternion of the rotation vector `phi` (rad, any length). Exact to first order
/// at phi = 0, also for T a ceres::Jet.
template <typename T>
Eigen::Quaternion<T> quaternionFromRotationVector(const Eigen::Matrix<T, 3, 1>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T angleSquared = phi.squaredNorm();
  if (!(angleSquared > T(0))) {
    return Eigen::Quaternion<T>(T(1), T(0.5) * phi.x(), T(0.5) * phi.y(), T(0.5) * phi.z());
  }
  const T angle = sqrt(angleSquared);
  const T scale = sin(T(0.5) * angle) / angle;
  return Eigen::Quaternion<T>(cos(T(0.5) * angle), scale * phi.x(), scale * phi.y(),
                              scale * phi.z());
}

/// The rotation vector (rad, angle within [0, pi]) of the rotation matrix `rotation`
/// (orthonormal, determinant 1).
inline Eigen::Vector3d rotationVector(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd angleAxis(rotation);
  return angleAxis.angle() * angleAxis.axis();
}

/// The rotation matrix of the rotation vector `phi_rad` (rad, any length); the identity for
/// a zero vector.
inline Eigen::Matrix3d rotationMatrixFromVector(const Eigen::Vector3d& phi_rad) {
  const double angle_rad = phi_rad.norm();
  if (angle_rad < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle_rad, phi_rad / angle_rad).toRotationMatrix();
}

}  // namespace puttkin
