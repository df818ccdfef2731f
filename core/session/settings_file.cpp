#include "core/session/settings_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/read_error.h"
#include "core/io/text.h"

namespace puttkin::io {
namespace {

using Json = nlohmann::ordered_json;

// A settings file is a few kB; refuse to read a large file given by mistake.
constexpr std::size_t kMaxSettingsFileBytes = std::size_t{1} << 20;

/// The range a number must lie in, as documented on its field.
enum class Range { Any, Positive, NonNegative, Fraction };

template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

constexpr EnumName<estimation::GyroIntegration> kGyroIntegrationNames[] = {
    {estimation::GyroIntegration::IntervalMean, "interval-mean"},
    {estimation::GyroIntegration::LatestSample, "latest-sample"},
};
constexpr EnumName<validation::ReferenceMode> kReferenceModeNames[] = {
    {validation::ReferenceMode::PlateOnly, "plate-only"},
    {validation::ReferenceMode::WholePutterOnly, "whole-putter-only"},
    {validation::ReferenceMode::PlateThenWholePutter, "plate-then-whole-putter"},
};

const auto& enumNames(estimation::GyroIntegration) {
  return kGyroIntegrationNames;
}
const auto& enumNames(validation::ReferenceMode) {
  return kReferenceModeNames;
}

/// The file's name of `value`, or nullptr for a value outside the enum.
template <typename Enum>
const char* nameOf(Enum value) {
  for (const auto& entry : enumNames(value)) {
    if (entry.value == value) return entry.name;
  }
  return nullptr;
}

/// "a", "a or b", "a, b or c".
std::string listText(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += i + 1 == items.size() ? " or " : ", ";
    text += items[i];
  }
  return text;
}

/// A JSON value quoted in an error message, shortened to about 40 characters.
std::string quoted(const Json& value) {
  constexpr std::size_t kMaxLength = 40;
  std::string text = value.dump();
  if (text.size() > kMaxLength) text = text.substr(0, kMaxLength) + "...";
  return text;
}

/// Numbers in messages as the file writes them ("0.5", "1e-06").
std::string numberText(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return Json(value).dump();
}
std::string numberText(int value) {
  return std::to_string(value);
}

template <typename Number>
std::optional<std::string> rangeProblem(Number value, Range range) {
  switch (range) {
    case Range::Any: return std::nullopt;
    case Range::Positive:
      if (value > 0) return std::nullopt;
      return "must be > 0, found " + numberText(value);
    case Range::NonNegative:
      if (value >= 0) return std::nullopt;
      return "must be >= 0, found " + numberText(value);
    case Range::Fraction:
      if (value >= 0 && value <= 1) return std::nullopt;
      return "must lie in [0, 1], found " + numberText(value);
  }
  return std::nullopt;
}

// The one list of the file's keys: for each settings struct, every field in file order with
// its key, its range, and the checks that relate fields. Reading, writing and checking all
// walk these. A visitor V provides
//   field(key, member[, range])        for double, int, std::size_t, bool, std::string,
//                                      the enums and the nested structs;
//   require(ok, key, reasonFunction)   a check across fields, reported at `key` (nullptr: at
//                                      the struct itself); the reason is made only when shown.
// The ranges are those documented on the fields (and enforced by segmentPhases(),
// estimation::findProblem(), computeMarkerReference(), findTimeOffset(),
// resampleOntoImuClock() and prepareReference()). What findProblem() alone checks (a band's
// lower strictly below its upper, magnitude bands and the beta range not below 0) is
// reported after these, with its own key path.

template <typename V>
void visitFields(V& v, estimation::PhaseSegmentationSettings& s) {
  v.field("rateSmoothingWindow_s", s.rateSmoothingWindow_s, Range::Positive);
  v.field("staticRateThreshold_rad_s", s.staticRateThreshold_rad_s, Range::Positive);
  v.field("staticMargin_s", s.staticMargin_s, Range::NonNegative);
  v.field("minimumStaticDuration_s", s.minimumStaticDuration_s, Range::Positive);
  v.field("minimumSwingRate_rad_s", s.minimumSwingRate_rad_s);
  v.field("impactSearchHalfWidth_s", s.impactSearchHalfWidth_s, Range::Positive);
  v.field("impactOnsetFraction", s.impactOnsetFraction);
  v.field("impactOnsetLookback_s", s.impactOnsetLookback_s, Range::NonNegative);
  v.require(s.minimumSwingRate_rad_s > s.staticRateThreshold_rad_s, "minimumSwingRate_rad_s", [&] {
    return "must exceed staticRateThreshold_rad_s (" + numberText(s.staticRateThreshold_rad_s) +
           "), found " + numberText(s.minimumSwingRate_rad_s);
  });
  v.require(s.impactOnsetFraction > 0.0 && s.impactOnsetFraction <= 1.0, "impactOnsetFraction",
            [&] { return "must lie in (0, 1], found " + numberText(s.impactOnsetFraction); });
}

template <typename V>
void visitFields(V& v, estimation::ValueRange& s) {
  v.field("lower", s.lower);
  v.field("upper", s.upper);
  v.require(s.lower <= s.upper, nullptr, [&] {
    return "lower " + numberText(s.lower) + " is above upper " + numberText(s.upper);
  });
}

template <typename V>
void visitFields(V& v, estimation::ParameterBounds& s) {
  v.field("beta_rad_s", s.beta_rad_s);
  v.field("gyroBias_rad_s", s.gyroBias_rad_s);
  v.field("accBias_m_s2", s.accBias_m_s2);
}

template <typename V>
void visitFields(V& v, estimation::BandConstraint& s) {
  v.field("enabled", s.enabled);
  v.field("lower", s.lower);
  v.field("upper", s.upper);
  v.require(s.lower <= s.upper, nullptr, [&] {
    return "lower " + numberText(s.lower) + " is above upper " + numberText(s.upper);
  });
}

template <typename V>
void visitFields(V& v, estimation::ToleranceConstraint& s) {
  v.field("enabled", s.enabled);
  v.field("tolerance", s.tolerance, Range::Positive);
}

template <typename V>
void visitFields(V& v, estimation::StaticPhaseConstraints& s) {
  v.field("gravityNorm_m_s2", s.gravityNorm_m_s2);
  v.field("meanAcceleration_m_s2", s.meanAcceleration_m_s2);
  v.field("meanVelocity_m_s", s.meanVelocity_m_s);
  v.field("speed_m_s", s.speed_m_s);
}

template <typename V>
void visitFields(V& v, estimation::SwingPhaseConstraints& s) {
  v.field("height_m", s.height_m);
  v.field("sensor", s.sensor);
}

template <typename V>
void visitFields(V& v, estimation::ObjectiveSettings& s) {
  v.field("relativeOrientationSigma_deg", s.relativeOrientationSigma_deg, Range::Positive);
  v.field("gyroBiasPriorSigma_rad_s", s.gyroBiasPriorSigma_rad_s, Range::NonNegative);
  v.field("accBiasPriorSigma_m_s2", s.accBiasPriorSigma_m_s2, Range::NonNegative);
}

template <typename V>
void visitFields(V& v, estimation::OptimiserSettings& s) {
  v.field("maxEvaluations", s.maxEvaluations, Range::Positive);
  v.field("parameterTolerance", s.parameterTolerance, Range::NonNegative);
  v.field("relativeObjectiveTolerance", s.relativeObjectiveTolerance, Range::NonNegative);
  v.field("feasibilityTolerance", s.feasibilityTolerance, Range::NonNegative);
  v.field("violationPenalty", s.violationPenalty, Range::Positive);
  v.field("constraintBlock_s", s.constraintBlock_s, Range::NonNegative);
}

template <typename V>
void visitFields(V& v, estimation::FusedSettings& s) {
  v.field("gyroNoiseDensity_rad_s_rtHz", s.gyroNoiseDensity_rad_s_rtHz, Range::Positive);
  v.field("accNoiseDensity_m_s2_rtHz", s.accNoiseDensity_m_s2_rtHz, Range::Positive);
  v.field("gyroScaleError", s.gyroScaleError, Range::NonNegative);
  v.field("accScaleError", s.accScaleError, Range::NonNegative);
  v.field("axisAlignmentSigma_rad", s.axisAlignmentSigma_rad, Range::Positive);
  v.field("staticVelocitySigma_m_s", s.staticVelocitySigma_m_s, Range::Positive);
  v.field("staticRateSigma_rad_s", s.staticRateSigma_rad_s, Range::Positive);
  v.field("accBiasPriorSigma_m_s2", s.accBiasPriorSigma_m_s2, Range::Positive);
  v.field("mountRotationPriorSigma_rad", s.mountRotationPriorSigma_rad, Range::Positive);
  v.field("leverArmPriorSigma_m", s.leverArmPriorSigma_m, Range::NonNegative);
  v.field("heightBandSigma_m", s.heightBandSigma_m, Range::Positive);
  v.field("impactWindow_s", s.impactWindow_s, Range::NonNegative);
  v.field("impactHuberScale", s.impactHuberScale, Range::Positive);
  v.field("maxIterations", s.maxIterations, Range::Positive);
  v.field("functionTolerance", s.functionTolerance, Range::NonNegative);
}

template <typename V>
void visitFields(V& v, estimation::PipelineSettings& s) {
  v.field("phases", s.phases);
  v.field("gyroIntegration", s.gyroIntegration);
  v.field("standardBeta_rad_s", s.standardBeta_rad_s, Range::NonNegative);
  v.field("startBeta_rad_s", s.startBeta_rad_s, Range::NonNegative);
  v.field("bounds", s.bounds);
  v.field("staticPhases", s.staticPhases);
  v.field("swing", s.swing);
  v.field("objective", s.objective);
  v.field("optimiser", s.optimiser);
  v.field("fused", s.fused);
}

template <typename V>
void visitFields(V& v, validation::MarkerReferenceOptions& s) {
  v.field("mode", s.mode);
  v.field("maxFitRms_m", s.maxFitRms_m, Range::Positive);
  v.field("minMarkers", s.minMarkers);
  v.require(s.minMarkers >= 3, "minMarkers",
            [&] { return "must be at least 3, found " + std::to_string(s.minMarkers); });
  v.field("lowPassCutoff_hz", s.lowPassCutoff_hz, Range::NonNegative);
}

template <typename V>
void visitFields(V& v, validation::TimeSyncSettings& s) {
  v.field("minOffset_s", s.minOffset_s);
  v.field("maxOffset_s", s.maxOffset_s);
  v.field("minOverlap_s", s.minOverlap_s, Range::NonNegative);
  v.field("minOverlapFraction", s.minOverlapFraction, Range::Fraction);
  v.field("minSpeedStd_rad_s", s.minSpeedStd_rad_s, Range::NonNegative);
  v.field("minPeakSeparation_s", s.minPeakSeparation_s, Range::NonNegative);
  v.field("minPeakMargin", s.minPeakMargin, Range::NonNegative);
  v.require(s.minOffset_s < s.maxOffset_s, "minOffset_s", [&] {
    return "must be below maxOffset_s (" + numberText(s.maxOffset_s) + "), found " +
           numberText(s.minOffset_s);
  });
}

template <typename V>
void visitFields(V& v, validation::ResampleOptions& s) {
  v.field("maxGap_s", s.maxGap_s, Range::Positive);
}

template <typename V>
void visitFields(V& v, validation::ValidationSettings& s) {
  v.field("reference", s.reference);
  v.field("sync", s.sync);
  v.field("resample", s.resample);
  v.field("syncSpeedBaseline_s", s.syncSpeedBaseline_s, Range::Positive);
}

template <typename V>
void visitFields(V& v, AnalysisSettings& s) {
  v.field("estimation", s.estimation);
  v.field("validation", s.validation);
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

/// Reads the fields present in one JSON object (missing ones keep their value) and rejects
/// the keys no field has. Errors name the key path.
class Reader {
 public:
  Reader(const Json& object, std::string path, const std::string& fileName)
      : object_(object), path_(std::move(path)), fileName_(fileName) {}

  /// A key handled by the caller (the top level's "format").
  void allow(const char* key) { known_.emplace_back(key); }

  void field(const char* key, double& value, Range = Range::Any) {
    const Json* json = find(key);
    if (json == nullptr) return;
    if (!json->is_number()) fail(key, "expected a number");
    const double number = json->get<double>();
    if (!std::isfinite(number)) fail(key, "expected a finite number");
    value = number;
  }

  void field(const char* key, int& value, Range = Range::Any) {
    const Json* json = find(key);
    if (json == nullptr) return;
    if (!json->is_number_integer()) fail(key, "expected an integer");
    constexpr auto kLowest = std::numeric_limits<int>::lowest();
    constexpr auto kHighest = std::numeric_limits<int>::max();
    const bool fits =
        json->is_number_unsigned()
            ? json->get<std::uint64_t>() <= static_cast<std::uint64_t>(kHighest)
            : json->get<std::int64_t>() >= kLowest && json->get<std::int64_t>() <= kHighest;
    if (!fits) {
      fail(key, "expected an integer from " + std::to_string(kLowest) + " to " +
                    std::to_string(kHighest));
    }
    value = json->get<int>();
  }

  void field(const char* key, std::size_t& value, Range = Range::Any) {
    const Json* json = find(key);
    if (json == nullptr) return;
    if (!json->is_number_integer()) fail(key, "expected an integer");
    if (!json->is_number_unsigned() && json->get<std::int64_t>() < 0) {
      fail(key, "expected an integer >= 0");
    }
    value = json->get<std::size_t>();
  }

  void field(const char* key, bool& value) {
    const Json* json = find(key);
    if (json == nullptr) return;
    if (!json->is_boolean()) fail(key, "expected true or false");
    value = json->get<bool>();
  }

  void field(const char* key, std::string& value) {
    const Json* json = find(key);
    if (json == nullptr) return;
    if (!json->is_string()) fail(key, "expected a string");
    value = json->get<std::string>();
  }

  template <typename T>
  void field(const char* key, T& value) {
    const Json* json = find(key);
    if (json == nullptr) return;
    if constexpr (std::is_enum_v<T>) {
      std::vector<std::string> names;
      for (const auto& entry : enumNames(value)) {
        if (json->is_string() && json->get<std::string>() == entry.name) {
          value = entry.value;
          return;
        }
        names.push_back(Json(entry.name).dump());
      }
      fail(key, "expected " + listText(names) + ", found " + quoted(*json));
    } else {
      if (!json->is_object()) fail(key, "expected an object");
      Reader child(*json, join(path_, key), fileName_);
      visitFields(child, value);
      child.rejectUnknownKeys();
    }
  }

  /// The ranges are checked on the whole result, after reading (findSettingsProblem()).
  template <typename Reason>
  void require(bool, const char*, Reason) {}

  void rejectUnknownKeys() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (std::find(known_.begin(), known_.end(), it.key()) == known_.end()) {
        fail(it.key(), "unknown key (expected " + listText(known_) + ")");
      }
    }
  }

