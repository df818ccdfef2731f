#include "ui/settings/settings_fields.h"

#include <cmath>

namespace puttkin::ui {
namespace {

// An open end of a range: wide enough for any sensible value, narrow enough for the editor's
// size hint to fit the dock.
constexpr double kWideLimit = 1e6;
constexpr int kMaxDecimals = 12;

/// The digits after the point that show `step` exactly (0.005: 3).
int decimalsOf(double step) {
  for (int decimals = 0; decimals < kMaxDecimals; ++decimals) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-9 * std::max(1.0, scaled)) return decimals;
  }
  return kMaxDecimals;
}

/// The file's unit as a person reads it: "m/s^2" as "m/s²", "sqrt(Hz)" as "√Hz", "sigmas"
/// as "σ".
std::string displayUnit(std::string unit) {
  const std::pair<const char*, const char*> replacements[] = {
      {"^2", "\u00b2"}, {"sqrt(Hz)", "\u221aHz"}, {"sigmas", "\u03c3"}};
  for (const auto& [from, to] : replacements) {
    const std::string pattern = from;
    for (std::size_t at = unit.find(pattern); at != std::string::npos; at = unit.find(pattern)) {
      unit.replace(at, pattern.size(), to);
    }
  }
  return unit;
}

SettingsFieldTable buildTable() {
  const settings::Schema<analysis::AnalysisSettings>& schema = io::analysisSettingsSchema();
  SettingsFieldTable table;
  for (const settings::Group& group : schema.groups) table.groups.push_back(group.title);
  for (const SchemaField& descriptor : schema.fields) {
    SettingsField field;
    field.descriptor = &descriptor;
    field.group = descriptor.group;
    field.unit = displayUnit(descriptor.description.unit);
    const settings::Range& range = descriptor.description.range;
    field.format.minimum = range.lower ? range.lower->value : -kWideLimit;
    field.format.maximum = range.upper ? range.upper->value : kWideLimit;
    field.format.step = descriptor.description.step > 0.0 ? descriptor.description.step : 1.0;
    field.format.decimals = settings::isWhole(descriptor.kind) ? 0 : decimalsOf(field.format.step);
    table.fields.push_back(std::move(field));
  }
  return table;
}

}  // namespace

const SettingsFieldTable& settingsFieldTable() {
  static const SettingsFieldTable table = buildTable();
  return table;
}

const SettingsField* findSettingsField(std::string_view key) {
  for (const SettingsField& field : settingsFieldTable().fields) {
    if (key == field.key()) return &field;
  }
  return nullptr;
}

bool sameSettings(const analysis::AnalysisSettings& a, const analysis::AnalysisSettings& b) {
  return settings::sameValues(io::analysisSettingsSchema(), a, b);
}

}  // namespace puttkin::ui
