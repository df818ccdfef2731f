// The analysis settings file: round trips, partial files, and every kind of bad file naming
// its key.

#include "core/session/settings_file.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/read_error.h"
#include "tests/test_support.h"

namespace {

namespace fs = std::filesystem;
namespace io = puttkin::io;
namespace analysis = puttkin::analysis;
using puttkin::estimation::GyroIntegration;
using puttkin::validation::ReferenceMode;
using Json = nlohmann::ordered_json;

std::string contentOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Every field of the two settings equal, exactly (the file keeps every double).
void expectSameSettings(const analysis::AnalysisSettings& actual,
                        const analysis::AnalysisSettings& expected) {
#define PUTTKIN_EXPECT_SAME(field) EXPECT_EQ(actual.field, expected.field) << #field
  PUTTKIN_EXPECT_SAME(estimation.phases.rateSmoothingWindow_s);
  PUTTKIN_EXPECT_SAME(estimation.phases.staticRateThreshold_rad_s);
  PUTTKIN_EXPECT_SAME(estimation.phases.staticMargin_s);
  PUTTKIN_EXPECT_SAME(estimation.phases.minimumStaticDuration_s);
  PUTTKIN_EXPECT_SAME(estimation.phases.minimumSwingRate_rad_s);
  PUTTKIN_EXPECT_SAME(estimation.phases.impactSearchHalfWidth_s);
  PUTTKIN_EXPECT_SAME(estimation.phases.impactOnsetFraction);
  PUTTKIN_EXPECT_SAME(estimation.phases.impactOnsetLookback_s);
  PUTTKIN_EXPECT_SAME(estimation.gyroIntegration);
  PUTTKIN_EXPECT_SAME(estimation.standardBeta_rad_s);
  PUTTKIN_EXPECT_SAME(estimation.startBeta_rad_s);
  PUTTKIN_EXPECT_SAME(estimation.bounds.beta_rad_s.lower);
  PUTTKIN_EXPECT_SAME(estimation.bounds.beta_rad_s.upper);
  PUTTKIN_EXPECT_SAME(estimation.bounds.gyroBias_rad_s.lower);
  PUTTKIN_EXPECT_SAME(estimation.bounds.gyroBias_rad_s.upper);
  PUTTKIN_EXPECT_SAME(estimation.bounds.accBias_m_s2.lower);
  PUTTKIN_EXPECT_SAME(estimation.bounds.accBias_m_s2.upper);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.gravityNorm_m_s2.enabled);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.gravityNorm_m_s2.lower);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.gravityNorm_m_s2.upper);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.meanAcceleration_m_s2.enabled);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.meanAcceleration_m_s2.tolerance);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.meanVelocity_m_s.enabled);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.meanVelocity_m_s.tolerance);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.speed_m_s.enabled);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.speed_m_s.lower);
  PUTTKIN_EXPECT_SAME(estimation.staticPhases.speed_m_s.upper);
  PUTTKIN_EXPECT_SAME(estimation.swing.height_m.enabled);
  PUTTKIN_EXPECT_SAME(estimation.swing.height_m.lower);
  PUTTKIN_EXPECT_SAME(estimation.swing.height_m.upper);
  PUTTKIN_EXPECT_SAME(estimation.swing.sensor);
  PUTTKIN_EXPECT_SAME(estimation.objective.relativeOrientationSigma_deg);
  PUTTKIN_EXPECT_SAME(estimation.objective.gyroBiasPriorSigma_rad_s);
  PUTTKIN_EXPECT_SAME(estimation.objective.accBiasPriorSigma_m_s2);
  PUTTKIN_EXPECT_SAME(estimation.optimiser.maxEvaluations);
  PUTTKIN_EXPECT_SAME(estimation.optimiser.parameterTolerance);
  PUTTKIN_EXPECT_SAME(estimation.optimiser.relativeObjectiveTolerance);
  PUTTKIN_EXPECT_SAME(estimation.optimiser.feasibilityTolerance);
  PUTTKIN_EXPECT_SAME(estimation.optimiser.violationPenalty);
  PUTTKIN_EXPECT_SAME(estimation.optimiser.constraintBlock_s);
  PUTTKIN_EXPECT_SAME(estimation.fused.gyroNoiseDensity_rad_s_rtHz);
  PUTTKIN_EXPECT_SAME(estimation.fused.accNoiseDensity_m_s2_rtHz);
  PUTTKIN_EXPECT_SAME(estimation.fused.gyroScaleError);
  PUTTKIN_EXPECT_SAME(estimation.fused.accScaleError);
  PUTTKIN_EXPECT_SAME(estimation.fused.axisAlignmentSigma_rad);
  PUTTKIN_EXPECT_SAME(estimation.fused.staticVelocitySigma_m_s);
  PUTTKIN_EXPECT_SAME(estimation.fused.staticRateSigma_rad_s);
  PUTTKIN_EXPECT_SAME(estimation.fused.accBiasPriorSigma_m_s2);
  PUTTKIN_EXPECT_SAME(estimation.fused.mountRotationPriorSigma_rad);
  PUTTKIN_EXPECT_SAME(estimation.fused.leverArmPriorSigma_m);
  PUTTKIN_EXPECT_SAME(estimation.fused.heightBandSigma_m);
  PUTTKIN_EXPECT_SAME(estimation.fused.impactWindow_s);
  PUTTKIN_EXPECT_SAME(estimation.fused.impactHuberScale);
  PUTTKIN_EXPECT_SAME(estimation.fused.maxIterations);
  PUTTKIN_EXPECT_SAME(estimation.fused.functionTolerance);
  PUTTKIN_EXPECT_SAME(validation.reference.mode);
  PUTTKIN_EXPECT_SAME(validation.reference.maxFitRms_m);
  PUTTKIN_EXPECT_SAME(validation.reference.minMarkers);
  PUTTKIN_EXPECT_SAME(validation.reference.lowPassCutoff_hz);
  PUTTKIN_EXPECT_SAME(validation.sync.minOffset_s);
  PUTTKIN_EXPECT_SAME(validation.sync.maxOffset_s);
  PUTTKIN_EXPECT_SAME(validation.sync.minOverlap_s);
  PUTTKIN_EXPECT_SAME(validation.sync.minOverlapFraction);
  PUTTKIN_EXPECT_SAME(validation.sync.minSpeedStd_rad_s);
  PUTTKIN_EXPECT_SAME(validation.sync.minPeakSeparation_s);
  PUTTKIN_EXPECT_SAME(validation.sync.minPeakMargin);
  PUTTKIN_EXPECT_SAME(validation.resample.maxGap_s);
  PUTTKIN_EXPECT_SAME(validation.syncSpeedBaseline_s);
  PUTTKIN_EXPECT_SAME(metrics.restSpeed_m_s);
  PUTTKIN_EXPECT_SAME(metrics.movingSpeed_m_s);
  PUTTKIN_EXPECT_SAME(metrics.restNoiseMargin);
  PUTTKIN_EXPECT_SAME(metrics.quietRestSpeed_m_s);
  PUTTKIN_EXPECT_SAME(metrics.stopFitSamples);
  PUTTKIN_EXPECT_SAME(metrics.noisySpeedMargin);
  PUTTKIN_EXPECT_SAME(metrics.noisyDisplacementMargin);
  PUTTKIN_EXPECT_SAME(metrics.noisyRestDisplacement_m);
  PUTTKIN_EXPECT_SAME(metrics.impactLookback_samples);
  PUTTKIN_EXPECT_SAME(metrics.impactFitSamples);
  PUTTKIN_EXPECT_SAME(metrics.referenceImpactLookback_samples);
  PUTTKIN_EXPECT_SAME(metrics.referenceImpactFitSamples);
