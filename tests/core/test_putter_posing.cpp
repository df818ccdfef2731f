#include "core/model/putter_posing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/common/units.h"
#include "core/io/putter_model_json.h"
#include "tests/test_support.h"

namespace puttkin::model {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PutterModel bladePutter() {
  return loadPutterModel(test::bundledPutterModelFile()).model;
}

/// A base pose away from every special case.
Eigen::Isometry3d tiltedBase() {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() =
      Eigen::AngleAxisd(0.9, Eigen::Vector3d(-0.2, 0.6, 0.7).normalized()).toRotationMatrix();
  base.translation() = Eigen::Vector3d(1.5, -0.4, 0.8);
  return base;
}

/// Two samples 1 s apart: identity at the origin, then 90 deg about z at (2, 0, 0).
Trajectory twoSamples() {
  Trajectory trajectory;
  trajectory.time_s = {1.0, 2.0};
  trajectory.orientation = {
      Eigen::Quaterniond::Identity(),
      Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()))};
  trajectory.position_m.resize(2, 3);
  trajectory.position_m << 0, 0, 0,  //
      2, 0, 0;
  trajectory.velocity_m_s = Eigen::MatrixX3d::Zero(2, 3);
  return trajectory;
}

double angleBetween_rad(const Eigen::Matrix3d& first, const Eigen::Matrix3d& second) {
  return Eigen::AngleAxisd(first.transpose() * second).angle();
}

TEST(PutterPosing, BaseFromEachSensorsOwnPoseIsTheZeroPosesBase) {
  const PutterModel model = bladePutter();
  for (const Eigen::Isometry3d& base : {Eigen::Isometry3d::Identity(), tiltedBase()}) {
    PutterPose pose = zeroPose(model);
    pose.base = base;
    const PutterFrames frames = forwardKinematics(model, pose);
    for (std::size_t sensor = 0; sensor < model.sensors.size(); ++sensor) {
      const Eigen::Isometry3d posed = basePoseFromSensor(model, sensor, frames.sensors[sensor]);
      EXPECT_TRUE(posed.matrix().isApprox(base.matrix(), 1e-12))
          << "sensor " << model.sensors[sensor].name << "\n"
          << posed.matrix();
      EXPECT_LT((posed.translation() - base.translation()).norm(), 1e-12);
    }
  }
}

TEST(PutterPosing, BaseFromASensorThePutterDoesNotHaveThrows) {
  const PutterModel model = bladePutter();
  EXPECT_THROW(basePoseFromSensor(model, model.sensors.size(), Eigen::Isometry3d::Identity()),
               std::out_of_range);
}

