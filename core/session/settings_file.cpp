#include "core/session/settings_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/read_error.h"
#include "core/io/text.h"
#include "core/io_internal/json_document.h"

namespace puttkin::io {
namespace {

using json::Json;
using Field = settings::Field<AnalysisSettings>;
using settings::FieldKind;

// A settings file is a few kB; refuse to read a large file given by mistake.
constexpr std::size_t kMaxSettingsFileBytes = std::size_t{1} << 20;

settings::Schema<AnalysisSettings> buildSchema() {
  settings::SchemaBuilder<AnalysisSettings> b;
  b.section("estimation", &AnalysisSettings::estimation, estimation::pipelineSettingsSchema());
  b.section("validation", &AnalysisSettings::validation, validation::validationSettingsSchema());
  b.section("metrics", &AnalysisSettings::metrics, analysis::strokeMetricsSettingsSchema());
  return b.take();
}

/// The keys directly under the object at `path` ("" for the top), in file order.
std::vector<std::string> childKeys(const std::string& path) {
  const std::string prefix = path.empty() ? std::string() : path + ".";
  std::vector<std::string> children;
  for (const Field& field : analysisSettingsSchema().fields) {
    if (field.key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = field.key.substr(prefix.size());
    const std::string child = rest.substr(0, rest.find('.'));
    if (std::find(children.begin(), children.end(), child) == children.end()) {
      children.push_back(child);
    }
  }
  return children;
}

/// Reads the fields present in one JSON object (a missing one keeps its value) and refuses
/// the keys no field has. Errors name the key path.
class Reader {
 public:
  Reader(const std::string& fileName, AnalysisSettings& settings)
      : fileName_(fileName), settings_(settings) {}

  void readObject(const Json& object, const std::string& path, std::vector<std::string> known) {
    for (const std::string& key : childKeys(path)) {
      known.push_back(key);
      const auto it = object.find(key);
      if (it == object.end()) continue;
      const std::string keyPath = settings::joinKey(path, key);
      if (const Field* field = analysisSettingsSchema().find(keyPath)) {
        readField(*field, *it);
      } else {
        if (!it->is_object()) fail(keyPath, "expected an object");
        readObject(*it, keyPath, {});
      }
    }
    json::rejectUnknownKeys(object, path, known, fileName_);
  }

 private:
  void readField(const Field& field, const Json& value) {
    switch (field.kind) {
      case FieldKind::Number: {
        if (!value.is_number()) fail(field.key, "expected a number");
        const double number = value.get<double>();
        if (!std::isfinite(number)) fail(field.key, "expected a finite number");
        field.setNumber(settings_, number);
        return;
      }
      case FieldKind::Integer: {
        if (!value.is_number_integer()) fail(field.key, "expected an integer");
        constexpr auto kLowest = std::numeric_limits<int>::lowest();
        constexpr auto kHighest = std::numeric_limits<int>::max();
        const bool fits =
            value.is_number_unsigned()
                ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(kHighest)
                : value.get<std::int64_t>() >= kLowest && value.get<std::int64_t>() <= kHighest;
        if (!fits) {
          fail(field.key, "expected an integer from " + std::to_string(kLowest) + " to " +
                              std::to_string(kHighest));
        }
        field.setNumber(settings_, value.get<int>());
        return;
      }
      case FieldKind::Count: {
        if (!value.is_number_integer()) fail(field.key, "expected an integer");
        if (!value.is_number_unsigned() && value.get<std::int64_t>() < 0) {
          fail(field.key, "expected an integer >= 0");
        }
        field.setNumber(settings_, static_cast<double>(value.get<std::uint64_t>()));
        return;
      }
      case FieldKind::Switch:
        if (!value.is_boolean()) fail(field.key, "expected true or false");
        field.setNumber(settings_, value.get<bool>() ? 1.0 : 0.0);
        return;
      case FieldKind::Choice: {
        std::vector<std::string> names;
        for (const settings::ChoiceName& choice : field.choices) {
          if (value.is_string() && value.get<std::string>() == choice.name) {
            field.setNumber(settings_, choice.value);
            return;
          }
          names.push_back(Json(choice.name).dump());
        }
        fail(field.key, "expected " + json::listText(names) + ", found " + json::quoted(value));
      }
      case FieldKind::Text:
        if (!value.is_string()) fail(field.key, "expected a string");
        field.setText(settings_, value.get<std::string>());
        return;
    }
  }

  [[noreturn]] void fail(const std::string& keyPath, const std::string& reason) const {
    throw ReadError::atLine(fileName_, 0, keyPath + ": " + reason);
  }

  const std::string& fileName_;
  AnalysisSettings& settings_;
};

/// The JSON value of one field (checked settings: a choice always has a name).
Json fieldJson(const Field& field, const AnalysisSettings& settings) {
  switch (field.kind) {
    case FieldKind::Number: return field.number(settings);
    case FieldKind::Integer: return static_cast<int>(field.number(settings));
    case FieldKind::Count: return static_cast<std::uint64_t>(field.number(settings));
    case FieldKind::Switch: return field.number(settings) != 0.0;
    case FieldKind::Choice: return field.choiceName(static_cast<int>(field.number(settings)));
    case FieldKind::Text: return field.text(settings);
  }
  return nullptr;
}

}  // namespace

const settings::Schema<AnalysisSettings>& analysisSettingsSchema() {
  static const settings::Schema<AnalysisSettings> schema = buildSchema();
  return schema;
}

std::optional<settings::Problem> findSettingsProblem(const AnalysisSettings& settings) {
  return settings::firstProblem(analysisSettingsSchema(), settings);
}

AnalysisSettings parseSettings(std::string_view text, const std::string& fileName) {
  const Json document = json::parseObject(text, fileName);
  const auto format = document.find("format");
  if (format == document.end()) throw ReadError::atLine(fileName, 0, "format: missing");
  if (!format->is_string() || format->get<std::string>() != kSettingsFormat) {
    throw ReadError::atLine(
        fileName, 0,
        std::string("format: expected '") + kSettingsFormat + "', found " + json::quoted(*format));
  }
  AnalysisSettings settings;
  Reader(fileName, settings).readObject(document, "", {"format"});
  if (auto problem = findSettingsProblem(settings)) {
    throw ReadError::atLine(fileName, 0, problem->text());
  }
  return settings;
}

AnalysisSettings loadSettings(const std::filesystem::path& path) {
  return parseSettings(readFileBytes(path.string(), kMaxSettingsFileBytes), path.string());
}

std::string formatSettings(const AnalysisSettings& settings) {
  if (auto problem = findSettingsProblem(settings)) {
    throw std::invalid_argument("settings: " + problem->text());
  }
  Json document = Json::object();
  document["format"] = kSettingsFormat;
  for (const Field& field : analysisSettingsSchema().fields) {
    Json* node = &document;
    std::string::size_type start = 0;
    for (std::string::size_type dot; (dot = field.key.find('.', start)) != std::string::npos;
         start = dot + 1) {
      node = &(*node)[field.key.substr(start, dot - start)];
    }
    (*node)[field.key.substr(start)] = fieldJson(field, settings);
  }
  return document.dump(2) + "\n";
}

void saveSettings(const std::filesystem::path& path, const AnalysisSettings& settings) {
  writeFileAtomically(path, formatSettings(settings));
}

std::string settingsKeyTables() {
  return settings::markdownTables(analysisSettingsSchema(), AnalysisSettings{});
}

}  // namespace puttkin::io