#undef PUTTKIN_EXPECT_SAME
}

/// Keys the file holds: "format" and one leaf per field expectSameSettings() compares. A new
/// field must be added there and in changedSettings() (docs/SETTINGS.md's key tables follow
/// from the schema).
constexpr std::size_t kLeafCount = 81;

/// Valid settings with every field away from its default (values that need many digits
/// where a double can hold them).
analysis::AnalysisSettings changedSettings() {
  analysis::AnalysisSettings s;
  auto& phases = s.estimation.phases;
  phases.rateSmoothingWindow_s = 0.12;
  phases.staticRateThreshold_rad_s = 0.06;
  phases.staticMargin_s = 0.25;
  phases.minimumStaticDuration_s = 1.5;
  phases.minimumSwingRate_rad_s = 0.3;
  phases.impactSearchHalfWidth_s = 0.08;
  phases.impactOnsetFraction = 0.6;
  phases.impactOnsetLookback_s = 0.03;
  s.estimation.gyroIntegration = GyroIntegration::LatestSample;
  s.estimation.standardBeta_rad_s = 1.0 / 3.0;
  s.estimation.startBeta_rad_s = 0.07;
  s.estimation.bounds.beta_rad_s = {0.01, 0.4};
  s.estimation.bounds.gyroBias_rad_s = {-0.04, 0.03};
  s.estimation.bounds.accBias_m_s2 = {-0.1, 0.15};
  s.estimation.staticPhases.gravityNorm_m_s2 = {false, 9.79, 9.83};
  s.estimation.staticPhases.meanAcceleration_m_s2 = {false, 0.02};
  s.estimation.staticPhases.meanVelocity_m_s = {false, 0.002};
  s.estimation.staticPhases.speed_m_s = {false, 0.001, 0.006};
  s.estimation.swing.height_m = {false, 0.01, 0.12};
  s.estimation.swing.sensor = "shaft";
  s.estimation.objective.relativeOrientationSigma_deg = 0.2345678901234567;
  s.estimation.objective.gyroBiasPriorSigma_rad_s = 0.0;  // the prior off
  s.estimation.objective.accBiasPriorSigma_m_s2 = 0.08;
  s.estimation.optimiser.maxEvaluations = 200;
  s.estimation.optimiser.parameterTolerance = 1e-7;
  s.estimation.optimiser.relativeObjectiveTolerance = 1e-10;
  s.estimation.optimiser.feasibilityTolerance = 2e-3;
  s.estimation.optimiser.violationPenalty = 3.0;
  s.estimation.optimiser.constraintBlock_s = 0.05;
  s.estimation.fused.gyroNoiseDensity_rad_s_rtHz = 3e-4;
  s.estimation.fused.accNoiseDensity_m_s2_rtHz = 0.0025;
  s.estimation.fused.gyroScaleError = 0.0;
  s.estimation.fused.accScaleError = 0.003;
  s.estimation.fused.axisAlignmentSigma_rad = 0.0035;
  s.estimation.fused.staticVelocitySigma_m_s = 0.004;
  s.estimation.fused.staticRateSigma_rad_s = 0.006;
  s.estimation.fused.accBiasPriorSigma_m_s2 = 0.04;
  s.estimation.fused.mountRotationPriorSigma_rad = 0.035;
  s.estimation.fused.leverArmPriorSigma_m = 0.004;
  s.estimation.fused.heightBandSigma_m = 0.02;
  s.estimation.fused.impactWindow_s = 0.08;
  s.estimation.fused.impactHuberScale = 2.5;
  s.estimation.fused.maxIterations = 80;
  s.estimation.fused.functionTolerance = 1e-8;
  s.validation.reference.mode = ReferenceMode::PlateOnly;
  s.validation.reference.maxFitRms_m = 0.0031234567890123;
  s.validation.reference.minMarkers = 4;
  s.validation.reference.lowPassCutoff_hz = 8.5;
  s.validation.sync.minOffset_s = -1.5;
  s.validation.sync.maxOffset_s = 4.0;
  s.validation.sync.minOverlap_s = 1.5;
  s.validation.sync.minOverlapFraction = 0.6;
  s.validation.sync.minSpeedStd_rad_s = 0.02;
  s.validation.sync.minPeakSeparation_s = 0.2;
  s.validation.sync.minPeakMargin = 0.1;
  s.validation.resample.maxGap_s = 0.06;
  s.validation.syncSpeedBaseline_s = 0.06;
  s.metrics.restSpeed_m_s = 0.02;
  s.metrics.movingSpeed_m_s = 0.05;
  s.metrics.restNoiseMargin = 20.0;
  s.metrics.quietRestSpeed_m_s = 0.002;
  s.metrics.stopFitSamples = 6;
  s.metrics.noisySpeedMargin = 4.0;
  s.metrics.noisyDisplacementMargin = 6.0;
  s.metrics.noisyRestDisplacement_m = 0.002;
  s.metrics.impactLookback_samples = 2;
  s.metrics.impactFitSamples = 10;
  s.metrics.referenceImpactLookback_samples = 3;
  s.metrics.referenceImpactFitSamples = 12;
  return s;
}

