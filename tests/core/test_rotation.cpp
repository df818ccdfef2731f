// The SO(3) exponential and logarithm of core/common/rotation.h and the angle units of
// core/common/units.h: round trips, the q/-q ambiguity, angles past pi, the identity (also
// for Ceres Jets, whose derivatives must stay exact there) and the matrix pair against the
// quaternion pair.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <random>

#include "core/common/rotation.h"
#include "core/common/units.h"

namespace puttkin {
namespace {

std::vector<Eigen::Vector3d> randomRotationVectors(std::size_t count, double maxAngle_rad) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> angle(0.0, maxAngle_rad);
  std::vector<Eigen::Vector3d> vectors;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
    vectors.push_back(angle(random) * axis);
  }
  return vectors;
}

TEST(Rotation, QuaternionRoundTripWithinPi) {
  for (const Eigen::Vector3d& phi : randomRotationVectors(200, 3.1)) {
    const Eigen::Quaterniond q = quaternionFromRotationVector(phi);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_LT((rotationVector(q) - phi).norm(), 1e-14) << phi.transpose();
    EXPECT_LT((rotationVector(Eigen::Quaterniond(-q.coeffs())) - phi).norm(), 1e-14)
        << "q and -q are one rotation";
  }
}

TEST(Rotation, AnglesPastPiComeBackTheShorterWay) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  const Eigen::Vector3d logarithm =
      rotationVector(quaternionFromRotationVector<double>(1.5 * kPi * axis));
  EXPECT_LT((logarithm + 0.5 * kPi * axis).norm(), 1e-14) << logarithm.transpose();
}

TEST(Rotation, IdentityAndTinyAngles) {
  EXPECT_EQ(rotationVector(Eigen::Quaterniond::Identity()), Eigen::Vector3d::Zero());
  EXPECT_EQ(quaternionFromRotationVector<double>(Eigen::Vector3d::Zero()).coeffs(),
            Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(rotationVector(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero());
  EXPECT_EQ(rotationMatrixFromVector(Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity());
  const Eigen::Vector3d tiny(1e-20, -2e-20, 3e-20);
  EXPECT_LT((rotationVector(quaternionFromRotationVector(tiny)) - tiny).norm(), 1e-35);
}

TEST(Rotation, MatrixPairAgreesWithTheQuaternionPair) {
  for (const Eigen::Vector3d& phi : randomRotationVectors(200, 3.1)) {
    const Eigen::Matrix3d rotation = rotationMatrixFromVector(phi);
    EXPECT_LT((rotation - quaternionFromRotationVector(phi).toRotationMatrix()).norm(), 1e-14);
    EXPECT_LT((rotationVector(rotation) - phi).norm(), 1e-13) << phi.transpose();
  }
}

/// At the identity |q.vec()| has no derivative: the Jet versions must still give the exact
/// first-order maps, d Log / d vec = 2 I and d Exp.vec / d phi = I / 2.
TEST(Rotation, JetDerivativesAtTheIdentity) {
  using Jet = ceres::Jet<double, 3>;
  const Eigen::Quaternion<Jet> identity(Jet(1.0), Jet(0.0, 0), Jet(0.0, 1), Jet(0.0, 2));
  const Eigen::Matrix<Jet, 3, 1> logarithm = rotationVector(identity);
  const Eigen::Matrix<Jet, 3, 1> zero(Jet(0.0, 0), Jet(0.0, 1), Jet(0.0, 2));
  const Eigen::Quaternion<Jet> exponential = quaternionFromRotationVector(zero);
  for (int row = 0; row < 3; ++row) {
    EXPECT_EQ(logarithm[row].a, 0.0);
    EXPECT_EQ(exponential.vec()[row].a, 0.0);
    for (int column = 0; column < 3; ++column) {
      EXPECT_EQ(logarithm[row].v[column], row == column ? 2.0 : 0.0);
      EXPECT_EQ(exponential.vec()[row].v[column], row == column ? 0.5 : 0.0);
    }
  }
  EXPECT_EQ(exponential.w().a, 1.0);
  EXPECT_EQ(exponential.w().v, Eigen::Vector3d::Zero());
}

TEST(Units, DegreesAndRadians) {
  EXPECT_DOUBLE_EQ(180.0 * kDegToRad, kPi);
  EXPECT_DOUBLE_EQ(kPi * kRadToDeg, 180.0);
  EXPECT_DOUBLE_EQ(kRadToDeg * kDegToRad, 1.0);
}

}  // namespace
}  // namespace puttkin
