// The marker reference against the simulator's truth: the pose of each IMU from its plate
// markers, the whole-putter fallback when the plate is occluded, skipped frames counted, and
// the SP angular speed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "core/common/units.h"
#include "core/io/putter_model_json.h"
#include "core/sim/stroke_simulator.h"
#include "core/validation/marker_reference.h"
#include "tests/test_support.h"

namespace puttkin::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

model::PutterModel nominalPutter() {
  return model::loadPutterModel(test::bundledPutterModelFile()).model;
}

// Errors of a reference against the truth, over its valid frames.
struct TruthComparison {
  std::size_t frames = 0;
  double positionRms_m = 0.0, positionMax_m = 0.0;
  double orientationRms_rad = 0.0, orientationMax_rad = 0.0;
  double velocityRms_m_s = 0.0;
  std::size_t velocityFrames = 0;
};

// The simulated trial with the SP starting a whole number of IMU samples after the IMUs, so that
// every marker frame j falls on IMU sample k (t_imu = markerOffset_s + j / rate): the truth is
// then compared without interpolation. The putter is the nominal model itself, so the model the
// reference uses is exact and only the 0.3 mm marker noise remains.
class MarkerReferenceTest : public ::testing::Test {
 protected:
  static constexpr double kMarkerNoise_m = 0.0003;

  static void SetUpTestSuite() {
    putter_ = new model::PutterModel(nominalPutter());
    sim::TrialSimulationSettings settings;
    settings.markers.startDelayMin_s = settings.markers.startDelayMax_s = 0.3;
    settings.markers.meanGapsPerTrial = 0.0;  // the tests place their own occlusions
    settings.markers.noise_m = kMarkerNoise_m;
    trial_ = new sim::SimulatedTrial(sim::simulateTrial(*putter_, settings, 20260412));
  }
  static void TearDownTestSuite() {
    delete trial_;
    delete putter_;
  }

  static std::size_t imuSampleOfFrame(std::size_t frame) {
    const sim::TrialTruth& truth = trial_->truth;
    const double t_imu =
        truth.markerOffset_s + static_cast<double>(frame) / trial_->markers.rate_hz;
    const double imuRate_hz = 1.0 / (truth.time_s[1] - truth.time_s[0]);
    const auto sample = static_cast<std::size_t>(std::lround(t_imu * imuRate_hz));
    EXPECT_NEAR(truth.time_s.at(sample), t_imu, 1e-9);
    return sample;
  }

  // Over frames [first, last) (to the end by default).
  static TruthComparison compareWithTruth(
      const SensorReference& reference, std::size_t sensor, std::size_t first = 0,
      std::size_t last = std::numeric_limits<std::size_t>::max()) {
    const sim::SensorTruth& truth = trial_->truth.sensors[sensor];
    const Trajectory& trajectory = reference.trajectory;
    TruthComparison comparison;
    double positionSquares = 0.0, orientationSquares = 0.0, velocitySquares = 0.0;
    for (std::size_t j = first; j < std::min(last, trajectory.size()); ++j) {
      if (!trajectory.isValid(j)) continue;
      const auto frame = static_cast<Eigen::Index>(j);
      const auto k = static_cast<Eigen::Index>(imuSampleOfFrame(j));
      const double position_m = (trajectory.position_m.row(frame) - truth.position_m.row(k)).norm();
      const double orientation_rad =
          trajectory.orientation[j].angularDistance(truth.orientation[static_cast<std::size_t>(k)]);
      positionSquares += position_m * position_m;
      orientationSquares += orientation_rad * orientation_rad;
      comparison.positionMax_m = std::max(comparison.positionMax_m, position_m);
      comparison.orientationMax_rad = std::max(comparison.orientationMax_rad, orientation_rad);
      ++comparison.frames;
      if (trajectory.velocity_m_s.row(frame).allFinite()) {
        velocitySquares +=
            (trajectory.velocity_m_s.row(frame) - truth.velocity_m_s.row(k)).squaredNorm();
        ++comparison.velocityFrames;
      }
    }
    const auto frames = static_cast<double>(comparison.frames);
    comparison.positionRms_m = std::sqrt(positionSquares / frames);
    comparison.orientationRms_rad = std::sqrt(orientationSquares / frames);
    comparison.velocityRms_m_s =
        std::sqrt(velocitySquares / static_cast<double>(comparison.velocityFrames));
    return comparison;
  }

