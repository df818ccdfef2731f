#include "core/common/units.h"
#include "core/model/calibration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

#include "core/io/putter_model_json.h"
#include "tests/test_support.h"

namespace puttkin::model {
namespace {

constexpr std::size_t kFrames = 100;
constexpr double kMarkerNoise_m = 0.0003;

PutterModel bladePutter() {
  return loadPutterModel(test::bundledPutterModelFile()).model;
}

/// The nominal model with every free length moved by up to 5 mm and every free angle by up
/// to 1 deg (uniform, seeded): the "real" putter the capture is simulated from.
PutterModel perturbed(const PutterModel& nominal, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  PutterModel truth = nominal;
  for (const DhParameterRef& free : nominal.freeParameters()) {
    const double step = isAngle(free.parameter) ? 1.0 * kDegToRad : 0.005;
    truth.rows[free.row].values[free.parameter] += step * unit(random);
  }
  return truth;
}

/// The putter held at address: shaft leaning, somewhere in the capture volume.
PutterPose addressPose(const PutterModel& model) {
  PutterPose pose = zeroPose(model);
  pose.base.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(-1.4, Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  pose.base.translation() = Eigen::Vector3d(0.35, -0.20, 0.95);
  return pose;
}

/// A static capture of `truth` at `pose`: Gaussian noise on every coordinate, about 5% of the
/// samples occluded at random, named "Putter:<marker>" as Vicon Nexus does. `markers` selects
/// (by name) which of the model's markers are in the capture; empty means all.
MarkerRecording simulateCapture(const PutterModel& truth, const PutterPose& pose,
                                std::mt19937& random, std::vector<std::string> markers = {}) {
  if (markers.empty()) {
    for (const Marker& marker : truth.markers) markers.push_back(marker.name);
  }
  const PutterFrames frames = forwardKinematics(truth, pose);
  std::normal_distribution<double> noise(0.0, kMarkerNoise_m);
  std::bernoulli_distribution occluded(0.05);
  MarkerRecording capture;
  capture.rate_hz = 100.0;
  capture.positions_m.resize(kFrames, static_cast<Eigen::Index>(3 * markers.size()));
  for (std::size_t j = 0; j < markers.size(); ++j) {
    capture.names.push_back("Putter:" + markers[j]);
    const Eigen::Vector3d truePosition = frames.markers_m[*truth.findMarker(markers[j])];
    for (std::size_t f = 0; f < kFrames; ++f) {
      Eigen::Vector3d measured = truePosition;
      for (Eigen::Index c = 0; c < 3; ++c) measured[c] += noise(random);
      if (occluded(random)) measured.setConstant(std::nan(""));
      capture.positions_m.block<1, 3>(static_cast<Eigen::Index>(f),
                                      static_cast<Eigen::Index>(3 * j)) = measured.transpose();
    }
  }
  return capture;
}

std::vector<std::string> markersExcept(const PutterModel& model,
                                       const std::vector<std::string>& left_out) {
  std::vector<std::string> names;
  for (const Marker& marker : model.markers) {
    if (std::find(left_out.begin(), left_out.end(), marker.name) == left_out.end()) {
      names.push_back(marker.name);
    }
  }
  return names;
}

bool anyNoteContains(const CalibrationResult& result, const std::string& text) {
  return std::any_of(result.notes.begin(), result.notes.end(),
                     [&](const std::string& note) { return note.find(text) != std::string::npos; });
}

double rotationAngle_deg(const Eigen::Matrix3d& first, const Eigen::Matrix3d& second) {
  return Eigen::AngleAxisd(first.transpose() * second).angle() / kDegToRad;
}

std::string refusalOf(const PutterModel& model, const MarkerRecording& capture,
                      const CalibrationOptions& options = {}) {
  try {
    calibrate(model, capture, options);
  } catch (const CalibrationError& error) {
    return error.what();
  }
  return "(no CalibrationError)";
}

class CalibrationTest : public ::testing::Test {
 protected:
  std::mt19937 random_{20240611};
  PutterModel nominal_ = bladePutter();
  PutterModel truth_ = perturbed(nominal_, random_);
};

TEST_F(CalibrationTest, RecoversAPerturbedPutterFromANoisyCaptureWithGaps) {
  MarkerRecording capture = simulateCapture(truth_, addressPose(truth_), random_);
  // The face-centre marker is hidden for 30 frames, the low shaft marker for the whole
  // capture, and a marker of another subject is in the file.
  const Eigen::Index faceColumn =
      static_cast<Eigen::Index>(3 * *nominal_.findMarker("face_centre"));
  capture.positions_m.block(30, faceColumn, 30, 3).setConstant(std::nan(""));
  capture.positions_m
      .middleCols(static_cast<Eigen::Index>(3 * *nominal_.findMarker("shaft_low")), 3)
      .setConstant(std::nan(""));
  capture.names.push_back("Golfer:LWRA");
  capture.positions_m.conservativeResize(Eigen::NoChange, capture.positions_m.cols() + 3);
  capture.positions_m.rightCols(3).setConstant(1.0);

  const CalibrationResult result = calibrate(nominal_, capture);
  const std::string report = formatCalibrationReport(result);
  ASSERT_TRUE(result.usable) << report;
  EXPECT_NE(report.find("d5          -520.000"), std::string::npos) << report;
  EXPECT_NE(report.find("shaft_low' is occluded"), std::string::npos) << report;
  EXPECT_EQ(result.solverStatus, "CONVERGENCE");
  EXPECT_FALSE(result.cancelled);
  EXPECT_EQ(result.framesUsed, kFrames);

  double worstLength_mm = 0.0, worstAngle_deg = 0.0;
  ASSERT_EQ(result.parameters.size(), 11u);
  for (const ParameterEstimate& estimate : result.parameters) {
    const DhParameter parameter = estimate.parameter.parameter;
    const double error = toDisplayUnits(
        parameter, estimate.estimate - truth_.rows[estimate.parameter.row].values[parameter]);
    const double sigma = toDisplayUnits(parameter, estimate.standardDeviation);
    EXPECT_LT(std::abs(error), isAngle(parameter) ? 0.2 : 0.5) << estimate.parameter.name();
    EXPECT_TRUE(sigma > 0.0 && sigma < (isAngle(parameter) ? 0.1 : 0.25))
        << estimate.parameter.name() << " std dev " << sigma;
    (isAngle(parameter) ? worstAngle_deg : worstLength_mm) =
        std::max(isAngle(parameter) ? worstAngle_deg : worstLength_mm, std::abs(error));
    EXPECT_DOUBLE_EQ(result.model.rows[estimate.parameter.row].values[parameter],
                     estimate.estimate);
  }
  std::cout << "worst parameter error: " << worstLength_mm << " mm, " << worstAngle_deg << " deg\n";

  // Residuals: one per used marker, at the level of the averaged noise.
  EXPECT_EQ(result.markers.size(), 15u);
  for (const MarkerFit& marker : result.markers) {
    EXPECT_LT(marker.residual_m, 0.0002) << marker.name;
    EXPECT_NEAR(marker.spread_m, std::sqrt(3.0) * kMarkerNoise_m, 0.0001) << marker.name;
    EXPECT_EQ(marker.captureName, "Putter:" + marker.name);
  }
  const auto face = std::find_if(result.markers.begin(), result.markers.end(),
                                 [](const MarkerFit& m) { return m.name == "face_centre"; });
  ASSERT_NE(face, result.markers.end());
  EXPECT_LT(face->framesUsed, 70u);
  EXPECT_LT(result.residualRms_m, 0.0001);
  EXPECT_TRUE(anyNoteContains(result, "'shaft_low' is occluded in every frame"));
  EXPECT_TRUE(anyNoteContains(result, "Golfer:LWRA"));

  // The point of the calibration: the relative orientation of the IMUs is right again.
  const RelativePose trueRelative = relativeSensorPose(truth_, "shaft", "head");
  const double nominalError_deg = rotationAngle_deg(
      relativeSensorPose(nominal_, "shaft", "head").rotation, trueRelative.rotation);
  const double calibratedError_deg = rotationAngle_deg(
      relativeSensorPose(result.model, "shaft", "head").rotation, trueRelative.rotation);
  std::cout << "R_12 error: nominal " << nominalError_deg << " deg, calibrated "
            << calibratedError_deg << " deg\n";
  EXPECT_LT(calibratedError_deg, 0.1);
  EXPECT_LT(calibratedError_deg, nominalError_deg / 5);
  // The base pose found is the one the capture was taken in.
  const PutterPose pose = addressPose(truth_);
  EXPECT_LT((result.pose.base.translation() - pose.base.translation()).norm(), 0.001);
  EXPECT_LT(rotationAngle_deg(result.pose.base.linear(), pose.base.linear()), 0.1);
}

TEST_F(CalibrationTest, UsesOnlyTheFramesOfTheWindow) {
  MarkerRecording capture = simulateCapture(truth_, addressPose(truth_), random_);
  // The putter is picked up after frame 60.
  capture.positions_m.bottomRows(40).array() += 0.05;
  CalibrationOptions options;
  options.firstFrame = 10;
  options.frameCount = 50;
  const CalibrationResult result = calibrate(nominal_, capture, options);
  EXPECT_TRUE(result.usable) << formatCalibrationReport(result);
  EXPECT_EQ(result.framesUsed, 50u);
  options.frameCount = 0;  // to the end, which includes the moved frames
  const CalibrationResult moved = calibrate(nominal_, capture, options);
  EXPECT_TRUE(anyNoteContains(moved, "is the capture static?"));
  options.firstFrame = 95;
  options.frameCount = 10;
  EXPECT_NE(refusalOf(nominal_, capture, options).find("runs past the capture"), std::string::npos);
}

TEST_F(CalibrationTest, RefusesACaptureOfThreeMarkers) {
  const MarkerRecording capture =
      simulateCapture(truth_, addressPose(truth_), random_, {"grip_top", "heel", "toe"});
  EXPECT_EQ(refusalOf(nominal_, capture),
            "3 markers are visible; at least 6 are needed to determine 11 free parameters and "
            "the base pose");
}

TEST_F(CalibrationTest, RefusesAFreeParameterNoMarkerObserves) {
  // Without the head plate and the back marker nothing lies on link 10, so a10 moves nothing.
  const MarkerRecording capture =
      simulateCapture(truth_, addressPose(truth_), random_,
                      markersExcept(nominal_, {"back_centre", "head_plate_1", "head_plate_2",
                                               "head_plate_3", "head_plate_4"}));
  const std::string reason = refusalOf(nominal_, capture);
  EXPECT_EQ(
      reason.rfind("the capture cannot determine a10: changing it moves no visible marker", 0), 0u)
      << reason;
}

TEST_F(CalibrationTest, RefusesParametersOnlyACombinationOfWhichIsSeen) {
  // Without the heel marker only a7 + a8 is seen (both slide the toe end along the same line).
  const MarkerRecording capture =
      simulateCapture(truth_, addressPose(truth_), random_, markersExcept(nominal_, {"heel"}));
  const std::string reason = refusalOf(nominal_, capture);
  EXPECT_NE(reason.find("cannot determine a7, a8: only a combination"), std::string::npos)
      << reason;
  // A free joint offset is the base rotation over again.
  PutterModel redundant = nominal_;
  redundant.rows[0].setFree(DhParameter::Theta, true);
  const std::string jointReason =
      refusalOf(redundant, simulateCapture(truth_, addressPose(truth_), random_));
  EXPECT_NE(jointReason.find("theta1"), std::string::npos) << jointReason;
  EXPECT_NE(jointReason.find("base rotation"), std::string::npos) << jointReason;
}

TEST_F(CalibrationTest, RefusesBadInputsBeforeSolving) {
  MarkerRecording capture = simulateCapture(truth_, addressPose(truth_), random_);
  capture.names[1] = "Other:grip_top";  // two capture markers named grip_top
  EXPECT_NE(refusalOf(nominal_, capture).find("both match the model's marker 'grip_top'"),
            std::string::npos);
  CalibrationOptions options;
  options.robustLossScale_m = 0.0;
  EXPECT_NE(refusalOf(nominal_, simulateCapture(truth_, addressPose(truth_), random_), options)
                .find("robustLossScale_m"),
            std::string::npos);
  PutterModel invalid = nominal_;
  invalid.markers[0].link = 42;
  EXPECT_NE(refusalOf(invalid, capture).find("invalid model: markers[0].link"), std::string::npos);
  EXPECT_NE(refusalOf(nominal_, MarkerRecording{}).find("the capture has 0 frames"),
            std::string::npos);
}

TEST_F(CalibrationTest, ReportsProgressAndCanBeCancelled) {
  const MarkerRecording capture = simulateCapture(truth_, addressPose(truth_), random_);
  std::vector<int> iterations;
  CalibrationOptions options;
  options.progress = [&](int iteration, double cost) {
    EXPECT_GE(cost, 0.0);
    iterations.push_back(iteration);
    return iteration < 1;
  };
  const CalibrationResult result = calibrate(nominal_, capture, options);
  EXPECT_EQ(iterations, (std::vector<int>{0, 1}));
  EXPECT_TRUE(result.cancelled);
  EXPECT_FALSE(result.usable);
  EXPECT_EQ(result.solverStatus, "USER_FAILURE");
  EXPECT_TRUE(anyNoteContains(result, "cancelled"));
  EXPECT_TRUE(std::isnan(result.parameters.front().standardDeviation));
}

TEST_F(CalibrationTest, CauchyLossSetsAMovedMarkerAsideAndTheNoteNamesIt) {
  MarkerRecording capture = simulateCapture(truth_, addressPose(truth_), random_);
  // Someone knocked the hosel marker 15 mm off its place before the capture.
  capture.positions_m.col(static_cast<Eigen::Index>(3 * *nominal_.findMarker("hosel"))).array() +=
      0.015;
  CalibrationOptions options;
  options.robustLoss = RobustLoss::Cauchy;
  const CalibrationResult result = calibrate(nominal_, capture, options);
  for (const ParameterEstimate& estimate : result.parameters) {
    const DhParameter parameter = estimate.parameter.parameter;
    const double error = toDisplayUnits(
        parameter, estimate.estimate - truth_.rows[estimate.parameter.row].values[parameter]);
    EXPECT_LT(std::abs(error), isAngle(parameter) ? 0.5 : 1.0) << estimate.parameter.name();
  }
  const auto hosel = std::find_if(result.markers.begin(), result.markers.end(),
                                  [](const MarkerFit& m) { return m.name == "hosel"; });
  ASSERT_NE(hosel, result.markers.end());
  EXPECT_GT(hosel->residual_m, 0.012) << "the fit does not follow the moved marker";
  EXPECT_TRUE(anyNoteContains(result, "marker 'hosel' lies"));
  EXPECT_FALSE(result.usable) << "a marker 14 mm off makes the RMS too large to trust";
}

}  // namespace
}  // namespace puttkin::model
