#pragma once
// The exponential and logarithm maps of SO(3): rotation vectors (unit axis times angle, rad)
// and the rotations they stand for, as unit quaternions and as rotation matrices.
//
// The quaternion pair is templated so that one implementation serves doubles and Ceres Jets
// (the fused smoother's residuals): it uses only arithmetic, sqrt, sin, cos and atan2, found
// by argument-dependent lookup. The matrix pair, and a double-precision quaternion exp, go
// through Eigen's AngleAxis (angleAxisFromRotationVector); they are not written as the
// templated pair plus a conversion because that rounds differently in the last bit, and
// written results (the validation's error metrics, simulated files) were made with these.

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

/// The rotation vector `phi_rad` (rad, any length) as an angle |phi_rad| about the axis
/// phi_rad / |phi_rad|; angle 0 about x below 1e-300 rad, where that axis is not finite.
inline Eigen::AngleAxisd angleAxisFromRotationVector(const Eigen::Vector3d& phi_rad) {
  const double angle_rad = phi_rad.norm();
  if (angle_rad < 1e-300) return Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitX());
  return Eigen::AngleAxisd(angle_rad, phi_rad / angle_rad);
}

/// The rotation matrix of the rotation vector `phi_rad` (rad, any length); the identity for
/// a zero vector.
inline Eigen::Matrix3d rotationMatrixFromVector(const Eigen::Vector3d& phi_rad) {
  return angleAxisFromRotationVector(phi_rad).toRotationMatrix();
}

/// The unit quaternion of the rotation vector `phi_rad` (rad, any length) through
/// angleAxisFromRotationVector, so that it rounds as rotationMatrixFromVector does; below
/// 1e-12 rad the first-order (1, phi_rad / 2), normalised. For doubles only; the templated
/// quaternionFromRotationVector rounds differently in the last bit.
inline Eigen::Quaterniond quaternionFromRotationVectorViaAngleAxis(const Eigen::Vector3d& phi_rad) {
  if (phi_rad.norm() < 1e-12) {
    return Eigen::Quaterniond(1.0, 0.5 * phi_rad.x(), 0.5 * phi_rad.y(), 0.5 * phi_rad.z())
        .normalized();
  }
  return Eigen::Quaterniond(angleAxisFromRotationVector(phi_rad));
}

}  // namespace puttkin