/// Every leaf of a JSON tree by its key path.
void collectLeaves(const Json& value, const std::string& path, std::map<std::string, Json>& out) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      collectLeaves(it.value(), path.empty() ? it.key() : path + "." + it.key(), out);
    }
  } else {
    out[path] = value;
  }
}

/// A settings file of the format line and `body`'s keys.
std::string fileWith(const Json& body) {
  Json file = {{"format", io::kSettingsFormat}};
  for (auto it = body.begin(); it != body.end(); ++it) file[it.key()] = it.value();
  return file.dump(2);
}

/// The reason of the ReadError parsing `text` throws.
std::string reasonOf(const std::string& text) {
  return puttkin::test::readErrorOf([&] { io::parseSettings(text, "bad.json"); }).reason();
}

struct BadCase {
  const char* description;
  Json body;                   ///< the file's keys besides "format"
  const char* expectedReason;  ///< the reason starts with this
};

void expectReasons(const std::vector<BadCase>& cases) {
  for (const BadCase& test : cases) {
    const std::string text = fileWith(test.body);
    try {
      io::parseSettings(text, "bad.json");
      ADD_FAILURE() << test.description << ": accepted\n" << text;
    } catch (const io::ReadError& error) {
      EXPECT_EQ(error.reason().rfind(test.expectedReason, 0), 0u)
          << test.description << ": " << error.reason();
      EXPECT_EQ(error.file(), "bad.json");
    }
  }
}

/// A fresh folder under the temporary folder, removed at the end of the scope.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("puttkin_settings_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const fs::path& path() const { return path_; }
  std::size_t entries() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(path_), fs::directory_iterator()));
  }

 private:
  fs::path path_;
};

}  // namespace

TEST(SettingsFile, DefaultsRoundTripFieldByField) {
  const analysis::AnalysisSettings defaults;
  const std::string text = io::formatSettings(defaults);
  expectSameSettings(io::parseSettings(text, "defaults.json"), defaults);
  EXPECT_EQ(io::formatSettings(io::parseSettings(text)), text) << "formatting is stable";

  const Json json = Json::parse(text);
  EXPECT_EQ(json.begin().key(), "format");
  EXPECT_EQ(json["format"], "puttkin-settings/1");
  EXPECT_EQ(json["estimation"]["gyroIntegration"], "interval-mean");
  EXPECT_EQ(json["validation"]["reference"]["mode"], "plate-then-whole-putter");
  EXPECT_EQ(json["estimation"]["bounds"]["beta_rad_s"], Json({{"lower", 0.0}, {"upper", 0.5}}));
  EXPECT_TRUE(json["estimation"]["optimiser"]["maxEvaluations"].is_number_integer());
  std::vector<std::string> estimationKeys;
  for (auto it = json["estimation"].begin(); it != json["estimation"].end(); ++it) {
    estimationKeys.push_back(it.key());
  }
  EXPECT_EQ(estimationKeys,
            (std::vector<std::string>{"phases", "gyroIntegration", "standardBeta_rad_s",
                                      "startBeta_rad_s", "bounds", "staticPhases", "swing",
                                      "objective", "optimiser", "fused"}))
      << "the order of PipelineSettings";
  EXPECT_EQ(json["estimation"]["startBeta_rad_s"], 0.0);
  EXPECT_EQ(json["estimation"]["objective"], Json({{"relativeOrientationSigma_deg", 0.1},
                                                   {"gyroBiasPriorSigma_rad_s", 0.001},
                                                   {"accBiasPriorSigma_m_s2", 0.05}}));
  EXPECT_EQ(json["estimation"]["optimiser"]["parameterTolerance"], 1e-3);
  EXPECT_EQ(json["estimation"]["optimiser"]["relativeObjectiveTolerance"], 1e-5);
  EXPECT_EQ(json["estimation"]["optimiser"]["violationPenalty"], 1.0);
  EXPECT_EQ(json["validation"]["syncSpeedBaseline_s"], 0.1);
  EXPECT_NE(text.find("\n  \"estimation\": {\n    \"phases\": {\n"), std::string::npos)
      << "2-space indent:\n"
      << text;
}

