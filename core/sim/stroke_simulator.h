#pragma once
// The stroke simulator: a putter (the model) swung along a StrokeMotion in a lab, with the
// truth at a high rate, the IMU outputs as an MTw gives them (interval means at the output
// rate, with the error model), and the marker recording on its own clock.
//
// Frames. The mat frame has z up and x along the target line (the address face normal);
// the lab frame is the mat placed at a random heading and position (the marker system's
// frame). Truth and markers are in the lab frame. Clocks: IMU sample k is at
// t_imu = k / imuRate_hz and is the mean over [t - dt/2, t + dt/2]; marker frame j is at
// t_sp = j / rate_hz, and t_sp = t_imu - offset_s (the SP starts later).

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/data/imu_recording.h"
#include "core/data/marker_recording.h"
#include "core/model/putter_model.h"
#include "core/sim/imu_error_model.h"
#include "core/sim/stroke_motion.h"

namespace puttkin::sim {

struct MarkerCaptureSettings {
  double rate_hz = 100.0;                                ///< 100-200 Hz
  double noise_m = 0.0003;                               ///< per coordinate, 1 sigma
  double startDelayMin_s = 0.15, startDelayMax_s = 0.6;  ///< the SP starts later...
  double stopEarlyMin_s = 0.15, stopEarlyMax_s = 0.6;    ///< ...and stops earlier
  double meanGapsPerTrial = 3.0;  ///< occlusions (one marker, a short run of frames)
  double gapMin_s = 0.03, gapMax_s = 0.35;
};

/// The head's vibration after impact, not rigid motion: the mount's relative velocity and
/// rotation angle are damped sines (zero at start and end), seen by the head IMU.
struct ImpactRing {
  double accPerHeadSpeed_m_s2_per_m_s = 20.0;  ///< initial amplitude per m/s of head speed
  double gyroPerHeadSpeed_rad_s_per_m_s = 0.3;
  double frequency_hz = 240.0;
  double decay_s = 0.012;
};

struct TrialSimulationSettings {
  double truthRate_hz = 2000.0;  ///< >= 1 kHz; outputs average this many samples per interval
  double imuRate_hz = 100.0;
  ImuErrorModel imuErrors;  ///< the same model for every IMU of the putter
  MarkerCaptureSettings markers;
  ImpactRing ring;
  bool randomMatPlacement = true;  ///< otherwise the lab frame is the mat frame
  /// The stroke to simulate; empty draws a random one from the seed (randomStrokeProfile).
  std::optional<StrokeProfile> profile;
};

/// Truth of one sensor at the IMU sample times, lab frame.
struct SensorTruth {
  std::string name;
  std::vector<Eigen::Quaterniond> orientation;  ///< sensor-to-lab
  Eigen::MatrixX3d position_m;
  Eigen::MatrixX3d velocity_m_s;
  ImuErrorDraw errors;              ///< drawn errors (start biases, axis errors)
  Eigen::MatrixX3d gyroBias_rad_s;  ///< bias of every sample (it walks)
  Eigen::MatrixX3d accBias_m_s2;
};

struct TrialTruth {
  std::vector<double> time_s;        ///< IMU clock
  std::vector<SensorTruth> sensors;  ///< in the model's sensor order
  StrokeProfile profile;
  StrokePhases phases;          ///< on the IMU clock
  double markerOffset_s = 0.0;  ///< t_sp = t_imu - markerOffset_s
  Eigen::Isometry3d labFromMat = Eigen::Isometry3d::Identity();
  double truthRate_hz = 0.0;
};

struct SimulatedTrial {
  std::vector<ImuRecording> imus;  ///< in the model's sensor order, sharing SampleTimeFine
  MarkerRecording markers;         ///< names "Putter:<marker>", lab frame
  TrialTruth truth;
};

/// Simulates one stroke of `putter` (the true putter: pass a perturbed model to simulate
/// the difference between a hand-measured model and the real one). Deterministic for a
/// seed. Throws std::invalid_argument for settings out of range.
SimulatedTrial simulateTrial(const model::PutterModel& putter,
                             const TrialSimulationSettings& settings, std::uint64_t seed);

/// A static capture of `putter` held still at address for `duration_s` (for calibration),
/// with the marker noise and occlusions of `settings.markers`.
MarkerRecording simulateStaticCapture(const model::PutterModel& putter,
                                      const TrialSimulationSettings& settings, double duration_s,
                                      std::uint64_t seed);

/// How far a real putter is from its hand-measured model.
struct ModelPerturbation {
  double length_m = 0.005;         ///< free lengths: uniform within +-
  double angle_rad = 0.0175;       ///< free angles: uniform within +- (1 deg)
  double sensorMount_rad = 0.015;  ///< each IMU's mounting rotation: up to about 1 deg
};

/// The "true" putter: `nominal` with its free DH parameters and its sensor mountings
/// perturbed at random.
model::PutterModel perturbPutter(const model::PutterModel& nominal,
                                 const ModelPerturbation& perturbation, std::uint64_t seed);

}  // namespace puttkin::sim