  static void print(const std::string& what, const SensorReference& reference,
                    const TruthComparison& comparison) {
    std::cout << what << " " << reference.name << ": " << comparison.frames
              << " frames, position RMS " << comparison.positionRms_m * 1e3 << " mm (max "
              << comparison.positionMax_m * 1e3 << "), orientation RMS "
              << comparison.orientationRms_rad * kRadToDeg << " deg (max "
              << comparison.orientationMax_rad * kRadToDeg << "), velocity RMS "
              << comparison.velocityRms_m_s * 1e3 << " mm/s\n";
  }

  // The recording with the named model markers blanked over frames [first, last).
  static MarkerRecording occluded(const std::vector<std::string>& names, Eigen::Index first,
                                  Eigen::Index last) {
    MarkerRecording markers = trial_->markers;
    for (const std::string& name : names) {
      const auto index = static_cast<Eigen::Index>(*markers.indexOf("Putter:" + name));
      markers.positions_m.block(first, 3 * index, last - first, 3).setConstant(kNaN);
    }
    return markers;
  }

  static std::size_t sensorIndex(const std::string& name) { return *putter_->findSensor(name); }

  // The RMS rotation error a least-squares fit of these model markers reaches with isotropic
  // noise of kMarkerNoise_m per coordinate, to first order: E[theta theta^T] = sigma^2 M^-1
  // with M = sum_i (|r_i|^2 I - r_i r_i^T), r_i the markers about their centroid. The
  // reference can be no better than this; it should be no worse.
  static double predictedOrientationRms_rad(bool (*belongs)(const model::Marker&, std::size_t),
                                            std::size_t sensor) {
    const model::PutterFrames body = model::forwardKinematics(*putter_, model::zeroPose(*putter_));
    std::vector<Eigen::Vector3d> points;
    for (std::size_t m = 0; m < putter_->markers.size(); ++m) {
      if (belongs(putter_->markers[m], putter_->sensors[sensor].link)) {
        points.push_back(body.markers_m[m]);
      }
    }
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& point : points) centroid += point;
    centroid /= static_cast<double>(points.size());
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& point : points) {
      const Eigen::Vector3d r = point - centroid;
      inertia += r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
    }
    return kMarkerNoise_m * std::sqrt(inertia.inverse().trace());
  }
  static bool onSensorLink(const model::Marker& marker, std::size_t sensorLink) {
    return marker.link == sensorLink;
  }
  static bool onRigidPutter(const model::Marker& marker, std::size_t /*sensorLink*/) {
    return marker.link >= putter_->revoluteCount();
  }

  static model::PutterModel* putter_;
  static sim::SimulatedTrial* trial_;
};

model::PutterModel* MarkerReferenceTest::putter_ = nullptr;
sim::SimulatedTrial* MarkerReferenceTest::trial_ = nullptr;

const std::vector<std::string> kHeadPlateMarkers = {"back_centre", "head_plate_1", "head_plate_2",
                                                    "head_plate_3", "head_plate_4"};

// Each frame's own fit, without the low-pass: its noise is the fit's, at the predicted floor.
MarkerReferenceOptions perFrameFits(ReferenceMode mode = ReferenceMode::PlateThenWholePutter) {
  MarkerReferenceOptions options;
  options.mode = mode;
  options.lowPassCutoff_hz = 0.0;
  return options;
}

