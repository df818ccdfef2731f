#include "core/common/units.h"
#include "core/model/putter_model.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/io/putter_model_json.h"
#include "tests/test_support.h"

namespace puttkin::model {
namespace {

PutterModel bladePutter() {
  return loadPutterModel(test::bundledPutterModelFile()).model;
}

DhRow row(double theta_rad, double d_m, double a_m, double alpha_rad, bool revolute) {
  DhRow dhRow;
  dhRow.values = {theta_rad, d_m, a_m, alpha_rad};
  dhRow.revolute = revolute;
  return dhRow;
}

/// A pose away from every special case: tilted base, non-zero joints.
PutterPose generalPose(const PutterModel& model) {
  PutterPose pose = zeroPose(model);
  pose.base.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  pose.base.translation() = Eigen::Vector3d(0.4, -1.2, 0.9);
  for (std::size_t j = 0; j < pose.jointAngles_rad.size(); ++j) {
    pose.jointAngles_rad[j] = 0.2 * static_cast<double>(j + 1) - 0.3;
  }
  return pose;
}

double angleBetweenLines_deg(const Eigen::Vector3d& first, const Eigen::Vector3d& second) {
  return std::acos(std::abs(first.normalized().dot(second.normalized()))) / kDegToRad;
}

TEST(DhTransform, EveryRowIsTheMatrixOfThesisEquation31) {
  const double cases[][4] = {{0.3, -0.52, 0.0, 0.35},
                             {kPi / 2, 0.0, 0.105, 0.0},
                             {-1.1, 0.012, -0.015, -2.0},
                             {kPi, 0.2, 0.3, kPi / 2}};
  for (const auto& values : cases) {
    const double theta = values[0], d = values[1], a = values[2], alpha = values[3];
    Eigen::Matrix4d thesis;
    thesis << std::cos(theta), -std::sin(theta) * std::cos(alpha),
        std::sin(theta) * std::sin(alpha), a * std::cos(theta),  //
        std::sin(theta), std::cos(theta) * std::cos(alpha), -std::cos(theta) * std::sin(alpha),
        a * std::sin(theta),                     //
        0, std::sin(alpha), std::cos(alpha), d,  //
        0, 0, 0, 1;
    EXPECT_TRUE(dhTransform(theta, d, a, alpha).matrix().isApprox(thesis, 1e-15))
        << "theta " << theta << " d " << d << " a " << a << " alpha " << alpha;
  }
}

TEST(DhTransform, IsRzTzTxRx) {
  const double theta = 0.4, d = 0.2, a = -0.3, alpha = 1.1;
  const Eigen::Isometry3d product = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
                                    Eigen::Translation3d(0, 0, d) * Eigen::Translation3d(a, 0, 0) *
                                    Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(dhTransform(theta, d, a, alpha).matrix().isApprox(product.matrix(), 1e-15));
}

// Row 1 revolute: d = 0.1, a = 0.2, alpha = 90 deg; row 2 fixed: theta = 90 deg, a = 0.3.
// By hand at phi = 0: O1 = (0.2, 0, 0.1), y1 = +z0, so x2 = y1 = +z0 and O2 = O1 + 0.3 z0.
// At phi = 90 deg everything turns by 90 deg about z0: O1 = (0, 0.2, 0.1), O2 = (0, 0.2, 0.4).
TEST(ForwardKinematics, TwoRowChainByHand) {
  PutterModel chain;
  chain.rows = {row(0.0, 0.1, 0.2, kPi / 2, true), row(kPi / 2, 0.0, 0.3, 0.0, false)};
  chain.markers = {{"tip", 2, Eigen::Vector3d(0.05, 0, 0)}};
  chain.sensors = {{"imu", 1, Eigen::Vector3d(0, 0, 0.01), Eigen::Matrix3d::Identity()}};
  ASSERT_FALSE(findProblem(chain));

  PutterPose pose = zeroPose(chain);
  PutterFrames frames = forwardKinematics(chain, pose);
  ASSERT_EQ(frames.links.size(), 3u);
  EXPECT_TRUE(frames.links[1].translation().isApprox(Eigen::Vector3d(0.2, 0, 0.1)));
  EXPECT_TRUE(frames.links[1].linear().col(1).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(frames.links[2].translation().isApprox(Eigen::Vector3d(0.2, 0, 0.4)));
  EXPECT_TRUE(frames.links[2].linear().col(0).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(frames.markers_m[0].isApprox(Eigen::Vector3d(0.2, 0, 0.45)));
  // The sensor's z is link 1's z, which is -y0: 1 cm along it from O1.
  EXPECT_TRUE(frames.sensors[0].translation().isApprox(Eigen::Vector3d(0.2, -0.01, 0.1)));

  pose.jointAngles_rad = {kPi / 2};
  pose.base.translation() = Eigen::Vector3d(1, 2, 3);
  frames = forwardKinematics(chain, pose);
  EXPECT_TRUE(frames.links[1].translation().isApprox(Eigen::Vector3d(1, 2.2, 3.1)));
  EXPECT_TRUE(frames.links[2].translation().isApprox(Eigen::Vector3d(1, 2.2, 3.4)));
  EXPECT_TRUE(frames.markers_m[0].isApprox(Eigen::Vector3d(1, 2.2, 3.45)));
}

TEST(ForwardKinematics, RefusesRowsOrJointsThatDoNotMatchTheModel) {
  const PutterModel model = bladePutter();
  PutterPose pose = zeroPose(model);
  pose.jointAngles_rad.pop_back();
  EXPECT_THROW(forwardKinematics(model, pose), std::invalid_argument);
  std::vector<DhValues<double>> rows = model.rowValues<double>();
  rows.pop_back();
  EXPECT_THROW(linkPoses(model, rows, zeroPose(model)), std::invalid_argument);
}

TEST(BladePutter, IsTheNominalPutterOfTable31) {
  const PutterModel model = bladePutter();
  ASSERT_EQ(model.rows.size(), 10u);
  EXPECT_EQ(model.revoluteCount(), 3u);
  EXPECT_EQ(model.markers.size(), 16u);
  ASSERT_EQ(model.sensors.size(), 2u);
  EXPECT_TRUE(model.findSensor("shaft"));
  EXPECT_TRUE(model.findSensor("head"));
  EXPECT_EQ(model.freeParameters().size(), 11u);
}

TEST(BladePutter, IsAbout085MetresLongWithA70DegreeLie) {
  const PutterModel model = bladePutter();
  // Lie and length do not depend on where the putter is.
  const PutterFrames frames = forwardKinematics(model, generalPose(model));
  const Eigen::Vector3d gripTop = frames.links[0].translation();
  const Eigen::Vector3d shaftDown = (frames.links[5].translation() - gripTop).normalized();
  const Eigen::Vector3d heel = frames.links[7].translation();
  const Eigen::Vector3d heelToToe = frames.links[8].translation() - heel;
  EXPECT_NEAR(angleBetweenLines_deg(shaftDown, heelToToe), 70.0, 0.5);

  // The sole plane holds the heel-toe line and the normal of the shaft plane (link 5's x).
  const Eigen::Vector3d soleNormal = heelToToe.cross(frames.links[5].linear().col(0));
  const double length_m = (heel - gripTop).dot(soleNormal) / shaftDown.dot(soleNormal);
  EXPECT_NEAR(length_m, 0.85, 0.01);
}

TEST(BladePutter, SensorsAndMarkersSitWhereTheNotesSay) {
  const PutterModel model = bladePutter();
  const PutterFrames frames = forwardKinematics(model, zeroPose(model));
  const Eigen::Vector3d gripTop = frames.links[0].translation();
  const Eigen::Vector3d shaftDown = (frames.links[5].translation() - gripTop).normalized();
  const Eigen::Vector3d shaftImu = frames.sensors[*model.findSensor("shaft")].translation();
  EXPECT_NEAR((shaftImu - gripTop).dot(shaftDown), 0.31, 1e-12) << "just below the 0.27 m grip";
  // The head IMU is above the sole: its z (up, as link 10's) points away from the shaft top.
  const Isometry3<double>& headImu = frames.sensors[*model.findSensor("head")];
  EXPECT_GT(headImu.linear().col(2).dot(-shaftDown), 0.9);
}

TEST(ForwardKinematics, JetAndDoubleAgreeInValueAndDerivative) {
  using Jet = ceres::Jet<double, 2>;
  const PutterModel model = bladePutter();
  const PutterPose pose = generalPose(model);
  // Differentiate with respect to alpha5 (row index 4) and d7 (row index 6).
  std::vector<DhValues<Jet>> rows = model.rowValues<Jet>();
  rows[4].alpha_rad.v[0] = 1.0;
  rows[6].d_m.v[1] = 1.0;
  BasicPutterPose<Jet> jetPose;
  jetPose.base = pose.base.cast<Jet>();
  for (double angle : pose.jointAngles_rad) jetPose.jointAngles_rad.emplace_back(angle);
  const BasicPutterFrames<Jet> jetFrames = forwardKinematics(model, rows, jetPose);
  const PutterFrames frames = forwardKinematics(model, pose);

  const auto markerAfter = [&](std::size_t row, DhParameter parameter, double step,
                               std::size_t marker) {
    PutterModel changed = model;
    changed.rows[row].values[parameter] += step;
    return forwardKinematics(changed, pose).markers_m[marker];
  };
  constexpr double kStep = 1e-6;
  for (std::size_t m = 0; m < model.markers.size(); ++m) {
    for (Eigen::Index c = 0; c < 3; ++c) {
      const Jet& value = jetFrames.markers_m[m][c];
      EXPECT_NEAR(value.a, frames.markers_m[m][c], 1e-15);
      const double byAlpha = (markerAfter(4, DhParameter::Alpha, kStep, m)[c] -
                              markerAfter(4, DhParameter::Alpha, -kStep, m)[c]) /
                             (2 * kStep);
      const double byD = (markerAfter(6, DhParameter::D, kStep, m)[c] -
                          markerAfter(6, DhParameter::D, -kStep, m)[c]) /
                         (2 * kStep);
      EXPECT_NEAR(value.v[0], byAlpha, 1e-8) << model.markers[m].name;
      EXPECT_NEAR(value.v[1], byD, 1e-8) << model.markers[m].name;
    }
  }
}

TEST(RelativeSensorPose, AgreesWithForwardKinematicsInAnyPose) {
  const PutterModel model = bladePutter();
  const RelativePose relative = relativeSensorPose(model, "shaft", "head");
  const PutterFrames frames = forwardKinematics(model, generalPose(model));
  const Isometry3<double>& shaft = frames.sensors[*model.findSensor("shaft")];
  const Isometry3<double>& head = frames.sensors[*model.findSensor("head")];
  // R_2 = R_1 R_12 and p_2 = p_1 + R_1 r_12.
  EXPECT_TRUE((shaft.linear() * relative.rotation).isApprox(head.linear(), 1e-12));
  EXPECT_TRUE((shaft.translation() + shaft.linear() * relative.leverArm_m)
                  .isApprox(head.translation(), 1e-12));
  EXPECT_NEAR(relative.leverArm_m.norm(), 0.53, 0.02) << "the head IMU is about 0.53 m away";
  // From the head to the shaft it is the inverse.
  const RelativePose back = relativeSensorPose(model, "head", "shaft");
  EXPECT_TRUE((back.rotation * relative.rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_THROW(relativeSensorPose(model, "shaft", "grip"), std::invalid_argument);
}

TEST(FindProblem, NamesTheFirstProblemWithItsPath) {
  PutterModel model = bladePutter();
  EXPECT_FALSE(findProblem(model));
  model.markers[3].name = model.markers[2].name;
  EXPECT_EQ(findProblem(model).value_or(""),
            "markers[3].name: '" + model.markers[2].name + "' is used twice");
  EXPECT_THROW(requireValid(model), std::invalid_argument);
  model = bladePutter();
  model.sensors[0].rotationSensorToLink(0, 0) = 2.0;
  EXPECT_EQ(findProblem(model).value_or(""),
            "sensors[0].rotation_sensor_to_link: not a rotation matrix");
  model = bladePutter();
  model.rows[4].values.d_m = std::nan("");
  EXPECT_EQ(findProblem(model).value_or(""), "rows[4]: d is not a finite number");
}

TEST(DhParameterRef, IsNamedAfterTheSymbolAndTheOneBasedRow) {
  EXPECT_EQ((DhParameterRef{4, DhParameter::D}).name(), "d5");
  EXPECT_EQ((DhParameterRef{5, DhParameter::Alpha}).name(), "alpha6");
  EXPECT_EQ((DhParameterRef{0, DhParameter::Theta}).name(), "theta1");
  EXPECT_EQ((DhParameterRef{9, DhParameter::A}).name(), "a10");
}

}  // namespace
}  // namespace puttkin::model
