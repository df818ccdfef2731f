// The rigid fit: exact on noise-free points, within the noise otherwise, occluded points left
// out, degenerate sets reported, and a real rigid marker cluster (pyomeca's box) fitted to
// its own geometry.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/common/units.h"
#include "core/io/file_format.h"
#include "core/validation/rigid_fit.h"
#include "tests/test_support.h"

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Isometry3d knownPose() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(1.2, -0.4, 0.9);
  return pose;
}

// A marker-cluster-sized set of points (about 10 cm), fixed for the tests.
Eigen::Matrix3Xd clusterPoints(Eigen::Index count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> coordinate(-0.05, 0.05);
  Eigen::Matrix3Xd points(3, count);
  for (Eigen::Index i = 0; i < count; ++i) {
    points.col(i) = Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random));
  }
  return points;
}

double rotationErrorAngle_rad(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(RigidFit, RecoversKnownPoseExactlyWithoutNoise) {
  const Eigen::Matrix3Xd body = clusterPoints(5, 1);
  const RigidFitResult fit = fitRigid(body, knownPose() * body);
  ASSERT_TRUE(fit.ok()) << toString(fit.status);
  EXPECT_EQ(fit.pointsUsed, 5u);
  EXPECT_LT(rotationErrorAngle_rad(fit.bodyToWorld, knownPose()), 1e-12);
  EXPECT_LT((fit.bodyToWorld.translation() - knownPose().translation()).norm(), 1e-12);
  EXPECT_LT(fit.rms_m, 1e-12);
  EXPECT_NEAR(fit.bodyToWorld.linear().determinant(), 1.0, 1e-12);
}

TEST(RigidFit, RecoversKnownPoseWithinNoise) {
  constexpr double kNoise_m = 0.0003;
  constexpr Eigen::Index kPoints = 8;
  const Eigen::Matrix3Xd body = clusterPoints(kPoints, 2);
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, kNoise_m);
  double worstAngle_rad = 0.0, worstPosition_m = 0.0, sumSquaredRms = 0.0;
  constexpr int kTrials = 200;
  for (int trial = 0; trial < kTrials; ++trial) {
    Eigen::Matrix3Xd measured = knownPose() * body;
    for (Eigen::Index i = 0; i < kPoints; ++i) {
      measured.col(i) += Eigen::Vector3d(noise(random), noise(random), noise(random));
    }
    const RigidFitResult fit = fitRigid(body, measured);
    ASSERT_TRUE(fit.ok());
    worstAngle_rad = std::max(worstAngle_rad, rotationErrorAngle_rad(fit.bodyToWorld, knownPose()));
    worstPosition_m = std::max(worstPosition_m,
                               (fit.bodyToWorld.translation() - knownPose().translation()).norm());
    sumSquaredRms += fit.rms_m * fit.rms_m;
  }
  // The residual keeps 3 N - 6 of the 3 N noise degrees of freedom.
  const double expectedRms_m = kNoise_m * std::sqrt((3.0 * kPoints - 6.0) / kPoints);
  EXPECT_NEAR(std::sqrt(sumSquaredRms / kTrials), expectedRms_m, 0.05 * expectedRms_m);
  // The centroid's error is noise / sqrt(N) per axis; the rotation's about noise / (spread
  // sqrt(N)), about 0.15 deg here: bound the worst of 200 at several sigma.
  EXPECT_LT(worstPosition_m, 4.0 * kNoise_m);
  EXPECT_LT(worstAngle_rad * kRadToDeg, 1.0);
}

TEST(RigidFit, LeavesOutOccludedPoints) {
  const Eigen::Matrix3Xd body = clusterPoints(6, 4);
  Eigen::Matrix3Xd measured = knownPose() * body;
  measured.col(1).setConstant(kNaN);
  measured(2, 4) = kNaN;  // one NaN coordinate is enough
  Eigen::Matrix3Xd bodyWithUnknown = body;
  bodyWithUnknown(0, 5) = kNaN;  // a point without a body position is left out too
  const RigidFitResult fit = fitRigid(bodyWithUnknown, measured);
  ASSERT_TRUE(fit.ok());
  EXPECT_EQ(fit.pointsUsed, 3u);
  EXPECT_LT(rotationErrorAngle_rad(fit.bodyToWorld, knownPose()), 1e-12);
  EXPECT_LT((fit.bodyToWorld.translation() - knownPose().translation()).norm(), 1e-12);
}