TEST_F(MarkerReferenceTest, PlateFitsMatchTheSimulatorTruth) {
  const MarkerReference reference =
      computeMarkerReference(*putter_, trial_->markers, perFrameFits());
  ASSERT_EQ(reference.sensors.size(), putter_->sensors.size());
  EXPECT_EQ(reference.rate_hz, trial_->markers.rate_hz);
  EXPECT_TRUE(reference.notes.empty());
  for (std::size_t s = 0; s < reference.sensors.size(); ++s) {
    const SensorReference& sensor = reference.sensors[s];
    EXPECT_EQ(sensor.name, putter_->sensors[s].name);
    ASSERT_EQ(sensor.trajectory.size(), trial_->markers.frameCount());
    EXPECT_EQ(sensor.framesByPlate, trial_->markers.frameCount());
    EXPECT_EQ(sensor.framesByWholePutter, 0u);
    EXPECT_EQ(sensor.framesSkipped, 0u);
    EXPECT_DOUBLE_EQ(sensor.trajectory.time_s[10], 10.0 / trial_->markers.rate_hz);
    for (double rms_m : sensor.fitRms_m) EXPECT_LT(rms_m, 0.001);
    const TruthComparison comparison = compareWithTruth(sensor, s);
    print("plate", sensor, comparison);
    EXPECT_LT(comparison.positionRms_m, 0.001);
    // The plate's few markers within a few cm limit its orientation to about 0.3-0.4 deg at
    // 0.3 mm noise: the fit is at that floor (+-15 %: 545 frames, 3 axes).
    const double predicted_rad = predictedOrientationRms_rad(onSensorLink, s);
    std::cout << "  predicted orientation RMS " << predicted_rad * kRadToDeg << " deg\n";
    EXPECT_NEAR(comparison.orientationRms_rad, predicted_rad, 0.15 * predicted_rad);
    EXPECT_LT(comparison.orientationRms_rad * kRadToDeg, 0.5);
    EXPECT_LT(comparison.velocityRms_m_s, 0.03);
    EXPECT_EQ(comparison.velocityFrames, comparison.frames - 2);  // not at the two ends
  }
}

TEST_F(MarkerReferenceTest, WholePutterFitsMatchTheSimulatorTruth) {
  const MarkerReference reference = computeMarkerReference(
      *putter_, trial_->markers, perFrameFits(ReferenceMode::WholePutterOnly));
  for (std::size_t s = 0; s < reference.sensors.size(); ++s) {
    const SensorReference& sensor = reference.sensors[s];
    EXPECT_EQ(sensor.framesByWholePutter, trial_->markers.frameCount());
    EXPECT_EQ(sensor.markersUsed[0], putter_->markers.size());
    const TruthComparison comparison = compareWithTruth(sensor, s);
    print("whole putter", sensor, comparison);
    EXPECT_LT(comparison.positionRms_m, 0.001);
    const double predicted_rad = predictedOrientationRms_rad(onRigidPutter, s);
    std::cout << "  predicted orientation RMS " << predicted_rad * kRadToDeg << " deg\n";
    EXPECT_NEAR(comparison.orientationRms_rad, predicted_rad, 0.15 * predicted_rad);
    EXPECT_LT(comparison.orientationRms_rad * kRadToDeg, 0.3);
  }
}

TEST_F(MarkerReferenceTest, TheLowPassHalvesThePlatesNoise) {
  const MarkerReference raw =
      computeMarkerReference(*putter_, trial_->markers, perFrameFits(), 0.1);
  const MarkerReference smoothed =
      computeMarkerReference(*putter_, trial_->markers, MarkerReferenceOptions{}, 0.1);
  EXPECT_EQ(MarkerReferenceOptions{}.lowPassCutoff_hz, 12.0);
  EXPECT_TRUE(smoothed.notes.empty());
  for (std::size_t s = 0; s < smoothed.sensors.size(); ++s) {
    const TruthComparison before = compareWithTruth(raw.sensors[s], s);
    const TruthComparison after = compareWithTruth(smoothed.sensors[s], s);
    print("per-frame fits", raw.sensors[s], before);
    print("low-passed at 12 Hz", smoothed.sensors[s], after);
    // White noise up to 50 Hz through a 12 Hz low-pass: about half of it stays. The stroke
    // (a few Hz) is kept, so the error against the truth falls by about that much.
    EXPECT_LT(after.orientationRms_rad, 0.6 * before.orientationRms_rad);
    EXPECT_LT(after.positionRms_m, 0.7 * before.positionRms_m);
    EXPECT_LT(after.orientationMax_rad, 0.6 * before.orientationMax_rad);
    // Differentiated noise falls further: about (12 / 50)^(3/2) of it stays.
    EXPECT_LT(after.velocityRms_m_s, 0.4 * before.velocityRms_m_s);
    EXPECT_EQ(after.frames, before.frames);
    // The time sync's speeds come from the frames' own fits, as measured (time_sync.h).
    EXPECT_EQ(smoothed.sensors[s].angularSpeed_rad_s.size(),
              raw.sensors[s].angularSpeed_rad_s.size());
    for (std::size_t j = 0; j < raw.sensors[s].angularSpeed_rad_s.size(); ++j) {
      const double expected = raw.sensors[s].angularSpeed_rad_s[j];
      const double actual = smoothed.sensors[s].angularSpeed_rad_s[j];
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(actual)) << "frame " << j;
      } else {
        EXPECT_EQ(actual, expected) << "frame " << j;
      }
    }
    EXPECT_EQ(smoothed.sensors[s].fitRms_m, raw.sensors[s].fitRms_m);
  }
}