TEST(SettingsFile, AChangedValueInEverySectionRoundTrips) {
  const analysis::AnalysisSettings changed = changedSettings();
  const std::string text = io::formatSettings(changed);
  expectSameSettings(io::parseSettings(text), changed);

  // changedSettings() really changes every field the file holds.
  std::map<std::string, Json> changedLeaves;
  std::map<std::string, Json> defaultLeaves;
  collectLeaves(Json::parse(text), "", changedLeaves);
  collectLeaves(Json::parse(io::formatSettings({})), "", defaultLeaves);
  ASSERT_EQ(changedLeaves.size(), defaultLeaves.size());
  EXPECT_EQ(defaultLeaves.size(), kLeafCount);
  for (const auto& [path, value] : defaultLeaves) {
    ASSERT_EQ(changedLeaves.count(path), 1u) << path;
    if (path != "format") {
      EXPECT_NE(changedLeaves[path], value) << path << " is not changed";
    }
  }
  EXPECT_EQ(changedLeaves["estimation.gyroIntegration"], "latest-sample");
  EXPECT_EQ(changedLeaves["validation.reference.mode"], "plate-only");
}

TEST(SettingsFile, TheObjectiveSectionAndTheNewFieldsRoundTrip) {
  analysis::AnalysisSettings expected;
  expected.estimation.objective.relativeOrientationSigma_deg = 0.05;
  expected.estimation.objective.gyroBiasPriorSigma_rad_s = 0.0;
  expected.estimation.objective.accBiasPriorSigma_m_s2 = 1.0 / 7.0;
  expected.estimation.startBeta_rad_s = 0.025;
  expected.estimation.optimiser.violationPenalty = 0.3;

  const std::string text = io::formatSettings(expected);
  expectSameSettings(io::parseSettings(text), expected);
  const Json json = Json::parse(text);
  EXPECT_EQ(json["estimation"]["objective"]["accBiasPriorSigma_m_s2"].get<double>(), 1.0 / 7.0);
  EXPECT_EQ(json["estimation"]["objective"]["gyroBiasPriorSigma_rad_s"], 0.0);
  EXPECT_EQ(json["estimation"]["optimiser"]["violationPenalty"], 0.3);

  // The same from a partial file: the rest keeps its defaults.
  const std::string partial = fileWith({{"estimation",
                                         {{"startBeta_rad_s", 0.025},
                                          {"objective",
                                           {{"relativeOrientationSigma_deg", 0.05},
                                            {"gyroBiasPriorSigma_rad_s", 0},
                                            {"accBiasPriorSigma_m_s2", 1.0 / 7.0}}},
                                          {"optimiser", {{"violationPenalty", 0.3}}}}}});
  expectSameSettings(io::parseSettings(partial), expected);

  // One key of the section alone.
  analysis::AnalysisSettings sigmaOnly;
  sigmaOnly.estimation.objective.relativeOrientationSigma_deg = 0.5;
  expectSameSettings(
      io::parseSettings(
          fileWith({{"estimation", {{"objective", {{"relativeOrientationSigma_deg", 0.5}}}}}})),
      sigmaOnly);

  // A start outside the beta bounds is clipped by the pipelines, not refused.
  const std::string highStart = fileWith({{"estimation", {{"startBeta_rad_s", 0.9}}}});
  EXPECT_EQ(io::parseSettings(highStart).estimation.startBeta_rad_s, 0.9);
}

TEST(SettingsFile, EveryReferenceModeAndGyroIntegrationRoundTrips) {
  for (ReferenceMode mode : {ReferenceMode::PlateOnly, ReferenceMode::WholePutterOnly,
                             ReferenceMode::PlateThenWholePutter}) {
    analysis::AnalysisSettings settings;
    settings.validation.reference.mode = mode;
    EXPECT_EQ(io::parseSettings(io::formatSettings(settings)).validation.reference.mode, mode);
  }
  for (GyroIntegration integration :
       {GyroIntegration::LatestSample, GyroIntegration::IntervalMean}) {
    analysis::AnalysisSettings settings;
    settings.estimation.gyroIntegration = integration;
    EXPECT_EQ(io::parseSettings(io::formatSettings(settings)).estimation.gyroIntegration,
              integration);
  }
  const std::string text =
      fileWith({{"validation", {{"reference", {{"mode", "whole-putter-only"}}}}}});
  EXPECT_EQ(io::parseSettings(text).validation.reference.mode, ReferenceMode::WholePutterOnly);
}

TEST(SettingsFile, APartialFileKeepsTheDefaults) {
  const analysis::AnalysisSettings defaults;
  analysis::AnalysisSettings expected;
  expected.estimation.bounds.beta_rad_s.upper = 0.3;
  const std::string betaOnly = R"({
    "format": "puttkin-settings/1",
    "estimation": {"bounds": {"beta_rad_s": {"upper": 0.3}}}
  })";
  expectSameSettings(io::parseSettings(betaOnly), expected);

  expectSameSettings(io::parseSettings(R"({"format": "puttkin-settings/1"})"), defaults);
  expectSameSettings(
      io::parseSettings(R"({"format": "puttkin-settings/1", "estimation": {}, "validation": {}})"),
      defaults);

  expected = defaults;
  expected.estimation.staticPhases.speed_m_s.enabled = false;
  expected.validation.sync.maxOffset_s = 10;
  expectSameSettings(io::parseSettings(fileWith({
                         {"validation", {{"sync", {{"maxOffset_s", 10}}}}},
                         {"estimation", {{"staticPhases", {{"speed_m_s", {{"enabled", false}}}}}}},
                     })),
                     expected);
}

