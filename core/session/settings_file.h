#pragma once
// The analysis settings file, "format": "puttkin-settings/1" (JSON; every key in
// docs/SETTINGS.md): every number the estimation pipelines (estimation::PipelineSettings) and
// the validation (validation::ValidationSettings) read, under the sections "estimation" and
// "validation".
//
// Keys are the C++ field names exactly, units and all ("beta_rad_s", "maxGap_s"); a nested
// struct is a nested object ("bounds": {"beta_rad_s": {"lower": 0, "upper": 0.5}}); enums are
// strings ("gyroIntegration": "interval-mean"). A file may give only some keys: a missing key
// (or section) keeps its default, so a file holding just the beta range is complete. A key the
// format does not know is an error, so that a typo is never silently ignored.
//
// Threads: pure functions (the load and save touch only their file); call them from any thread.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/analysis/analysis_settings.h"

namespace puttkin::io {

/// The value of the "format" key this code reads and writes.
inline constexpr const char* kSettingsFormat = "puttkin-settings/1";

/// The document a settings file holds.
using analysis::AnalysisSettings;

/// Parses a settings file's text; `fileName` only labels errors. Throws ReadError: for a JSON
/// syntax error at the byte offset (0-based) that nlohmann reports, otherwise naming the key
/// path and the reason, e.g. "format: expected 'puttkin-settings/1', found \"x\"",
/// "estimation.bounds.beta_rad_s.lower: expected a number",
/// "estimation.optimiser.maxEvaluations: expected an integer",
/// "estimation.bounds.beta_rad_s.uper: unknown key (expected lower or upper)",
/// "estimation.bounds.beta_rad_s: lower 0.6 is above upper 0.5",
/// "validation.reference.minMarkers: must be at least 3, found 2".
/// After reading, the settings are checked against the ranges documented on their fields
/// (positive durations, fractions in [0, 1], lower <= upper, minOffset_s < maxOffset_s, ...)
/// and by estimation::findProblem(), whose text is reported after "estimation.".
AnalysisSettings parseSettings(std::string_view text, const std::string& fileName = {});

/// Reads and parses a settings file. Throws ReadError (also when the file cannot be read).
AnalysisSettings loadSettings(const std::filesystem::path& path);

/// The file text of `settings`: every field, 2-space indented, numbers in the shortest form
/// that reads back to the same double. parseSettings() of it gives `settings` back exactly.
/// Throws std::invalid_argument when `settings` break the checks parseSettings() makes
/// (a file that could not be read back is never written).
std::string formatSettings(const AnalysisSettings& settings);

/// Writes formatSettings() to `path` atomically (writeFileAtomically: a temporary file, then
/// rename). Throws std::invalid_argument for invalid settings and WriteError when the file
/// cannot be written; the old file is then left as it was.
void saveSettings(const std::filesystem::path& path, const AnalysisSettings& settings);

}  // namespace puttkin::io