TEST(PutterPosing, HalfwayBetweenTwoSamplesIsSlerpAndLinear) {
  const Eigen::Isometry3d pose = sensorPoseAt(twoSamples(), 1.5);
  EXPECT_LT((pose.translation() - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT(angleBetween_rad(pose.linear(), expected), 1e-12);

  const Eigen::Isometry3d quarter = sensorPoseAt(twoSamples(), 1.25);
  EXPECT_LT((quarter.translation() - Eigen::Vector3d(0.5, 0, 0)).norm(), 1e-12);
  EXPECT_LT(
      angleBetween_rad(quarter.linear(),
                       Eigen::AngleAxisd(kPi / 8, Eigen::Vector3d::UnitZ()).toRotationMatrix()),
      1e-12);
}

TEST(PutterPosing, OrientationTakesTheShorterArcWhenTheSignFlips) {
  Trajectory trajectory = twoSamples();
  trajectory.orientation[1].coeffs() = -trajectory.orientation[1].coeffs();
  const Eigen::Isometry3d pose = sensorPoseAt(trajectory, 1.5);
  EXPECT_LT(
      angleBetween_rad(pose.linear(),
                       Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix()),
      1e-12);
}

TEST(PutterPosing, TimesOutsideTheTrajectoryClampToItsEnds) {
  const Trajectory trajectory = twoSamples();
  EXPECT_TRUE(sensorPoseAt(trajectory, -5.0).isApprox(sensorPoseAt(trajectory, 1.0), 1e-15));
  EXPECT_LT(sensorPoseAt(trajectory, 0.5).translation().norm(), 1e-15);
  const Eigen::Isometry3d late = sensorPoseAt(trajectory, 9.0);
  EXPECT_LT((late.translation() - Eigen::Vector3d(2, 0, 0)).norm(), 1e-15);
  EXPECT_LT(
      angleBetween_rad(late.linear(),
                       Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()),
      1e-12);
}

TEST(PutterPosing, ASampleTimeGivesThatSample) {
  const Eigen::Isometry3d atEnd = sensorPoseAt(twoSamples(), 2.0);
  EXPECT_LT((atEnd.translation() - Eigen::Vector3d(2, 0, 0)).norm(), 1e-15);
}

TEST(PutterPosing, InvalidSamplesAreSkipped) {
  // Samples at 0, 1, 2, 3 s; 1 s is flagged invalid and 2 s holds NaN (a marker gap).
  Trajectory trajectory;
  trajectory.time_s = {0.0, 1.0, 2.0, 3.0};
  trajectory.orientation.assign(4, Eigen::Quaterniond::Identity());
  trajectory.orientation[2] = Eigen::Quaterniond(kNaN, kNaN, kNaN, kNaN);
  trajectory.position_m.resize(4, 3);
  trajectory.position_m << 0, 0, 0,  //
      50, 50, 50,                    //
      kNaN, kNaN, kNaN,              //
      3, 0, 0;
  trajectory.velocity_m_s = Eigen::MatrixX3d::Zero(4, 3);
  trajectory.valid = {true, false, true, true};

  // Across the gap: between the samples at 0 s and 3 s.
  EXPECT_LT((sensorPoseAt(trajectory, 1.0).translation() - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((sensorPoseAt(trajectory, 1.5).translation() - Eigen::Vector3d(1.5, 0, 0)).norm(),
            1e-12);

  // Invalid ends: clamped to the nearest valid sample.
  trajectory.valid = {false, true, false, false};
  for (double time_s : {-1.0, 0.0, 0.5, 1.0, 2.5, 7.0}) {
    EXPECT_LT((sensorPoseAt(trajectory, time_s).translation() - Eigen::Vector3d(50, 50, 50)).norm(),
              1e-12)
        << "at " << time_s << " s";
  }
}

TEST(PutterPosing, EmptyOrAllInvalidTrajectoriesThrow) {
  EXPECT_THROW(sensorPoseAt(Trajectory{}, 0.0), std::invalid_argument);

  Trajectory allInvalid = twoSamples();
  allInvalid.valid = {false, false};
  EXPECT_THROW(sensorPoseAt(allInvalid, 1.5), std::invalid_argument);

  Trajectory mismatched = twoSamples();
  mismatched.orientation.pop_back();
  EXPECT_THROW(sensorPoseAt(mismatched, 1.5), std::invalid_argument);

  EXPECT_THROW(sensorPoseAt(twoSamples(), kNaN), std::invalid_argument);
}

TEST(PutterPosing, MainHorizontalDirectionFollowsTheStroke) {
  // A stroke along 30 deg in x-y: back 0.2 m, then through 0.4 m, with some sideways wobble and
  // an up and down that must not matter.
  const Eigen::Vector2d along(std::cos(kPi / 6), std::sin(kPi / 6));
  const Eigen::Vector2d across(-along.y(), along.x());
  const int count = 201;
  Eigen::MatrixX3d positions_m(count, 3);
  for (int i = 0; i < count; ++i) {
    const double phase = static_cast<double>(i) / (count - 1);
    const double distance_m = phase < 0.4 ? -0.5 * phase : -0.2 + (phase - 0.4) * 1.0;
    const Eigen::Vector2d point_m =
        Eigen::Vector2d(0.3, -0.7) + distance_m * along + 0.01 * std::sin(9.0 * phase) * across;
    positions_m.row(i) << point_m.x(), point_m.y(), 0.05 * std::sin(3.0 * phase);
  }
  const Eigen::Vector2d direction = mainHorizontalDirection(positions_m);
  EXPECT_NEAR(direction.norm(), 1.0, 1e-12);
  EXPECT_GT(direction.dot(along), 0.999);

  // The same path backwards points the other way.
  const Eigen::MatrixX3d reversed = positions_m.colwise().reverse();
  EXPECT_GT(mainHorizontalDirection(reversed).dot(-along), 0.999);
}

TEST(PutterPosing, MainHorizontalDirectionIgnoresGapsAndNeedsASpread) {
  Eigen::MatrixX3d positions_m(4, 3);
  positions_m << 0, 0, 0,  //
      kNaN, kNaN, kNaN,    //
      0, 1, 5,             //
      0, 2, 0;
  const Eigen::Vector2d direction = mainHorizontalDirection(positions_m);
  EXPECT_LT((direction - Eigen::Vector2d(0, 1)).norm(), 1e-12);

  Eigen::MatrixX3d vertical(3, 3);
  vertical << 0.1, 0.2, 0.0,  //
      0.1, 0.2, 0.5,          //
      0.1, 0.2, 1.0;
  EXPECT_THROW(mainHorizontalDirection(vertical), std::invalid_argument);
  EXPECT_THROW(mainHorizontalDirection(Eigen::MatrixX3d(1, 3)), std::invalid_argument);
  EXPECT_THROW(mainHorizontalDirection(Eigen::MatrixX3d(0, 3)), std::invalid_argument);
}

TEST(PutterPosing, HeadCentrePathIsTheLastLinkOfTheKinematics) {
  const PutterModel model = bladePutter();
  const std::size_t shaft = *model.findSensor("shaft");
  Trajectory trajectory;
  Eigen::MatrixX3d expected_m(3, 3);
  trajectory.position_m.resize(4, 3);
  trajectory.velocity_m_s = Eigen::MatrixX3d::Zero(4, 3);
  for (int i = 0; i < 4; ++i) {
    PutterPose pose = zeroPose(model);
    pose.base = tiltedBase() * Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitY());
    pose.base.translation() += Eigen::Vector3d(0.05 * i, 0, 0);
    const PutterFrames frames = forwardKinematics(model, pose);
    trajectory.time_s.push_back(0.01 * i);
    trajectory.orientation.emplace_back(frames.sensors[shaft].linear());
    trajectory.position_m.row(i) = frames.sensors[shaft].translation().transpose();
    if (i != 2) expected_m.row(i < 2 ? i : i - 1) = frames.links.back().translation().transpose();
  }
  trajectory.valid = {true, true, false, true};
  const Eigen::MatrixX3d path_m = headCentrePath(model, shaft, trajectory);
  ASSERT_EQ(path_m.rows(), 3);
  EXPECT_LT((path_m - expected_m).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PutterPosing, StandingPoseHasTheSoleOnTheMatAndTheFaceToPlusX) {
  const PutterModel model = bladePutter();
  PutterPose pose = zeroPose(model);
  pose.base = standingBasePose(model);
  const PutterFrames frames = forwardKinematics(model, pose);

  const Eigen::Isometry3d& head = frames.links.back();
  EXPECT_LT(angleBetween_rad(head.linear(), Eigen::Matrix3d::Identity()), 1e-12);
  EXPECT_LT(head.translation().head<2>().norm(), 1e-12);
  double lowest_m = std::numeric_limits<double>::infinity();
  for (const Eigen::Isometry3d& link : frames.links)
    lowest_m = std::min(lowest_m, link.translation().z());
  for (const Eigen::Vector3d& marker_m : frames.markers_m)
    lowest_m = std::min(lowest_m, marker_m.z());
  EXPECT_NEAR(lowest_m, 0.0, 1e-12);
  // The head centre is 12 mm above the sole (d9); the grip top high above the head.
  EXPECT_NEAR(head.translation().z(), 0.012, 1e-12);
  EXPECT_GT(frames.links.front().translation().z(), 0.7);
}

TEST(PutterPosing, BladeShapeHasGripShaftHoselAndABladeHead) {
  const PutterModel model = bladePutter();
  const PutterShape shape = putterShape(model);
  ASSERT_EQ(shape.segments.size(), 3u);
  auto length_m = [](const PutterShape::Segment& segment) {
    return (segment.to_m - segment.from_m).norm();
  };
  EXPECT_TRUE(shape.segments[0].isGrip);
  EXPECT_NEAR(length_m(shape.segments[0]), 0.270, 1e-12);
  EXPECT_FALSE(shape.segments[1].isGrip);
  EXPECT_NEAR(length_m(shape.segments[1]), 0.520, 1e-12);
  EXPECT_NEAR(length_m(shape.segments[2]), std::hypot(0.060, 0.010), 1e-12);

  // Blade 105 mm heel to toe (y), 30 mm deep (x), 24 mm tall (z), centred on the last link.
  EXPECT_LT((shape.headBoxSize_m - Eigen::Vector3d(0.030, 0.105, 0.024)).norm(), 1e-12);
  const PutterFrames frames = forwardKinematics(model, zeroPose(model));
  EXPECT_TRUE(shape.headBoxToBase.isApprox(frames.links.back(), 1e-12));
}

TEST(PutterPosing, AChainEndingInItsLongestPieceGetsASmallHead) {
  PutterModel model;
  DhRow shaft;
  shaft.values.d_m = -0.8;
  model.rows = {shaft};
  const PutterShape shape = putterShape(model);
  ASSERT_EQ(shape.segments.size(), 1u);
  EXPECT_TRUE(shape.segments[0].isGrip);
  EXPECT_LT((shape.headBoxSize_m - Eigen::Vector3d::Constant(0.010)).norm(), 1e-12);
  EXPECT_LT((shape.headBoxToBase.translation() - Eigen::Vector3d(0, 0, -0.8)).norm(), 1e-12);
}

}  // namespace
}  // namespace puttkin::model