TEST(SettingsFile, AnUnknownKeyIsAnErrorNamingIt) {
  expectReasons({
      {"typo at the top",
       {{"estimaton", Json::object()}},
       "estimaton: unknown key (expected format, estimation, validation or metrics)"},
      {"typo in a range",
       {{"estimation", {{"bounds", {{"beta_rad_s", {{"uper", 0.3}}}}}}}},
       "estimation.bounds.beta_rad_s.uper: unknown key (expected lower or upper)"},
      {"typo in a section",
       {{"estimation", {{"bounds", Json::object()}, {"standardBeta", 0.1}}}},
       "estimation.standardBeta: unknown key"},
      {"unit left off",
       {{"validation", {{"sync", {{"minOffset", -1}}}}}},
       "validation.sync.minOffset: unknown key"},
      {"typo in the objective",
       {{"estimation", {{"objective", {{"relativeOrientationSigma_rad", 0.1}}}}}},
       "estimation.objective.relativeOrientationSigma_rad: unknown key (expected "
       "relativeOrientationSigma_deg, gyroBiasPriorSigma_rad_s or accBiasPriorSigma_m_s2)"},
      {"penalty misspelt",
       {{"estimation", {{"optimiser", {{"violationPenalties", 1}}}}}},
       "estimation.optimiser.violationPenalties: unknown key (expected maxEvaluations, "
       "parameterTolerance, relativeObjectiveTolerance, feasibilityTolerance, "
       "violationPenalty or constraintBlock_s)"},
      {"tolerance key on a band",
       {{"estimation", {{"staticPhases", {{"speed_m_s", {{"tolerance", 0.1}}}}}}}},
       "estimation.staticPhases.speed_m_s.tolerance: unknown key (expected enabled, lower or "
       "upper)"},
  });
}

TEST(SettingsFile, AWrongTypeNamesTheKey) {
  expectReasons({
      {"text for a number",
       {{"estimation", {{"bounds", {{"beta_rad_s", {{"lower", "0"}}}}}}}},
       "estimation.bounds.beta_rad_s.lower: expected a number"},
      {"null for a number",
       {{"validation", {{"syncSpeedBaseline_s", nullptr}}}},
       "validation.syncSpeedBaseline_s: expected a number"},
      {"fraction for an integer",
       {{"estimation", {{"optimiser", {{"maxEvaluations", 150.5}}}}}},
       "estimation.optimiser.maxEvaluations: expected an integer"},
      {"integer written as a double",
       {{"validation", {{"reference", {{"minMarkers", 4.0}}}}}},
       "validation.reference.minMarkers: expected an integer"},
      {"integer too large",
       {{"estimation", {{"optimiser", {{"maxEvaluations", std::int64_t{10000000000}}}}}}},
       "estimation.optimiser.maxEvaluations: expected an integer from -2147483648 to 2147483647"},
      {"negative count",
       {{"validation", {{"reference", {{"minMarkers", -3}}}}}},
       "validation.reference.minMarkers: expected an integer >= 0"},
      {"number for a flag",
       {{"estimation", {{"staticPhases", {{"gravityNorm_m_s2", {{"enabled", 1}}}}}}}},
       "estimation.staticPhases.gravityNorm_m_s2.enabled: expected true or false"},
      {"number for a name",
       {{"estimation", {{"swing", {{"sensor", 2}}}}}},
       "estimation.swing.sensor: expected a string"},
      {"unknown enum value",
       {{"estimation", {{"gyroIntegration", "trapezoid"}}}},
       "estimation.gyroIntegration: expected \"interval-mean\" or \"latest-sample\", found "
       "\"trapezoid\""},
      {"enum in the C++ spelling",
       {{"validation", {{"reference", {{"mode", "PlateOnly"}}}}}},
       "validation.reference.mode: expected \"plate-only\", \"whole-putter-only\" or "
       "\"plate-then-whole-putter\", found \"PlateOnly\""},
      {"number for an enum",
       {{"estimation", {{"gyroIntegration", 1}}}},
       "estimation.gyroIntegration: expected \"interval-mean\" or \"latest-sample\", found 1"},
      {"number for a section", {{"validation", 3}}, "validation: expected an object"},
      {"number for the objective",
       {{"estimation", {{"objective", 0.1}}}},
       "estimation.objective: expected an object"},
      {"text for a sigma",
       {{"estimation", {{"objective", {{"gyroBiasPriorSigma_rad_s", "0.001"}}}}}},
       "estimation.objective.gyroBiasPriorSigma_rad_s: expected a number"},
      {"flag for the penalty",
       {{"estimation", {{"optimiser", {{"violationPenalty", true}}}}}},
       "estimation.optimiser.violationPenalty: expected a number"},
      {"array for a range",
       {{"estimation", {{"bounds", {{"beta_rad_s", {0.0, 0.5}}}}}}},
       "estimation.bounds.beta_rad_s: expected an object"},
  });
  EXPECT_EQ(reasonOf("[1, 2]"), "(top level): expected a JSON object");
  EXPECT_EQ(
      reasonOf(R"({"format": "puttkin-settings/1", "estimation": {"standardBeta_rad_s": 1e999}})"),
      "estimation.standardBeta_rad_s: number out of range (1e999)")
      << "a number past the doubles is refused by the JSON reader, naming its key";
}

TEST(SettingsFile, ASyntaxErrorGivesTheByteOffset) {
  const io::ReadError error =
      puttkin::test::readErrorOf([] { io::parseSettings("{\"format\": oops}", "bad.json"); });
  EXPECT_EQ(error.byteOffset(), 11u) << "the 'o' of oops, counted from 0";
  EXPECT_EQ(error.file(), "bad.json");
  EXPECT_EQ(error.reason().rfind("JSON parse error", 0), 0u) << error.reason();

  const std::string text = io::formatSettings({});
  const std::string truncated = text.substr(0, text.size() / 2);
  const io::ReadError cut = puttkin::test::readErrorOf([&] { io::parseSettings(truncated); });
  EXPECT_LE(cut.byteOffset(), truncated.size());
  EXPECT_GT(cut.byteOffset(), truncated.size() - 100);
  EXPECT_NE(puttkin::test::readErrorOf([] { io::parseSettings(""); }).byteOffset(),
            io::ReadError::kNoOffset);
}

