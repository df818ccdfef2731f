#pragma once
// The settings panel's rows, made from the settings file's schema (io::analysisSettingsSchema(),
// core/common/settings_schema.h) with no per-field code: one row per field, in file order,
// grouped and captioned as the schema declares, with the editor's kind, limits and format
// derived from the field's kind, range and step. A setting added to the schema appears here.
//
// No Qt here: plain data over core types. Threads: the table is built once, on first use
// (thread-safe static), and is immutable afterwards.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/settings_schema.h"
#include "core/session/settings_file.h"

namespace puttkin::ui {

/// Limits and format of a numeric editor. minimum/maximum are what the editor accepts: a
/// range's ends, open or closed (the settings check says whether the end itself is valid),
/// otherwise wide enough for any sensible value; decimals: digits shown after the point when
/// they show the value exactly (those of the step); step: one arrow press.
struct NumberFormat {
  double minimum = 0.0;
  double maximum = 0.0;
  int decimals = 3;
  double step = 0.01;
};

using SchemaField = settings::Field<analysis::AnalysisSettings>;

/// One row of the panel: a field of the schema and how the panel shows it.
struct SettingsField {
  const SchemaField* descriptor = nullptr;
  std::size_t group = 0;  ///< index into SettingsFieldTable::groups
  std::string unit;       ///< the unit as a person reads it ("m/s\u00b2"); empty for none
  NumberFormat format;    ///< numbers only (Number, Integer, Count)

  const std::string& key() const { return descriptor->key; }
  /// The editor's kind: a spin box for numbers (whole ones for settings::isWhole()), a
  /// checkbox for a Switch, a combo box for a Choice, a line edit for Text.
  settings::FieldKind kind() const { return descriptor->kind; }
  /// Heading of the rows that belong together ("gravity norm"); empty for a row of its own. A
  /// Switch shows it as its checkbox's text.
  const std::string& caption() const { return descriptor->caption; }
  std::string label() const { return descriptor->description.label; }
  std::string meaning() const { return descriptor->description.meaning; }
  const std::vector<settings::ChoiceName>& choices() const { return descriptor->choices; }

  double number(const analysis::AnalysisSettings& s) const { return descriptor->number(s); }
  void setNumber(analysis::AnalysisSettings& s, double value) const {
    descriptor->setNumber(s, value);
  }
  std::string text(const analysis::AnalysisSettings& s) const { return descriptor->text(s); }
  void setText(analysis::AnalysisSettings& s, const std::string& value) const {
    descriptor->setText(s, value);
  }
};

struct SettingsFieldTable {
  std::vector<std::string> groups;    ///< group titles, in panel order
  std::vector<SettingsField> fields;  ///< in file order (each group's rows together)
};

/// The table (built on first use).
const SettingsFieldTable& settingsFieldTable();

/// The field with this file key path ("estimation.bounds.beta_rad_s.lower"), or nullptr.
const SettingsField* findSettingsField(std::string_view key);

/// True when every field has the same value in `a` and `b` (doubles compared exactly).
bool sameSettings(const analysis::AnalysisSettings& a, const analysis::AnalysisSettings& b);

}  // namespace puttkin::ui
