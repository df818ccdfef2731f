// puttkin-cli analyze and batch: the files they write are a public contract
// (docs/ANALYSIS_OUTPUT.md); these tests parse them as another tool would.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/units.h"
#include "tests/cli/cli_runner.h"

namespace {

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

std::filesystem::path freshFolder(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() /
                      ("puttkin_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  return folder;
}

std::string trialArguments(const std::string& trial) {
  return "--model " + sample("model.json") +
         " --imu shaft=" + sample(trial + "/shaft_00B41000.txt") +
         " --imu head=" + sample(trial + "/head_00B41001.txt");
}

TEST(CliAnalyze, WritesTheModelWithTheFusedMountCorrection) {
  const auto out = freshFolder("corrected_model");
  const auto model = out / "corrected.json";
  const ProcessResult result =
      runCli("analyze " + trialArguments("trial_01") + " --pipelines fused --out " + out.string() +
             " --corrected-model " + model.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const nlohmann::json summary = readJson(out / "summary.json");
  const nlohmann::json& corrections = summary["pipelines"]["fused"]["mountCorrections"];
  ASSERT_EQ(corrections.size(), 1u);
  EXPECT_EQ(corrections[0]["sensor"], "head");
  const nlohmann::json written = readJson(model);
  EXPECT_EQ(written["format"], "putter-model/1");
  // Without the fused pipeline there is nothing to apply: refused, named.
  const ProcessResult refused =
      runCli("analyze " + trialArguments("trial_01") + " --pipelines standard --out " +
             out.string() + " --corrected-model " + (out / "other.json").string());
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_NE(refused.err.find("--corrected-model needs the fused"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(std::filesystem::exists(out / "other.json"));
}

TEST(CliAnalyze, WritesTheDocumentedSummaryAndTrajectories) {
  const auto out = freshFolder("analyze");
  const ProcessResult result = runCli(
      "analyze " + trialArguments("trial_01") + " --markers " + sample("trial_01/markers.csv") +
      " --static " + sample("static/static_capture.csv") + " --out " + out.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const nlohmann::json summary = readJson(out / "summary.json");
  EXPECT_EQ(summary["format"], "puttkin-summary/1");
  const nlohmann::json truth = readJson(sample("trial_01/truth.json"));
  // t_sp = t_imu - offset_s, as in the simulator's truth; within a quarter IMU sample.
  EXPECT_NEAR(summary["sync"]["offset_s"].get<double>(), truth["sync"]["offset_s"].get<double>(),
              0.0025);
  for (const char* phase : {"staticBefore", "swing", "staticAfter"}) {
    EXPECT_LT(summary["phases"][phase]["begin_s"].get<double>(),
              summary["phases"][phase]["end_s"].get<double>());
  }
  EXPECT_GT(summary["phases"]["impact_s"].get<double>(), summary["phases"]["top_s"].get<double>());
  const std::size_t samples = summary["imu"]["samples"].get<std::size_t>();
  for (const char* pipeline : {"standard", "partial", "proposed", "fused"}) {
    SCOPED_TRACE(pipeline);
    const nlohmann::json& entry = summary["pipelines"][pipeline];
    EXPECT_GE(entry["runtime_s"].get<double>(), 0.0);
    EXPECT_TRUE(entry["status"].is_string());
    EXPECT_EQ(entry["frame"], "lab");
    for (const char* sensor : {"shaft", "head"}) {
      const nlohmann::json& s = entry["sensors"][sensor];
      EXPECT_GE(s["beta"].get<double>(), 0.0);
      EXPECT_EQ(s["gyro_bias_rad_s"].size(), 3u);
      EXPECT_EQ(s["acc_bias_m_s2"].size(), 3u);
      for (const char* metric : {"orientation_deg", "position_m", "velocity_m_s"}) {
        for (const char* window : {"swing", "trial"}) {
          EXPECT_GT(s["rmse"][metric][window].get<double>(), 0.0) << metric << '.' << window;
        }
      }
      const auto rows = readCsv(out / pipeline / (std::string(sensor) + ".csv"));
      ASSERT_EQ(rows.size(), samples + 1);
      EXPECT_EQ(rows[0], (std::vector<std::string>{"time_s", "qw", "qx", "qy", "qz", "x_m", "y_m",
                                                   "z_m", "vx_m_s", "vy_m_s", "vz_m_s"}));
      EXPECT_EQ(std::stod(rows[1][0]), 0.0);
      EXPECT_NEAR(std::stod(rows[2][0]), 0.01, 1e-12);
      const double norm =
          std::hypot(std::hypot(std::stod(rows[samples][1]), std::stod(rows[samples][2])),
                     std::hypot(std::stod(rows[samples][3]), std::stod(rows[samples][4])));
      EXPECT_NEAR(norm, 1.0, 1e-9);
    }
  }
  // Only the fused smoother estimates the head's mount (docs/ANALYSIS_OUTPUT.md).
  EXPECT_FALSE(summary["pipelines"]["proposed"].contains("mountCorrections"));
  const nlohmann::json& corrections = summary["pipelines"]["fused"]["mountCorrections"];
  ASSERT_EQ(corrections.size(), 1u);
  EXPECT_EQ(corrections[0]["sensor"], "head");
  EXPECT_EQ(corrections[0]["rotation_deg"].size(), 3u);
  EXPECT_EQ(corrections[0]["leverArm_m"].size(), 3u);
  // The proposed pipeline's reason to exist, on this trial.
  EXPECT_LT(summary["pipelines"]["proposed"]["sensors"]["head"]["rmse"]["position_m"]["swing"]
                .get<double>(),
            summary["pipelines"]["standard"]["sensors"]["head"]["rmse"]["position_m"]["swing"]
                .get<double>());
  std::filesystem::remove_all(out);
}

TEST(CliAnalyze, WithoutMarkersWritesNavigationFrameTrajectoriesAndNoErrors) {
  const auto out = freshFolder("analyze_nomarkers");
  const ProcessResult result = runCli("analyze " + trialArguments("trial_02") +
                                      " --pipelines standard --out " + out.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const nlohmann::json summary = readJson(out / "summary.json");
  EXPECT_TRUE(summary["sync"]["offset_s"].is_null());
  EXPECT_EQ(summary["pipelines"].size(), 1u);
  EXPECT_EQ(summary["pipelines"]["standard"]["frame"], "navigation");
  EXPECT_FALSE(summary["pipelines"]["standard"]["sensors"]["head"].contains("rmse"));
  EXPECT_TRUE(std::filesystem::exists(out / "standard" / "head.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "proposed"));
  std::filesystem::remove_all(out);
}

TEST(CliAnalyze, BadInputIsAClearErrorAndWritesNothing) {
  const auto out = freshFolder("analyze_bad");
  ProcessResult result =
      runCli("analyze " + trialArguments("trial_01") + " --imu grip=x.txt --out " + out.string());
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find("'grip'"), std::string::npos) << result.err;
  result = runCli("analyze --imu shaft=/nonexistent/a.txt --imu head=/nonexistent/b.txt --out " +
                  out.string());
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find("/nonexistent/a.txt"), std::string::npos) << result.err;
  result = runCli("analyze " + trialArguments("trial_01") + " --pipelines standard,kalman --out " +
                  out.string());
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find("unknown pipeline 'kalman'"), std::string::npos) << result.err;
  result = runCli("analyze --imu shaft --out " + out.string());
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliBatch, RunsEveryTrialAndWritesTheTables) {
  const auto session = freshFolder("batch_session");
  const auto out = freshFolder("batch_out");
  ProcessResult result = runCli("simulate --trials 3 --seed 11 --out " + session.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  result = runCli("batch " + (session / "session.json").string() + " --out " + out.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto table = readCsv(out / "table.csv");
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(table[0], (std::vector<std::string>{"pipeline", "sensor", "metric", "phase", "mean",
                                                "std", "median", "trials"}));
  // 4 pipelines x (2 sensors x 3 metrics x 2 phases + runtime).
  EXPECT_EQ(table.size(), 1u + 4u * (2u * 3u * 2u + 1u));
  for (std::size_t r = 1; r < table.size(); ++r) EXPECT_EQ(table[r][7], "3") << r;
  const auto runtimes = readCsv(out / "runtimes.csv");
  EXPECT_EQ(runtimes.size(), 1u + 3u * 4u);
  for (int t = 1; t <= 3; ++t) {
    const std::string name = "trial_0" + std::to_string(t);
    EXPECT_TRUE(std::filesystem::exists(out / name / "summary.json")) << name;
    EXPECT_TRUE(std::filesystem::exists(out / name / "proposed" / "shaft.csv")) << name;
  }
  std::filesystem::remove_all(session);
  std::filesystem::remove_all(out);
}

// The session's mount correction: the per-axis median of the trials' fused corrections, applied
// to the model the batch used.
TEST(CliBatch, WritesTheModelWithTheSessionsMountCorrection) {
  const auto session = freshFolder("batch_corrected_session");
  const auto out = freshFolder("batch_corrected_out");
  const auto model = out / "corrected.json";
  ProcessResult result = runCli("simulate --trials 3 --seed 12 --out " + session.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::string batch = "batch " + (session / "session.json").string() + " --out ";
  result = runCli(batch + out.string() + " --pipelines fused --corrected-model " + model.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("median of 3 of 3 trials"), std::string::npos) << result.out;
  std::array<std::vector<double>, 3> components;
  for (int t = 1; t <= 3; ++t) {
    const nlohmann::json summary = readJson(out / ("trial_0" + std::to_string(t)) / "summary.json");
    const nlohmann::json& head = summary["pipelines"]["fused"]["mountCorrections"][0];
    ASSERT_EQ(head["sensor"], "head");
    for (std::size_t i = 0; i < 3; ++i) components[i].push_back(head["rotation_deg"][i]);
  }
  Eigen::Vector3d median_deg;
  for (std::size_t i = 0; i < 3; ++i) {
    std::sort(components[i].begin(), components[i].end());
    median_deg[static_cast<Eigen::Index>(i)] = components[i][1];
  }
  const auto headRotation = [](const std::filesystem::path& file) {
    const nlohmann::json model = readJson(file);
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Zero();
    for (const nlohmann::json& sensor : model["sensors"]) {
      if (sensor["name"] != "head") continue;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) rotation(r, c) = sensor["rotation_sensor_to_link"][r][c];
      }
    }
    return rotation;
  };
  // The batch calibrated the session's model from its static capture; the mount rotation is
  // what the correction changes, and only by the median.
  const Eigen::AngleAxisd turn(headRotation(session / "model.json").transpose() *
                               headRotation(model));
  EXPECT_NEAR(turn.angle() * puttkin::kRadToDeg, median_deg.norm(), 1e-3);
  EXPECT_GT(median_deg.norm(), 0.1);  // the simulated head sits off its model mount

  // Without the fused pipeline: refused before any work, nothing written.
  const auto refusedOut = out / "refused";
  const ProcessResult refused =
      runCli(batch + refusedOut.string() + " --pipelines proposed --corrected-model " +
             (out / "other.json").string());
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_NE(refused.err.find("--corrected-model needs the fused"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(std::filesystem::exists(out / "other.json"));
  EXPECT_FALSE(std::filesystem::exists(refusedOut));
  std::filesystem::remove_all(session);
  std::filesystem::remove_all(out);
}

}  // namespace