TEST(SettingsFile, AWrongFormatStringIsRefused) {
  EXPECT_EQ(reasonOf(R"({"format": "puttkin-settings/2"})"),
            "format: expected 'puttkin-settings/1', found \"puttkin-settings/2\"");
  EXPECT_EQ(reasonOf(R"({"format": "putter-model/1"})"),
            "format: expected 'puttkin-settings/1', found \"putter-model/1\"");
  EXPECT_EQ(reasonOf(R"({"format": 1})"), "format: expected 'puttkin-settings/1', found 1");
  EXPECT_EQ(reasonOf(R"({"estimation": {}})"), "format: missing");
}

TEST(SettingsFile, LowerAboveUpperIsRejected) {
  expectReasons({
      {"beta range",
       {{"estimation", {{"bounds", {{"beta_rad_s", {{"lower", 0.6}, {"upper", 0.5}}}}}}}},
       "estimation.bounds.beta_rad_s: lower 0.6 is above upper 0.5"},
      {"partial range above the default upper",
       {{"estimation", {{"bounds", {{"accBias_m_s2", {{"lower", 0.3}}}}}}}},
       "estimation.bounds.accBias_m_s2: lower 0.3 is above upper 0.2"},
      {"band constraint",
       {{"estimation",
         {{"staticPhases", {{"gravityNorm_m_s2", {{"lower", 9.83}, {"upper", 9.79}}}}}}}},
       "estimation.staticPhases.gravityNorm_m_s2: lower 9.83 is above upper 9.79"},
      {"swing band",
       {{"estimation", {{"swing", {{"height_m", {{"upper", -0.1}}}}}}}},
       "estimation.swing.height_m: lower 0.0 is above upper -0.1"},
      {"empty offset range",
       {{"validation", {{"sync", {{"minOffset_s", 3.0}, {"maxOffset_s", 3.0}}}}}},
       "validation.sync.minOffset_s: must be below maxOffset_s (3.0), found 3.0"},
  });
}

TEST(SettingsFile, ValuesOutsideTheirDocumentedRangesNameTheKey) {
  expectReasons({
      {"too few markers",
       {{"validation", {{"reference", {{"minMarkers", 2}}}}}},
       "validation.reference.minMarkers: must be at least 3, found 2"},
      {"zero fit RMS",
       {{"validation", {{"reference", {{"maxFitRms_m", 0}}}}}},
       "validation.reference.maxFitRms_m: must be > 0, found 0.0"},
      {"negative low-pass cutoff",
       {{"validation", {{"reference", {{"lowPassCutoff_hz", -12}}}}}},
       "validation.reference.lowPassCutoff_hz: must be >= 0, found -12.0"},
      {"zero gap",
       {{"validation", {{"resample", {{"maxGap_s", 0.0}}}}}},
       "validation.resample.maxGap_s: must be > 0, found 0.0"},
      {"negative baseline",
       {{"validation", {{"syncSpeedBaseline_s", -0.04}}}},
       "validation.syncSpeedBaseline_s: must be > 0, found -0.04"},
      {"fraction above 1",
       {{"validation", {{"sync", {{"minOverlapFraction", 1.5}}}}}},
       "validation.sync.minOverlapFraction: must lie in [0, 1], found 1.5"},
      {"negative overlap",
       {{"validation", {{"sync", {{"minOverlap_s", -1}}}}}},
       "validation.sync.minOverlap_s: must be >= 0, found -1.0"},
      {"negative margin",
       {{"validation", {{"sync", {{"minPeakMargin", -0.01}}}}}},
       "validation.sync.minPeakMargin: must be >= 0, found -0.01"},
      {"zero smoothing",
       {{"estimation", {{"phases", {{"rateSmoothingWindow_s", 0}}}}}},
       "estimation.phases.rateSmoothingWindow_s: must be > 0, found 0.0"},
      {"swing rate below the static threshold",
       {{"estimation", {{"phases", {{"minimumSwingRate_rad_s", 0.04}}}}}},
       "estimation.phases.minimumSwingRate_rad_s: must exceed staticRateThreshold_rad_s (0.05), "
       "found 0.04"},
      {"onset fraction 0",
       {{"estimation", {{"phases", {{"impactOnsetFraction", 0}}}}}},
       "estimation.phases.impactOnsetFraction: must lie in (0, 1], found 0.0"},
      {"no evaluations",
       {{"estimation", {{"optimiser", {{"maxEvaluations", 0}}}}}},
       "estimation.optimiser.maxEvaluations: must be > 0, found 0"},
      {"negative tolerance",
       {{"estimation", {{"staticPhases", {{"meanVelocity_m_s", {{"tolerance", -0.001}}}}}}}},
       "estimation.staticPhases.meanVelocity_m_s.tolerance: must be > 0, found -0.001"},
      {"zero tolerance",
       {{"estimation", {{"staticPhases", {{"meanAcceleration_m_s2", {{"tolerance", 0}}}}}}}},
       "estimation.staticPhases.meanAcceleration_m_s2.tolerance: must be > 0, found 0.0"},
      {"negative standard beta",
       {{"estimation", {{"standardBeta_rad_s", -0.1}}}},
       "estimation.standardBeta_rad_s: must be >= 0, found -0.1"},
      {"negative start beta",
       {{"estimation", {{"startBeta_rad_s", -0.01}}}},
       "estimation.startBeta_rad_s: must be >= 0, found -0.01"},
      {"zero orientation sigma",
       {{"estimation", {{"objective", {{"relativeOrientationSigma_deg", 0}}}}}},
       "estimation.objective.relativeOrientationSigma_deg: must be > 0, found 0.0"},
      {"negative orientation sigma",
       {{"estimation", {{"objective", {{"relativeOrientationSigma_deg", -0.1}}}}}},
       "estimation.objective.relativeOrientationSigma_deg: must be > 0, found -0.1"},
      {"negative gyro prior",
       {{"estimation", {{"objective", {{"gyroBiasPriorSigma_rad_s", -0.001}}}}}},
       "estimation.objective.gyroBiasPriorSigma_rad_s: must be >= 0, found -0.001"},
      {"negative acc prior",
       {{"estimation", {{"objective", {{"accBiasPriorSigma_m_s2", -0.05}}}}}},
       "estimation.objective.accBiasPriorSigma_m_s2: must be >= 0, found -0.05"},
      {"zero penalty",
       {{"estimation", {{"optimiser", {{"violationPenalty", 0}}}}}},
       "estimation.optimiser.violationPenalty: must be > 0, found 0.0"},
      {"negative penalty",
       {{"estimation", {{"optimiser", {{"violationPenalty", -1}}}}}},
       "estimation.optimiser.violationPenalty: must be > 0, found -1.0"},
      {"zero sync baseline",
       {{"validation", {{"syncSpeedBaseline_s", 0}}}},
       "validation.syncSpeedBaseline_s: must be > 0, found 0.0"},
  });
  // The edges of the ranges are accepted.
  const std::string edges =
      fileWith({{"validation",
                 {{"reference", {{"minMarkers", 3}}},
                  {"sync", {{"minOverlapFraction", 1}, {"minOverlap_s", 0}}}}},
                {"estimation", {{"phases", {{"impactOnsetFraction", 1}, {"staticMargin_s", 0}}}}}});
  EXPECT_EQ(io::parseSettings(edges).validation.sync.minOverlapFraction, 1.0);
  const analysis::AnalysisSettings priorsOff = io::parseSettings(fileWith(
      {{"estimation",
        {{"standardBeta_rad_s", 0},
         {"objective", {{"gyroBiasPriorSigma_rad_s", 0}, {"accBiasPriorSigma_m_s2", 0}}}}}}));
  EXPECT_EQ(priorsOff.estimation.objective.gyroBiasPriorSigma_rad_s, 0.0) << "0: the prior off";
  EXPECT_EQ(priorsOff.estimation.objective.accBiasPriorSigma_m_s2, 0.0);
}