 private:
  const Json* find(const char* key) {
    known_.emplace_back(key);
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw ReadError::atLine(fileName_, 0, join(path_, key) + ": " + reason);
  }

  const Json& object_;
  std::string path_;
  const std::string& fileName_;
  std::vector<std::string> known_;
};

/// Writes every field into one JSON object, in visiting order.
class Writer {
 public:
  explicit Writer(Json& object) : object_(object) {}

  void field(const char* key, double& value, Range = Range::Any) { object_[key] = value; }
  void field(const char* key, int& value, Range = Range::Any) { object_[key] = value; }
  void field(const char* key, std::size_t& value, Range = Range::Any) { object_[key] = value; }
  void field(const char* key, bool& value) { object_[key] = value; }
  void field(const char* key, std::string& value) { object_[key] = value; }

  template <typename T>
  void field(const char* key, T& value) {
    if constexpr (std::is_enum_v<T>) {
      object_[key] = nameOf(value);  // checked before writing: never nullptr
    } else {
      Json child = Json::object();
      Writer writer(child);
      visitFields(writer, value);
      object_[key] = std::move(child);
    }
  }

  template <typename Reason>
  void require(bool, const char*, Reason) {}

 private:
  Json& object_;
};

/// Finds the first field out of its range (or not finite, or an enum value without a name)
/// and the first failed check across fields, naming the key path.
class Checker {
 public:
  Checker(std::string path, std::optional<std::string>& problem)
      : path_(std::move(path)), problem_(problem) {}

