// puttkin-cli inspect, run as a separate process the way scripts run it.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_runner.h"
#include "tests/test_support.h"

namespace {

TEST(CliInspect, DescribesTheBundledImuSampleAsJson) {
  const ProcessResult result = runCli("inspect --json " + sample("trial_01/shaft_00B41000.txt"));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["schema"], "puttkin-inspect/1");
  EXPECT_EQ(json["format"], "xsens-mt-manager");
  EXPECT_EQ(json["kind"], "imu");
  EXPECT_NEAR(json["rate_hz"].get<double>(), 100.0, 1e-9);
  EXPECT_EQ(json["rate_source"], "SampleTimeFine");
  EXPECT_GT(json["samples"].get<int>(), 400);  // address, stroke and finish: over 4 s
  EXPECT_NEAR(json["duration_s"].get<double>(), (json["samples"].get<int>() - 1) / 100.0, 1e-9);
  EXPECT_EQ(json["dropped_packets"], 0);
  EXPECT_EQ(json["channels"], nlohmann::json({"accelerometer", "gyroscope"}));
}

TEST(CliInspect, DescribesTheBundledMarkerSampleAsText) {
  const ProcessResult result = runCli("inspect " + sample("trial_01/markers.csv"));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("vicon-nexus-csv"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("Putter:head_plate_1"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("rate:      100 Hz"), std::string::npos) << result.out;
}

TEST(CliInspect, MissingFileFailsWithTheReasonOnStderr) {
  const ProcessResult result = runCli("inspect /nonexistent/file.txt");
  EXPECT_NE(result.exitCode, 0);
  EXPECT_TRUE(result.out.empty());
  EXPECT_NE(result.err.find("/nonexistent/file.txt"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("cannot open"), std::string::npos) << result.err;
}

TEST(CliInspect, MalformedFileFailsNamingTheLine) {
  const auto path = std::filesystem::temp_directory_path() / "puttkin_cli_bad.txt";
  {
    std::ofstream out(path);
    out << "// Update Rate: "
           "100.0Hz\nPacketCounter\tAcc_X\tAcc_Y\tAcc_Z\n1\t0\t0\t9.81\n2\t0\tabc\t9.81\n";
  }
  const ProcessResult result = runCli("inspect " + path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find(":4:"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("'abc'"), std::string::npos) << result.err;
}

TEST(CliInspect, FileWithoutClockNeedsTheRateOption) {
  const auto file =
      puttkin::test::externalData("opensim-core/xsens/MT_01200454_000-000_00B40DE4.txt");
  PUTTKIN_REQUIRE_EXTERNAL(file);
  const ProcessResult without = runCli("inspect " + file.string());
  EXPECT_NE(without.exitCode, 0);
  EXPECT_NE(without.err.find("--rate"), std::string::npos) << without.err;
  const ProcessResult with = runCli("inspect --json --rate 100 " + file.string());
  ASSERT_EQ(with.exitCode, 0) << with.err;
  EXPECT_EQ(nlohmann::json::parse(with.out)["rate_source"], "user");
}

TEST(CliSimulate, WritesASessionAndRefusesBadArguments) {
  const auto folder = std::filesystem::temp_directory_path() / "puttkin_cli_simulate";
  std::filesystem::remove_all(folder);
  const ProcessResult result =
      runCli("simulate --trials 2 --seed 3 --c3d --out " + folder.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(std::filesystem::exists(folder / "session.json"));
  EXPECT_TRUE(std::filesystem::exists(folder / "trial_02" / "markers.c3d"));
  EXPECT_NE(result.err.find("simulated trial 2/2"), std::string::npos) << result.err;
  std::filesystem::remove_all(folder);
  EXPECT_EQ(runCli("simulate --trials 2").exitCode, 2);  // no --out
  EXPECT_EQ(runCli("simulate --trials 0 --out " + folder.string()).exitCode, 2);
}

// A session simulated into a folder named relative to the working directory names its files
// relative to its own folder, so it opens from anywhere (it used to repeat the folder's name).
TEST(CliSimulate, ARelativeOutputFolderGivesASessionThatOpensFromElsewhere) {
  const auto parent = std::filesystem::temp_directory_path() / "puttkin_cli_simulate_relative";
  std::filesystem::remove_all(parent);
  std::filesystem::create_directories(parent);
  const ProcessResult simulated = runCommand("cd " + parent.string() + " && " PUTTKIN_CLI_PATH,
                                             "simulate --trials 1 --out relative");
  ASSERT_EQ(simulated.exitCode, 0) << simulated.err;
  const auto session = parent / "relative" / "session.json";
  std::ifstream file(session);
  const nlohmann::json json = nlohmann::json::parse(file);
  EXPECT_EQ(json["model"], "model.json");
  EXPECT_EQ(json["trials"][0]["markers"], "trial_01/markers.csv");
  const ProcessResult analysed =
      runCli("batch " + session.string() + " --pipelines standard --out " +
             (parent / "analysis").string());
  EXPECT_EQ(analysed.exitCode, 0) << analysed.err;
  EXPECT_TRUE(std::filesystem::exists(parent / "analysis" / "trial_01" / "summary.json"));
  std::filesystem::remove_all(parent);
}

// --marker-gaps sets the mean number of occlusions per trial: none at 0, many more at 30.
TEST(CliSimulate, MarkerGapsOption) {
  const auto folder = std::filesystem::temp_directory_path() / "puttkin_cli_simulate_gaps";
  const auto occludedFrames = [&](const std::string& gaps) {
    std::filesystem::remove_all(folder);
    const ProcessResult simulated =
        runCli("simulate --trials 1 --seed 4 --marker-gaps " + gaps + " --out " + folder.string());
    EXPECT_EQ(simulated.exitCode, 0) << simulated.err;
    const ProcessResult inspected =
        runCli("inspect --json " + (folder / "trial_01" / "markers.csv").string());
    EXPECT_EQ(inspected.exitCode, 0) << inspected.err;
    return nlohmann::json::parse(inspected.out)["gaps"].get<int>();
  };
  EXPECT_EQ(occludedFrames("0"), 0);
  // 30 occlusions of 3-35 frames each (100 Hz): hundreds of marker-frames.
  EXPECT_GT(occludedFrames("30"), 150);
  EXPECT_EQ(runCli("simulate --marker-gaps -1 --out " + folder.string()).exitCode, 2);
  EXPECT_EQ(runCli("simulate --marker-noise -0.1 --out " + folder.string()).exitCode, 2);
  std::filesystem::remove_all(folder);
}

TEST(CliInspect, UsageErrorsExitWithTwo) {
  EXPECT_EQ(runCli("inspect").exitCode, 2);
  EXPECT_EQ(runCli("inspect --rate fast x.txt").exitCode, 2);
  EXPECT_EQ(runCli("no-such-command").exitCode, 2);
  EXPECT_EQ(runCli("--version").exitCode, 0);
}

}  // namespace