TEST(SettingsFile, TheChecksOfFindProblemNameTheirKey) {
  expectReasons({
      {"negative beta bound",
       {{"estimation", {{"bounds", {{"beta_rad_s", {{"lower", -0.1}}}}}}}},
       "estimation.bounds.beta_rad_s: beta must be >= 0"},
      {"negative magnitude band",
       {{"estimation", {{"staticPhases", {{"speed_m_s", {{"lower", -0.001}}}}}}}},
       "estimation.staticPhases.speed_m_s: bounds on a magnitude must be >= 0"},
      {"empty band",
       {{"estimation", {{"swing", {{"height_m", {{"lower", 0.1}, {"upper", 0.1}}}}}}}},
       "estimation.swing.height_m: lower must be < upper"},
      {"empty swing sensor",
       {{"estimation", {{"swing", {{"sensor", ""}}}}}},
       "estimation.swing.sensor: empty"},
  });
}

TEST(SettingsFile, InvalidSettingsAreNeverWritten) {
  analysis::AnalysisSettings settings;
  settings.estimation.bounds.gyroBias_rad_s = {0.1, -0.1};
  try {
    io::formatSettings(settings);
    ADD_FAILURE() << "formatted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("estimation.bounds.gyroBias_rad_s: lower 0.1"),
              std::string::npos)
        << error.what();
  }
  settings = {};
  settings.validation.sync.minPeakSeparation_s = std::numeric_limits<double>::quiet_NaN();
  try {
    io::formatSettings(settings);
    ADD_FAILURE() << "formatted a NaN (JSON would hold null)";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what())
                  .find("validation.sync.minPeakSeparation_s: expected a finite number, found nan"),
              std::string::npos)
        << error.what();
  }
  settings = {};
  settings.validation.reference.mode = static_cast<ReferenceMode>(7);
  EXPECT_THROW(io::formatSettings(settings), std::invalid_argument);
}

TEST(SettingsFile, AMissingFileIsAReadErrorNamingIt) {
  const fs::path missing = "/nonexistent/puttkin/settings.json";
  const io::ReadError error = puttkin::test::readErrorOf([&] { io::loadSettings(missing); });
  EXPECT_EQ(error.file(), missing.string());
  EXPECT_EQ(error.reason(), "cannot open the file");
}

TEST(SettingsFile, SaveAndLoadAreAtomicAndExact) {
  const TemporaryFolder folder("save");
  const fs::path target = folder.path() / "settings.json";
  io::saveSettings(target, {});
  expectSameSettings(io::loadSettings(target), {});

  const analysis::AnalysisSettings changed = changedSettings();
  io::saveSettings(target, changed);
  EXPECT_EQ(contentOf(target), io::formatSettings(changed));
  expectSameSettings(io::loadSettings(target), changed);
  EXPECT_EQ(folder.entries(), 1u) << "no temporary file is left behind";

  // Refused settings leave the old file as it was.
  analysis::AnalysisSettings invalid = changed;
  invalid.validation.resample.maxGap_s = 0.0;
  EXPECT_THROW(io::saveSettings(target, invalid), std::invalid_argument);
  EXPECT_EQ(contentOf(target), io::formatSettings(changed));

  // A folder that does not exist: a WriteError naming the path.
  const fs::path nowhere = folder.path() / "missing" / "settings.json";
  try {
    io::saveSettings(nowhere, changed);
    ADD_FAILURE() << "saved into a missing folder";
  } catch (const io::WriteError& error) {
    EXPECT_EQ(error.path(), nowhere);
  }
  EXPECT_EQ(folder.entries(), 1u);
}