TEST(RigidFit, FailsCleanlyWithTwoPoints) {
  const Eigen::Matrix3Xd body = clusterPoints(2, 5);
  const RigidFitResult fit = fitRigid(body, knownPose() * body);
  EXPECT_FALSE(fit.ok());
  EXPECT_EQ(fit.status, RigidFitStatus::TooFewPoints);
  EXPECT_EQ(fit.pointsUsed, 2u);
  EXPECT_TRUE(std::isnan(fit.rms_m));
  EXPECT_TRUE(fit.bodyToWorld.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(RigidFit, FailsCleanlyWhenOcclusionsLeaveTwoPoints) {
  const Eigen::Matrix3Xd body = clusterPoints(4, 6);
  Eigen::Matrix3Xd measured = knownPose() * body;
  measured.col(0).setConstant(kNaN);
  measured.col(3).setConstant(kNaN);
  EXPECT_EQ(fitRigid(body, measured).status, RigidFitStatus::TooFewPoints);
  EXPECT_EQ(fitRigid(Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0)).status,
            RigidFitStatus::TooFewPoints);
}

TEST(RigidFit, FailsCleanlyWithCollinearPoints) {
  Eigen::Matrix3Xd line(3, 4);
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  for (Eigen::Index i = 0; i < line.cols(); ++i) {
    line.col(i) = Eigen::Vector3d(0.1, 0.2, 0.3) + 0.05 * static_cast<double>(i) * direction;
  }
  const RigidFitResult fit = fitRigid(line, knownPose() * line);
  EXPECT_EQ(fit.status, RigidFitStatus::Collinear);
  EXPECT_EQ(fit.pointsUsed, 4u);
  EXPECT_TRUE(std::isnan(fit.rms_m));

  const Eigen::Matrix3Xd samePoint = Eigen::Vector3d(0.1, 0.2, 0.3).replicate(1, 3);
  EXPECT_EQ(fitRigid(samePoint, samePoint).status, RigidFitStatus::Collinear);
}

TEST(RigidFit, ReturnsARotationForMirroredMeasurements) {
  const Eigen::Matrix3Xd body = clusterPoints(6, 7);
  Eigen::Matrix3Xd mirrored = body;
  mirrored.row(0) *= -1.0;
  const RigidFitResult fit = fitRigid(body, mirrored);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit.bodyToWorld.linear().determinant(), 1.0, 1e-12);
  EXPECT_GT(fit.rms_m, 0.001);  // a mirror image is no rigid motion
}

TEST(RigidFit, RejectsMismatchedPointCounts) {
  EXPECT_THROW(fitRigid(clusterPoints(4, 8), clusterPoints(3, 8)), std::invalid_argument);
}

// pyomeca's Vicon trial: a rigid box with 8 markers (marker distances constant to 0.08 mm
// std per the data's README). Its body frame is the markers of the first frame that sees all
// eight; every frame with 3 or more visible markers must fit it. The residual is about
// 0.3 mm, except in about 30 frames (200-230, while the box starts to move) where one or two
// markers stray by 1-3 mm in the Vicon reconstruction itself: the worst frame RMS is 1.5 mm.
TEST(RigidFit, FitsThePyomecaRigidBoxInEveryFrame) {
  const auto path = test::externalData("pyomeca-vicon-nexus/markers.csv");
  PUTTKIN_REQUIRE_EXTERNAL(path);
  const MarkerRecording recording = io::readMarkerFile(path.string());
  std::vector<std::size_t> box;
  for (std::size_t m = 0; m < recording.markerCount(); ++m) {
    if (recording.names[m].rfind("boite:", 0) == 0) box.push_back(m);
  }
  ASSERT_EQ(box.size(), 8u);
  const auto markersAt = [&](std::size_t frame) {
    Eigen::Matrix3Xd positions(3, static_cast<Eigen::Index>(box.size()));
    for (std::size_t i = 0; i < box.size(); ++i) {
      positions.col(static_cast<Eigen::Index>(i)) = recording.position(frame, box[i]);
    }
    return positions;
  };
  std::size_t bodyFrame = 0;
  while (bodyFrame < recording.frameCount() && !markersAt(bodyFrame).allFinite()) ++bodyFrame;
  ASSERT_LT(bodyFrame, recording.frameCount());
  const Eigen::Matrix3Xd body = markersAt(bodyFrame);

  std::vector<double> rms_m;
  std::size_t underDetermined = 0;
  for (std::size_t frame = 0; frame < recording.frameCount(); ++frame) {
    const RigidFitResult fit = fitRigid(body, markersAt(frame));
    if (fit.pointsUsed < 3) {
      EXPECT_EQ(fit.status, RigidFitStatus::TooFewPoints);
      ++underDetermined;
      continue;
    }
    ASSERT_TRUE(fit.ok()) << "frame " << frame << ": " << toString(fit.status);
    rms_m.push_back(fit.rms_m);
  }
  ASSERT_GT(rms_m.size(), recording.frameCount() / 2);
  std::sort(rms_m.begin(), rms_m.end());
  const double median_m = rms_m[rms_m.size() / 2], worst_m = rms_m.back();
  const double percentile98_m = rms_m[rms_m.size() * 98 / 100];
  std::cout << "pyomeca box: " << rms_m.size() << " frames fitted, " << underDetermined
            << " with < 3 markers; RMS residual median " << median_m * 1e3 << " mm, 98th "
            << "percentile " << percentile98_m * 1e3 << " mm, max " << worst_m * 1e3
            << " mm (body frame = frame " << bodyFrame << ")\n";
  EXPECT_LT(median_m, 0.0005);
  EXPECT_LT(percentile98_m, 0.001);
  EXPECT_LT(worst_m, 0.002);
}

}  // namespace
}  // namespace puttkin::validation