TEST_F(MarkerReferenceTest, TheLowPassDoesNotSmoothAcrossAChangeOfFit) {
  // The head's plate is occluded over frames [100, 150): frames 0-99 are one plate run, and
  // low-passed exactly as a recording that ends at frame 100 gives them.
  const MarkerRecording markers =
      occluded({"head_plate_1", "head_plate_2", "head_plate_3"}, 100, 150);
  MarkerRecording firstRun = markers;
  firstRun.positions_m = markers.positions_m.topRows(100);
  const std::size_t head = sensorIndex("head");
  const Trajectory whole = computeMarkerReference(*putter_, markers).sensors[head].trajectory;
  const Trajectory alone = computeMarkerReference(*putter_, firstRun).sensors[head].trajectory;
  for (std::size_t j = 0; j < 100; ++j) {
    const auto row = static_cast<Eigen::Index>(j);
    EXPECT_EQ(whole.position_m.row(row), alone.position_m.row(row)) << "frame " << j;
    EXPECT_EQ(whole.orientation[j].coeffs(), alone.orientation[j].coeffs()) << "frame " << j;
  }
  // And the run did go through the filter.
  const Trajectory perFrame =
      computeMarkerReference(*putter_, markers, perFrameFits()).sensors[head].trajectory;
  EXPECT_GT(whole.orientation[50].angularDistance(perFrame.orientation[50]), 1e-5);
}

TEST_F(MarkerReferenceTest, SaysWhenTheRateIsTooLowForTheLowPass) {
  MarkerRecording slow = trial_->markers;
  slow.rate_hz = 25.0;  // 12 Hz is not below 0.4 x 25 Hz
  const MarkerReference reference = computeMarkerReference(*putter_, slow);
  ASSERT_EQ(reference.notes.size(), 1u);
  EXPECT_NE(reference.notes[0].find("not low-passed"), std::string::npos) << reference.notes[0];
  const MarkerReference perFrame = computeMarkerReference(*putter_, slow, perFrameFits());
  for (std::size_t s = 0; s < reference.sensors.size(); ++s) {
    EXPECT_EQ(reference.sensors[s].trajectory.position_m,
              perFrame.sensors[s].trajectory.position_m);
  }
}

TEST_F(MarkerReferenceTest, FallsBackToTheWholePutterWhenThePlateIsOccluded) {
  // Three of the head's five plate markers hidden over 50 frames leave two: no plate fit.
  const MarkerRecording markers =
      occluded({"head_plate_1", "head_plate_2", "head_plate_3"}, 100, 150);
  const MarkerReference reference = computeMarkerReference(*putter_, markers);
  const SensorReference& head = reference.sensors[sensorIndex("head")];
  EXPECT_EQ(head.framesByWholePutter, 50u);
  EXPECT_EQ(head.framesByPlate, markers.frameCount() - 50);
  EXPECT_EQ(head.framesSkipped, 0u);
  for (std::size_t j = 100; j < 150; ++j) {
    EXPECT_EQ(head.source[j], FitSource::WholePutter);
    EXPECT_EQ(head.markersUsed[j], putter_->markers.size() - 3);
  }
  EXPECT_EQ(head.source[99], FitSource::Plate);
  const TruthComparison fallback = compareWithTruth(head, sensorIndex("head"), 100, 150);
  print("whole-putter fallback frames", head, fallback);
  EXPECT_EQ(fallback.frames, 50u);
  EXPECT_LT(fallback.positionMax_m, 0.001);
  EXPECT_LT(fallback.orientationRms_rad * kRadToDeg, 0.3);

  const SensorReference& shaft = reference.sensors[sensorIndex("shaft")];
  EXPECT_EQ(shaft.framesByPlate, markers.frameCount());  // its plate is untouched
}