  void field(const char* key, double& value, Range range = Range::Any) {
    if (!std::isfinite(value))
      return report(key, "expected a finite number, found " + numberText(value));
    if (auto reason = rangeProblem(value, range)) report(key, *reason);
  }
  void field(const char* key, int& value, Range range = Range::Any) {
    if (auto reason = rangeProblem(value, range)) report(key, *reason);
  }
  void field(const char*, std::size_t&, Range = Range::Any) {}
  void field(const char*, bool&) {}
  void field(const char*, std::string&) {}

  template <typename T>
  void field(const char* key, T& value) {
    if constexpr (std::is_enum_v<T>) {
      if (nameOf(value) == nullptr) {
        report(key, "not a known value (" + std::to_string(static_cast<int>(value)) + ")");
      }
    } else {
      Checker child(join(path_, key), problem_);
      visitFields(child, value);
    }
  }

  template <typename Reason>
  void require(bool ok, const char* key, Reason reason) {
    if (!ok) report(key, reason());
  }

 private:
  void report(const char* key, const std::string& reason) {
    if (problem_) return;  // the first problem only
    problem_ = (key == nullptr ? path_ : join(path_, key)) + ": " + reason;
  }

  std::string path_;
  std::optional<std::string>& problem_;
};

/// The first problem with `settings` as "key.path: reason", or nothing.
std::optional<std::string> findSettingsProblem(const AnalysisSettings& settings) {
  AnalysisSettings visited = settings;  // the visitors take the fields by reference
  std::optional<std::string> problem;
  Checker checker("", problem);
  visitFields(checker, visited);
  if (problem) return problem;
  const std::string estimationProblem = estimation::findProblem(settings.estimation);
  if (!estimationProblem.empty()) return "estimation." + estimationProblem;
  return std::nullopt;
}

}  // namespace

