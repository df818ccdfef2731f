#pragma once
// The one table of the settings panel's fields: every key of the settings file
// (docs/SETTINGS.md) with its group, its short label, unit and editor limits, a short meaning
// for the tooltip, and how to read and write it on an io::AnalysisSettings. The panel builds
// its widgets, its reset, its "differs from the default" marks and its comparisons from this
// table alone, so a field is added in one place.
//
// The key of a field is the member path spelled out in C++ ("estimation.swing.height_m.upper"),
// made by the same expression that accesses it, so key and accessor cannot drift apart. The
// file's keys are the C++ field names (docs/SETTINGS.md), so it is also the file's key path.
//
// No Qt here: plain data over core types. Threads: the table is built once, on first use
// (thread-safe static), and is immutable afterwards.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/session/settings_file.h"

namespace puttkin::ui {

/// What kind of editor a field gets and how its value is carried.
enum class FieldKind {
  Number,   ///< a double; number()/setNumber()
  Integer,  ///< an int or a count, carried as a whole double; number()/setNumber()
  Toggle,   ///< a bool ("enabled"), carried as 0 or 1; number()/setNumber()
  Choice,   ///< an enum, carried as its underlying int; number()/setNumber(); see choices
  Text,     ///< a string; text()/setText()
};

/// One value of an enum field: the enum's underlying value and the file's string for it.
struct ChoiceOption {
  int value = 0;
  const char* fileName = "";
};

/// Reads and writes one field of io::AnalysisSettings. Number-like kinds fill
/// number/setNumber, Text fills text/setText; the other pair is null.
struct FieldAccess {
  const char* key = "";
  double (*number)(const io::AnalysisSettings&) = nullptr;
  void (*setNumber)(io::AnalysisSettings&, double) = nullptr;
  std::string (*text)(const io::AnalysisSettings&) = nullptr;
  void (*setText)(io::AnalysisSettings&, const std::string&) = nullptr;
};

/// Limits and format of a numeric editor. minimum/maximum are what the editor accepts (the
/// documented range where it has a closed end; an open end such as "> 0" is left to the
/// settings check). decimals: digits shown after the point when they show the value exactly
/// (otherwise the shortest exact form is shown); step: one arrow press.
struct NumberFormat {
  double minimum = 0.0;
  double maximum = 0.0;
  int decimals = 3;
  double step = 0.01;
};

struct SettingsField {
  FieldAccess access;
  FieldKind kind = FieldKind::Number;
  std::size_t group = 0;  ///< index into SettingsFieldTable::groups
  /// Heading of the rows that belong together ("gravity norm" over "lower" and "upper");
  /// empty for a row of its own. A Toggle shows it as its checkbox's text.
  const char* caption = "";
  const char* label = "";             ///< short row label ("lower", "upper", "tolerance")
  const char* unit = "";              ///< the file's unit as a suffix ("rad/s"); empty for none
  NumberFormat format;                ///< Number and Integer only
  std::vector<ChoiceOption> choices;  ///< Choice only, in the order shown
  const char* meaning = "";           ///< one or two sentences for the tooltip

  const char* key() const { return access.key; }
};

struct SettingsFieldTable {
  std::vector<std::string> groups;    ///< group titles, in panel order
  std::vector<SettingsField> fields;  ///< grouped, in panel order
};

/// The table (built on first use).
const SettingsFieldTable& settingsFieldTable();

/// The field with this file key path ("estimation.bounds.beta_rad_s.lower"), or nullptr.
const SettingsField* findSettingsField(std::string_view key);

/// True when every field of the table has the same value in `a` and `b` (doubles compared
/// exactly).
bool sameSettings(const io::AnalysisSettings& a, const io::AnalysisSettings& b);

/// True when the field has the same value in `a` and `b`.
bool sameValue(const SettingsField& field, const io::AnalysisSettings& a,
               const io::AnalysisSettings& b);

/// Copies the field's value from `from` into `to`.
void copyValue(const SettingsField& field, const io::AnalysisSettings& from,
               io::AnalysisSettings& to);

/// The first band of the table (a pair of keys "X.lower", "X.upper") whose lower is above its
/// upper, as "X: lower 0.6 is above upper 0.5" (the file's wording); empty when none is.
std::string findInvertedBand(const io::AnalysisSettings& settings);

/// The file's string for an enum field's value, or nullptr when it has none.
const char* choiceName(const SettingsField& field, int value);

}  // namespace puttkin::ui