TEST_F(MarkerReferenceTest, PlateOnlyCountsOccludedFramesAsSkipped) {
  MarkerReferenceOptions options;
  options.mode = ReferenceMode::PlateOnly;
  const MarkerRecording markers = occluded(kHeadPlateMarkers, 100, 150);
  const MarkerReference reference = computeMarkerReference(*putter_, markers, options);
  const SensorReference& head = reference.sensors[sensorIndex("head")];
  EXPECT_EQ(head.framesSkipped, 50u);
  EXPECT_EQ(head.framesByWholePutter, 0u);
  for (std::size_t j = 100; j < 150; ++j) {
    EXPECT_FALSE(head.trajectory.isValid(j));
    EXPECT_EQ(head.source[j], FitSource::Skipped);
    EXPECT_TRUE(std::isnan(head.fitRms_m[j]));
    EXPECT_TRUE(std::isnan(head.trajectory.position_m(static_cast<Eigen::Index>(j), 0)));
  }
  // The velocity and angular speed need both neighbours.
  EXPECT_TRUE(head.trajectory.velocity_m_s.row(98).allFinite());
  EXPECT_FALSE(head.trajectory.velocity_m_s.row(99).allFinite());
  EXPECT_FALSE(head.trajectory.velocity_m_s.row(150).allFinite());
  EXPECT_TRUE(head.trajectory.velocity_m_s.row(151).allFinite());
  EXPECT_TRUE(std::isnan(head.angularSpeed_rad_s[99]));
  EXPECT_FALSE(std::isnan(head.angularSpeed_rad_s[151]));
}

TEST_F(MarkerReferenceTest, SkipsFramesWithNoUsableFit) {
  MarkerRecording markers = trial_->markers;
  markers.positions_m.middleRows(20, 10).setConstant(kNaN);  // everything hidden
  const MarkerReference reference = computeMarkerReference(*putter_, markers);
  for (const SensorReference& sensor : reference.sensors) {
    EXPECT_EQ(sensor.framesSkipped, 10u);
    EXPECT_EQ(sensor.framesByPlate + sensor.framesByWholePutter + sensor.framesSkipped,
              markers.frameCount());
    EXPECT_FALSE(sensor.trajectory.isValid(25));
    EXPECT_EQ(sensor.markersUsed[25], 0u);
  }
}

TEST_F(MarkerReferenceTest, RefusesFitsAboveTheRmsLimit) {
  // A head plate marker knocked 1 cm out of place: no fit containing it is acceptable.
  MarkerRecording markers = trial_->markers;
  const auto knocked = static_cast<Eigen::Index>(*markers.indexOf("Putter:head_plate_2"));
  markers.positions_m.block(200, 3 * knocked, 20, 1).array() += 0.01;
  const MarkerReference reference = computeMarkerReference(*putter_, markers);
  const SensorReference& head = reference.sensors[sensorIndex("head")];
  for (std::size_t j = 200; j < 220; ++j) EXPECT_NE(head.source[j], FitSource::Plate);
  for (double rms_m : head.fitRms_m) {
    if (!std::isnan(rms_m)) {
      EXPECT_LE(rms_m, MarkerReferenceOptions{}.maxFitRms_m);
    }
  }
  EXPECT_EQ(head.framesByPlate, markers.frameCount() - 20);
}

