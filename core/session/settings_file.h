#pragma once
// The analysis settings file, "format": "puttkin-settings/1" (JSON; docs/SETTINGS.md): the
// sections "estimation" (estimation::PipelineSettings), "validation"
// (validation::ValidationSettings) and "metrics" (analysis::StrokeMetricsSettings), read,
// written and checked through their schemas (core/common/settings_schema.h). Keys are the C++
// member names; a missing key keeps its default; a key the format does not know is an error.
//
// Threads: pure functions (the load and save touch only their file); call them from any thread.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/analysis/analysis_settings.h"
#include "core/common/settings_schema.h"

namespace puttkin::io {

/// The value of the "format" key this code reads and writes.
inline constexpr const char* kSettingsFormat = "puttkin-settings/1";

using AnalysisSettings = analysis::AnalysisSettings;

/// Every field of the file, in file order: the sections' schemas under their keys.
const settings::Schema<AnalysisSettings>& analysisSettingsSchema();

/// The first problem of `settings` (key paths from the file's top: "estimation.bounds.beta_rad_s"),
/// or nothing: what parseSettings() refuses after reading and formatSettings() before writing.
std::optional<settings::Problem> findSettingsProblem(const AnalysisSettings& settings);

/// Parses a settings file's text; `fileName` only labels errors. Throws ReadError: a JSON
/// syntax error at its byte offset (0-based), otherwise naming the key path and the reason,
/// e.g. "format: expected 'puttkin-settings/1', found \"x\"",
/// "estimation.bounds.beta_rad_s.lower: expected a number",
/// "estimation.bounds.beta_rad_s.uper: unknown key (expected lower or upper)",
/// "estimation.bounds.beta_rad_s: lower 0.6 is above upper 0.5" (findSettingsProblem()).
AnalysisSettings parseSettings(std::string_view text, const std::string& fileName = {});

/// Reads and parses a settings file. Throws ReadError (also when the file cannot be read).
AnalysisSettings loadSettings(const std::filesystem::path& path);

/// The file text of `settings`: every field, 2-space indented, numbers in the shortest form
/// that reads back to the same double. parseSettings() of it gives `settings` back exactly.
/// Throws std::invalid_argument ("settings: " + the problem) when findSettingsProblem()
/// finds one: a file that could not be read back is never written.
std::string formatSettings(const AnalysisSettings& settings);

/// Writes formatSettings() to `path` atomically (writeFileAtomically: a temporary file, then
/// rename). Throws std::invalid_argument for invalid settings and WriteError when the file
/// cannot be written; the old file is then left as it was.
void saveSettings(const std::filesystem::path& path, const AnalysisSettings& settings);

/// The key tables of docs/SETTINGS.md (between its "settings-keys" markers), made from
/// analysisSettingsSchema() with the defaults.
std::string settingsKeyTables();

}  // namespace puttkin::io
