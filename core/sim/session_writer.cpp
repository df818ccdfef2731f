#include "core/sim/session_writer.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "core/common/units.h"
#include "core/io/atomic_file.h"
#include "core/io/c3d_writer.h"
#include "core/io/csv_table_writer.h"
#include "core/io/imu_writers.h"
#include "core/io/marker_writers.h"
#include "core/session/session_file.h"

namespace puttkin::sim {
namespace {

using Json = nlohmann::ordered_json;
constexpr int kNexusDigits = 6;  // Nexus exports 6 significant digits (0.01 mm at 1 m)

Json vectorJson(const Eigen::Vector3d& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

Json matrixJson(const Eigen::Matrix3d& m) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(Json::array({m(r, 0), m(r, 1), m(r, 2)}));
  return rows;
}

// The trajectory contract of the pipelines (docs/SESSION_FORMAT.md): lab frame, IMU clock.
std::string trajectoryCsv(const std::vector<double>& time_s, const SensorTruth& truth) {
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(time_s.size()), 11);
  for (Eigen::Index k = 0; k < rows.rows(); ++k) {
    const Eigen::Quaterniond& q = truth.orientation[static_cast<std::size_t>(k)];
    rows.row(k) << time_s[static_cast<std::size_t>(k)], q.w(), q.x(), q.y(), q.z(),
        truth.position_m.row(k), truth.velocity_m_s.row(k);
  }
  return io::formatCsvTable(
      {"time_s", "qw", "qx", "qy", "qz", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s"}, rows,
      12);
}

Json truthJson(const SimulatedTrial& trial, std::uint64_t seed) {
  const TrialTruth& truth = trial.truth;
  Json json;
  json["format"] = "puttkin-truth/1";
  json["seed"] = seed;
  json["imu_clock"] = "s from the first IMU sample";
  json["sync"]["offset_s"] = truth.markerOffset_s;
  json["phases"] = {{"takeaway_s", truth.phases.takeaway_s},
                    {"top_s", truth.phases.top_s},
                    {"impact_s", truth.phases.impact_s},
                    {"finish_s", truth.phases.finish_s},
                    {"end_s", truth.phases.end_s}};
  const Eigen::Matrix3d& lab = truth.labFromMat.linear();
  json["lab_from_mat"] = {{"heading_deg", std::atan2(lab(1, 0), lab(0, 0)) * kRadToDeg},
                          {"translation_m", vectorJson(truth.labFromMat.translation())}};
  const StrokeProfile& p = truth.profile;
  json["stroke"] = {{"backswing_s", p.backswing_s},
                    {"tempo_ratio", p.tempoRatio},
                    {"impact_head_speed_m_s", p.impactHeadSpeed_m_s},
                    {"impact_speed_loss", p.impactSpeedLoss},
                    {"face_at_impact_deg", p.faceAtImpact_rad * kRadToDeg},
                    {"path_angle_deg", p.pathAngle_rad * kRadToDeg},
                    {"pivot_to_head_m", p.pivotToHead_m}};
  for (const SensorTruth& sensor : truth.sensors) {
    Json& entry = json["sensors"][sensor.name];
    entry["trajectory"] = "truth_" + sensor.name + ".csv";
    entry["gyro_bias_start_rad_s"] = vectorJson(sensor.gyroBias_rad_s.row(0).transpose());
    entry["gyro_bias_mean_rad_s"] = vectorJson(sensor.gyroBias_rad_s.colwise().mean().transpose());
    entry["acc_bias_start_m_s2"] = vectorJson(sensor.accBias_m_s2.row(0).transpose());
    entry["acc_bias_mean_m_s2"] = vectorJson(sensor.accBias_m_s2.colwise().mean().transpose());
    entry["gyro_axes"] = matrixJson(sensor.errors.gyroMisalignment);
    entry["acc_axes"] = matrixJson(sensor.errors.accMisalignment);
  }
  return json;
}

// Leaves `count` packets out of the recording (the station never received them).
void dropPackets(ImuRecording& imu, int count, std::mt19937_64& random) {
  if (count <= 0 || imu.size() < 10) return;
  imu.interpolated.assign(imu.size(), false);
  std::uniform_int_distribution<std::size_t> index(5, imu.size() - 5);
  for (int i = 0; i < count; ++i) imu.interpolated[index(random)] = true;
}

std::string trialName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "trial_%02d", index + 1);
  return name;
}

}  // namespace