TEST_F(MarkerReferenceTest, AngularSpeedFollowsTheTruth) {
  MarkerReferenceOptions options;
  options.mode = ReferenceMode::WholePutterOnly;  // the best-determined orientation
  const MarkerReference reference = computeMarkerReference(*putter_, trial_->markers, options);
  const SensorReference& shaft = reference.sensors[sensorIndex("shaft")];
  const std::vector<Eigen::Quaterniond>& truth =
      trial_->truth.sensors[sensorIndex("shaft")].orientation;
  const double dt_s = 1.0 / trial_->markers.rate_hz;
  std::vector<double> measured, expected;
  for (std::size_t j = 1; j + 1 < shaft.angularSpeed_rad_s.size(); ++j) {
    const std::size_t k = imuSampleOfFrame(j);
    measured.push_back(shaft.angularSpeed_rad_s[j]);
    expected.push_back(truth[k - 1].angularDistance(truth[k + 1]) / (2.0 * dt_s));
  }
  const auto n = static_cast<Eigen::Index>(measured.size());
  const Eigen::Map<const Eigen::VectorXd> speed(measured.data(), n), truthSpeed(expected.data(), n);
  const double rms_rad_s = std::sqrt((speed - truthSpeed).squaredNorm() / static_cast<double>(n));
  const Eigen::VectorXd speedCentred = speed.array() - speed.mean();
  const Eigen::VectorXd truthCentred = truthSpeed.array() - truthSpeed.mean();
  const double correlation =
      speedCentred.dot(truthCentred) / (speedCentred.norm() * truthCentred.norm());
  std::cout << "SP angular speed: RMS difference from the truth " << rms_rad_s
            << " rad/s, correlation " << correlation << ", peak speed " << truthSpeed.maxCoeff()
            << " rad/s\n";
  EXPECT_TRUE(std::isnan(shaft.angularSpeed_rad_s.front()));
  EXPECT_TRUE(std::isnan(shaft.angularSpeed_rad_s.back()));
  // Orientation noise of 0.1 deg per frame, differenced over 20 ms, is about 0.15 rad/s.
  EXPECT_LT(rms_rad_s, 0.2);
  EXPECT_GT(correlation, 0.95);
}

TEST_F(MarkerReferenceTest, NotesUnmatchedMarkersAndRefusesAmbiguousOnes) {
  MarkerRecording markers = trial_->markers;
  markers.names[*markers.indexOf("Putter:grip_top")] = "Putter:unknown";
  const MarkerReference reference = computeMarkerReference(*putter_, markers);
  ASSERT_EQ(reference.notes.size(), 2u);
  EXPECT_NE(reference.notes[0].find("Putter:unknown"), std::string::npos);
  EXPECT_NE(reference.notes[1].find("grip_top"), std::string::npos);

  markers.names[*markers.indexOf("Putter:unknown")] = "Other:heel";
  EXPECT_THROW(computeMarkerReference(*putter_, markers), std::invalid_argument);
}

TEST_F(MarkerReferenceTest, RefusesBadInputs) {
  MarkerReferenceOptions tooFew;
  tooFew.minMarkers = 2;
  EXPECT_THROW(computeMarkerReference(*putter_, trial_->markers, tooFew), std::invalid_argument);
  MarkerReferenceOptions noRms;
  noRms.maxFitRms_m = 0.0;
  EXPECT_THROW(computeMarkerReference(*putter_, trial_->markers, noRms), std::invalid_argument);
  MarkerReferenceOptions negativeCutoff;
  negativeCutoff.lowPassCutoff_hz = -1.0;
  EXPECT_THROW(computeMarkerReference(*putter_, trial_->markers, negativeCutoff),
               std::invalid_argument);
  MarkerRecording noRate = trial_->markers;
  noRate.rate_hz = 0.0;
  EXPECT_THROW(computeMarkerReference(*putter_, noRate), std::invalid_argument);
}

TEST(AngularSpeed, IsTheCentralDifferenceOfTheOrientation) {
  Trajectory trajectory;
  constexpr double kRate_rad_s = 2.0, kDt_s = 0.01;
  for (int k = 0; k < 6; ++k) {
    trajectory.time_s.push_back(k * kDt_s);
    trajectory.orientation.emplace_back(
        Eigen::AngleAxisd(kRate_rad_s * k * kDt_s, Eigen::Vector3d(1, 2, 3).normalized()));
  }
  trajectory.valid = {true, true, true, true, false, true};
  const std::vector<double> speed = angularSpeed_rad_s(trajectory);
  ASSERT_EQ(speed.size(), 6u);
  EXPECT_TRUE(std::isnan(speed[0]));
  EXPECT_NEAR(speed[1], kRate_rad_s, 1e-9);
  EXPECT_NEAR(speed[2], kRate_rad_s, 1e-9);
  EXPECT_TRUE(std::isnan(speed[3]));         // sample 4 is invalid
  EXPECT_NEAR(speed[4], kRate_rad_s, 1e-9);  // its neighbours are valid
  EXPECT_TRUE(std::isnan(speed[5]));
}

}  // namespace
}  // namespace puttkin::validation