AnalysisSettings parseSettings(std::string_view text, const std::string& fileName) {
  Json json;
  try {
    json = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& error) {
    // nlohmann counts bytes from 1 (the byte it stopped at); ReadError counts from 0.
    const std::size_t offset = error.byte > 0 ? error.byte - 1 : 0;
    std::string reason = error.what();
    const std::size_t start = reason.find("parse error");
    if (start != std::string::npos) reason = reason.substr(start);
    throw ReadError::atOffset(fileName, offset, "JSON " + reason);
  } catch (const Json::exception& error) {
    // For example a number too large for a double ("1e999").
    throw ReadError::atLine(fileName, 0, std::string("JSON: ") + error.what());
  }
  if (!json.is_object())
    throw ReadError::atLine(fileName, 0, "(top level): expected a JSON object");
  const auto format = json.find("format");
  if (format == json.end()) throw ReadError::atLine(fileName, 0, "format: missing");
  if (!format->is_string() || format->get<std::string>() != kSettingsFormat) {
    throw ReadError::atLine(
        fileName, 0,
        std::string("format: expected '") + kSettingsFormat + "', found " + quoted(*format));
  }
  AnalysisSettings settings;
  Reader reader(json, "", fileName);
  reader.allow("format");
  visitFields(reader, settings);
  reader.rejectUnknownKeys();
  if (auto problem = findSettingsProblem(settings)) {
    throw ReadError::atLine(fileName, 0, *problem);
  }
  return settings;
}

AnalysisSettings loadSettings(const std::filesystem::path& path) {
  return parseSettings(readFileBytes(path.string(), kMaxSettingsFileBytes), path.string());
}

std::string formatSettings(const AnalysisSettings& settings) {
  if (auto problem = findSettingsProblem(settings)) {
    throw std::invalid_argument("settings: " + *problem);
  }
  Json json = Json::object();
  json["format"] = kSettingsFormat;
  AnalysisSettings visited = settings;
  Writer writer(json);
  visitFields(writer, visited);
  return json.dump(2) + "\n";
}

void saveSettings(const std::filesystem::path& path, const AnalysisSettings& settings) {
  writeFileAtomically(path, formatSettings(settings));
}

}  // namespace puttkin::io