SessionWriteResult writeSimulatedSession(const model::PutterModelDocument& nominal,
                                         const SessionSimulationSettings& settings,
                                         const std::filesystem::path& outputFolder,
                                         const SessionProgress& progress) {
  if (settings.trials < 1) throw std::invalid_argument("a session needs at least one trial");
  // Absolute, so that the session file names its files relative to its own folder, not to
  // the working directory a relative `outputFolder` was given in.
  const std::filesystem::path folder = std::filesystem::absolute(outputFolder);
  std::filesystem::create_directories(folder / "static");
  std::filesystem::create_directories(folder / "truth");
  std::mt19937_64 random(settings.seed);

  model::PutterModelDocument truePutter = nominal;
  truePutter.model = perturbPutter(nominal.model, settings.putter, random());
  model::savePutterModel(folder / "model.json", nominal);
  model::savePutterModel(folder / "truth" / "putter_true.json", truePutter);

  io::Session session;
  session.name = settings.name;
  session.folder = folder;
  session.modelFile = folder / "model.json";
  session.staticCaptureFile = folder / "static" / "static_capture.csv";
  io::writeFileAtomically(
      session.staticCaptureFile,
      io::writeViconCsv(simulateStaticCapture(truePutter.model, settings.trial,
                                              settings.staticCapture_s, random()),
                        kNexusDigits));

  SessionWriteResult result;
  for (int t = 0; t < settings.trials; ++t) {
    const std::uint64_t trialSeed = random();
    SimulatedTrial trial = simulateTrial(truePutter.model, settings.trial, trialSeed);
    const std::string name = trialName(t);
    const std::filesystem::path trialFolder = folder / name;
    std::filesystem::create_directories(trialFolder);
    io::SessionTrial entry;
    entry.name = name;
    std::mt19937_64 dropRandom(trialSeed);
    for (std::size_t s = 0; s < trial.imus.size(); ++s) {
      ImuRecording& imu = trial.imus[s];
      const std::string& sensor = trial.truth.sensors[s].name;
      if (s + 1 == trial.imus.size()) dropPackets(imu, settings.droppedPacketsPerTrial, dropRandom);
      const std::string deviceId = imu.metadata["DeviceId"];
      const std::filesystem::path file = trialFolder / (sensor + "_" + deviceId + ".txt");
      io::writeFileAtomically(file, io::writeXsensMtManager(imu, {deviceId, "MTW2-3A7G6", 0}));
      entry.imuFiles[sensor] = file;
      io::writeFileAtomically(trialFolder / ("truth_" + sensor + ".csv"),
                              trajectoryCsv(trial.truth.time_s, trial.truth.sensors[s]));
    }
    entry.markerFile = trialFolder / (settings.markersAsC3d ? "markers.c3d" : "markers.csv");
    io::writeFileAtomically(entry.markerFile, settings.markersAsC3d
                                                  ? io::writeC3d(trial.markers)
                                                  : io::writeViconCsv(trial.markers, kNexusDigits));
    entry.truthFile = trialFolder / "truth.json";
    io::writeFileAtomically(entry.truthFile, truthJson(trial, trialSeed).dump(2) + "\n");
    session.trials.push_back(entry);
    ++result.trialsWritten;
    if (progress && !progress(result.trialsWritten, settings.trials)) {
      result.cancelled = true;
      break;
    }
  }
  result.sessionFile = folder / "session.json";
  io::saveSession(result.sessionFile, session);
  return result;
}

}  // namespace puttkin::sim