TEST(SettingsFile, AFailedSaveKeepsTheOldFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  const TemporaryFolder folder("readonly");
  const fs::path target = folder.path() / "settings.json";
  io::saveSettings(target, {});
  const std::string before = contentOf(target);
  fs::permissions(folder.path(), fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(io::saveSettings(target, changedSettings()), io::WriteError);
  fs::permissions(folder.path(), fs::perms::owner_all);
  EXPECT_EQ(contentOf(target), before);
  EXPECT_EQ(folder.entries(), 1u);
}

TEST(SettingsFile, TheExamplesInTheDocumentationAreCurrent) {
  const fs::path doc = fs::path(PUTTKIN_RESOURCES_DIR).parent_path() / "docs" / "SETTINGS.md";
  const std::string text = contentOf(doc);
  ASSERT_FALSE(text.empty()) << doc;
  std::vector<std::string> examples;
  for (std::size_t start = text.find("```json\n"); start != std::string::npos;
       start = text.find("```json\n", start)) {
    start += 8;
    const std::size_t end = text.find("```", start);
    ASSERT_NE(end, std::string::npos);
    examples.push_back(text.substr(start, end - start));
    start = end + 3;
  }
  ASSERT_GE(examples.size(), 2u);
  EXPECT_EQ(examples[0], io::formatSettings({}))
      << "the first example of docs/SETTINGS.md is the file of the defaults";
  for (const std::string& example : examples) {
    EXPECT_NO_THROW(io::parseSettings(example, "SETTINGS.md")) << example;
  }
}

TEST(SettingsFile, TheMetricsSectionRoundTripsAndIsChecked) {
  analysis::AnalysisSettings expected;
  expected.metrics.restSpeed_m_s = 0.015;
  expected.metrics.impactFitSamples = 8;
  expectSameSettings(io::parseSettings(fileWith(
                         {{"metrics", {{"restSpeed_m_s", 0.015}, {"impactFitSamples", 8}}}})),
                     expected);
  const Json json = Json::parse(io::formatSettings({}));
  EXPECT_EQ(json["metrics"]["movingSpeed_m_s"], 0.04) << "the defaults are unchanged";
  EXPECT_EQ(json["metrics"]["stopFitSamples"], 5);
  expectReasons({
      {"moving below rest",
       {{"metrics", {{"movingSpeed_m_s", 0.005}}}},
       "metrics.movingSpeed_m_s: must exceed restSpeed_m_s (0.01), found 0.005"},
      {"too few fit samples",
       {{"metrics", {{"stopFitSamples", 2}}}},
       "metrics.stopFitSamples: must be at least 3, found 2"},
      {"impact fit of 4",
       {{"metrics", {{"impactFitSamples", 4}}}},
       "metrics.impactFitSamples: must be 0 or at least 6, found 4"},
      {"reference impact fit of 5",
       {{"metrics", {{"referenceImpactFitSamples", 5}}}},
       "metrics.referenceImpactFitSamples: must be 0 or at least 6, found 5"},
      {"typo",
       {{"metrics", {{"restSpeed", 0.01}}}},
       "metrics.restSpeed: unknown key (expected restSpeed_m_s, movingSpeed_m_s, "},
  });
}

TEST(SettingsFile, AProblemNamesItsKeyPathAsData) {
  analysis::AnalysisSettings settings;
  settings.estimation.swing.height_m.lower = 0.2;
  const auto problem = io::findSettingsProblem(settings);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->keyPath, "estimation.swing.height_m");
  EXPECT_EQ(problem->reason, "lower 0.2 is above upper 0.1");
  EXPECT_FALSE(io::findSettingsProblem({}).has_value());
  // The pipelines' own check is the same schema's, with keys relative to its section.
  EXPECT_EQ(puttkin::estimation::findProblem(settings.estimation),
            "swing.height_m: lower 0.2 is above upper 0.1");
}

TEST(SettingsFile, EveryFieldHasADescriptorWithAMeaning) {
  const auto& schema = io::analysisSettingsSchema();
  EXPECT_EQ(schema.fields.size() + 1, kLeafCount) << "one descriptor per key, besides format";
  for (const auto& field : schema.fields) {
    EXPECT_NE(std::string(field.description.meaning), "") << field.key;
    EXPECT_NE(std::string(field.description.label), "") << field.key;
  }
}

TEST(SettingsFile, TheKeyTablesOfTheDocumentationAreGeneratedFromTheSchema) {
  const fs::path doc = fs::path(PUTTKIN_RESOURCES_DIR).parent_path() / "docs" / "SETTINGS.md";
  const std::string text = contentOf(doc);
  const std::string begin = "<!-- settings-keys:begin (generated by io::settingsKeyTables()) -->\n";
  const std::string end = "<!-- settings-keys:end -->";
  const std::size_t from = text.find(begin);
  const std::size_t to = text.find(end);
  ASSERT_NE(from, std::string::npos) << doc;
  ASSERT_NE(to, std::string::npos) << doc;
  const std::string section = text.substr(from + begin.size(), to - from - begin.size());
  const std::string generated = io::settingsKeyTables();
  if (section != generated) {
    const fs::path current = fs::temp_directory_path() / "SETTINGS.keys.md";
    std::ofstream(current) << generated;
    ADD_FAILURE() << "docs/SETTINGS.md's key tables differ from the schema's; the current "
                     "tables are in "
                  << current << ": put them between the markers";
  }
}
