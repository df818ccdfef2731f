// The session file, and a simulated session written to disk and read back through the
// readers users' files go through.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/io/file_format.h"
#include "core/io/putter_model_json.h"
#include "core/io/read_error.h"
#include "core/io/text.h"
#include "core/session/session_file.h"
#include "core/sim/session_writer.h"
#include "tests/test_support.h"

namespace puttkin {
namespace {

TEST(SessionFile, RoundTripKeepsRelativePaths) {
  io::Session session;
  session.name = "lab day";
  session.folder = "/data/lab";
  session.modelFile = "/data/lab/model.json";
  session.staticCaptureFile = "static/capture.c3d";
  session.settingsFile = "/data/lab/lab.settings.json";
  session.trials.push_back(
      {"t1", {{"shaft", "/data/lab/t1/s.txt"}, {"head", "t1/h.txt"}}, "/elsewhere/m.csv", ""});
  const io::Session read = io::parseSession(io::formatSession(session), "s.json");
  EXPECT_EQ(read.name, "lab day");
  EXPECT_EQ(read.modelFile, "model.json");
  EXPECT_EQ(read.settingsFile, "lab.settings.json");
  EXPECT_EQ(read.trials.at(0).imuFiles.at("shaft"), "t1/s.txt");
  EXPECT_EQ(read.trials.at(0).markerFile, "/elsewhere/m.csv");  // outside the folder: absolute
  EXPECT_TRUE(read.trials.at(0).truthFile.empty());
}

TEST(SessionFile, PhaseBoundariesSetByHandRoundTrip) {
  io::Session session;
  session.modelFile = "m.json";
  session.trials.push_back({"t1", {{"head", "h.txt"}, {"shaft", "s.txt"}}, "", ""});
  session.trials.push_back(session.trials[0]);
  session.trials[0].phases.swingBegin_s = 2.25;
  session.trials[0].phases.impact_s = 3.5;
  const std::string text = io::formatSession(session);
  EXPECT_NE(text.find("\"swing_begin_s\": 2.25"), std::string::npos) << text;
  const io::Session read = io::parseSession(text, "s.json");
  EXPECT_EQ(read.trials[0].phases.swingBegin_s, 2.25);
  EXPECT_EQ(read.trials[0].phases.impact_s, 3.5);
  EXPECT_TRUE(std::isnan(read.trials[0].phases.top_s));
  EXPECT_TRUE(read.trials[1].phases.empty());
  // A trial without boundaries set by hand writes no "phases" key.
  EXPECT_EQ(text.find("\"phases\"", text.find("\"phases\"") + 1), std::string::npos) << text;
}

TEST(SessionFile, TheSettingsKeyIsOptional) {
  const io::Session read = io::parseSession(
      R"({"format": "puttkin-session/1", "model": "m.json", "trials": []})", "s.json");
  EXPECT_TRUE(read.settingsFile.empty());
  EXPECT_EQ(io::formatSession(read).find("settings"), std::string::npos);
}

TEST(SessionFile, BadFilesNameTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"[]", "expected a JSON object"},
      {R"({"format": "x"})", "format: expected 'puttkin-session/1', found \"x\""},
      {R"({"format": "puttkin-session/1", "trials": []})", "model: missing"},
      {R"({"format": "puttkin-session/1", "model": "m.json"})", "trials: expected an array"},
      {R"({"format": "puttkin-session/1", "model": "m", "trials": [{"name": "a", "imu": {"head": 3}}]})",
       "trials[0].imu.head: expected a string"},
      {R"({"format": "puttkin-session/1", "model": "m", "trials": [{"imu": {}}]})",
       "trials[0].name: missing"},
      {"{\"format\": ", "JSON parse error"},
      {R"({"format": "puttkin-session/1", "model": "m", "trials": [{"name": "a", "imu": {"head": "h"}, "phases": {"top": 1}}]})",
       "trials[0].phases.top: unknown key (expected address_begin_s, swing_begin_s, top_s, "
       "impact_s, swing_end_s or finish_end_s)"},
      {R"({"format": "puttkin-session/1", "model": "m", "trials": [{"name": "a", "imu": {"head": "h"}, "phases": {"top_s": "1"}}]})",
       "trials[0].phases.top_s: expected a number (s)"},
      {R"({"format": "puttkin-session/1", "model": "m", "trials": [{"name": "a", "imu": {"head": "h"}, "phases": []}]})",
       "trials[0].phases: expected an object"},
  };
  for (const auto& [text, reason] : cases) {
    try {
      io::parseSession(text, "bad.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const io::ReadError& error) {
      EXPECT_NE(error.reason().find(reason), std::string::npos) << error.what();
    }
  }
}

TEST(SimulatedSession, EveryWrittenFileReadsBackThroughTheReaders) {
  const auto folder = std::filesystem::temp_directory_path() / "puttkin_session_test";
  std::filesystem::remove_all(folder);
  const auto nominal = model::loadPutterModel(test::bundledPutterModelFile());
  sim::SessionSimulationSettings settings;
  settings.trials = 2;
  settings.seed = 9;
  settings.droppedPacketsPerTrial = 2;
  int progressCalls = 0;
  const auto result = sim::writeSimulatedSession(nominal, settings, folder, [&](int, int) {
    ++progressCalls;
    return true;
  });
  EXPECT_EQ(progressCalls, 2);
  const io::Session session = io::loadSession(result.sessionFile);
  ASSERT_EQ(session.trials.size(), 2u);
  EXPECT_NO_THROW(model::loadPutterModel(session.resolve(session.modelFile)));
  const MarkerRecording staticCapture =
      io::readMarkerFile(session.resolve(session.staticCaptureFile).string());
  EXPECT_EQ(staticCapture.markerCount(), 16u);
  for (const io::SessionTrial& trial : session.trials) {
    SCOPED_TRACE(trial.name);
    const auto truth =
        nlohmann::json::parse(io::readFileBytes(session.resolve(trial.truthFile).string()));
    std::vector<std::size_t> sizes;
    for (const auto& [sensor, file] : trial.imuFiles) {
      const ImuRecording imu = io::readImuFile(session.resolve(file).string());
      EXPECT_EQ(imu.provenance.format, "xsens-mt-manager");
      EXPECT_NEAR(imu.rate_hz, 100.0, 1e-6);
      sizes.push_back(imu.size());
      // The truth trajectory has one row per IMU sample.
      const auto csv = io::readFileBytes((session.resolve(trial.truthFile).parent_path() /
                                          truth["sensors"][sensor]["trajectory"].get<std::string>())
                                             .string());
      EXPECT_EQ(io::splitLines(csv).size(), imu.size() + 1);
      EXPECT_EQ(io::splitLines(csv).front().text,
                "time_s,qw,qx,qy,qz,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s");
      if (sensor == "head") {
        std::size_t dropped = 0;
        for (const PacketGap& gap : imu.gaps) dropped += gap.missingCount;
        EXPECT_GE(dropped, 1u);  // two drops may fall on one row
        EXPECT_LE(dropped, 2u);
      }
    }
    EXPECT_EQ(sizes.front(), sizes.back());  // dropped packets were filled on the same clock
    const MarkerRecording markers = io::readMarkerFile(session.resolve(trial.markerFile).string());
    EXPECT_EQ(markers.markerCount(), 16u);
    EXPECT_GT(truth["sync"]["offset_s"].get<double>(), 0.0);
  }
  std::filesystem::remove_all(folder);
}

TEST(SessionFile, AnUnknownKeyIsRefusedWithItsKeyPath) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"format": "puttkin-session/1", "model": "m", "trials": [], "setings": "s.json"})",
       "setings: unknown key (expected format, name, model, static_capture, settings or trials)"},
      {R"({"format": "puttkin-session/1", "model": "m", "trials": [{"name": "a", "imu": {"head": "h"}, "marker": "m.csv"}]})",
       "trials[0].marker: unknown key (expected name, imu, markers, truth or phases)"},
  };
  for (const auto& [text, reason] : cases) {
    try {
      io::parseSession(text, "bad.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const io::ReadError& error) {
      EXPECT_EQ(error.reason(), reason);
      EXPECT_EQ(error.file(), "bad.json");
    }
  }
}

TEST(SessionFile, ANumberBeyondTheDoublesNamesTheFileAndTheKey) {
  try {
    io::parseSession(
        R"({"format": "puttkin-session/1", "model": "m", "trials": [{"name": "a", "imu": {"head": "h"}, "phases": {"top_s": 1e999}}]})",
        "session.json");
    ADD_FAILURE() << "accepted";
  } catch (const io::ReadError& error) {
    EXPECT_EQ(error.file(), "session.json");
    EXPECT_EQ(error.reason(), "trials[0].phases.top_s: number out of range (1e999)");
  }
  const io::ReadError syntax =
      test::readErrorOf([] { io::parseSession("{\"format\": oops}", "session.json"); });
  EXPECT_EQ(syntax.byteOffset(), 11u) << "a syntax error keeps its byte offset";
}

TEST(SessionFile, AnOverflowNamesItsPlaceAfterEarlierArraysAndObjects) {
  // The index counts the elements before it, containers included.
  const std::pair<const char*, const char*> cases[] = {
      {R"({"format": "puttkin-session/1", "model": "m", "trials": [{"name": "a", "imu": {"head": "h"}}, {"name": "b", "imu": {"head": "h"}, "phases": {"top_s": 1, "impact_s": -1e999}}]})",
       "trials[1].phases.impact_s: number out of range (-1e999)"},
      {R"({"format": "puttkin-session/1", "model": "m", "trials": [[1, [2, 3]], [4, 1e400]]})",
       "trials[1][1]: number out of range (1e400)"},
      {"{\"name\": 1000000000000000000000000000000000000000000000000000000000000000000000000000000"
       "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
       "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
       "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
       "00000000000000000000000000000000000000}",
       "name: number out of range (1"},
      {"1e999", "(top level): number out of range (1e999)"},
  };
  for (const auto& [text, reason] : cases) {
    const io::ReadError error = test::readErrorOf([&] { io::parseSession(text, "session.json"); });
    EXPECT_EQ(error.file(), "session.json");
    EXPECT_EQ(error.reason().rfind(reason, 0), 0u) << error.reason();
  }
}

TEST(SessionFile, ALargeFileIsRefusedBeforeItIsParsed) {
  const auto path = std::filesystem::temp_directory_path() / "puttkin_large_session.json";
  {
    std::ofstream file(path, std::ios::binary);
    file << "{\"notes\": \"" << std::string(std::size_t{16} << 20, 'x') << "\"}";
  }
  const io::ReadError error = test::readErrorOf([&] { io::loadSession(path); });
  EXPECT_EQ(error.file(), path.string());
  EXPECT_NE(error.reason().find("larger than the 16777216-byte limit"), std::string::npos)
      << error.reason();
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace puttkin
