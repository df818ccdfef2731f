#pragma once
// The session file, "format": "puttkin-session/1": a list of trials and the files of each,
// with paths relative to the session file's folder. See docs/SESSION_FORMAT.md.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/estimation/phase_segmentation.h"

namespace puttkin::io {

struct SessionTrial {
  std::string name;
  std::map<std::string, std::filesystem::path> imuFiles;  ///< model sensor name -> file
  std::filesystem::path markerFile;  ///< empty when the trial has no marker recording
  std::filesystem::path truthFile;   ///< simulated sessions only (truth.json)
  /// Phase boundaries set by hand (IMU clock, s), applied over the detected ones.
  estimation::PhaseOverride phases;
};

struct Session {
  std::string name;
  std::filesystem::path modelFile;          ///< putter-model/1 file
  std::filesystem::path staticCaptureFile;  ///< marker capture for calibration, may be empty
  /// puttkin-settings/1 file the session is analysed with; empty for the defaults
  std::filesystem::path settingsFile;
  std::vector<SessionTrial> trials;
  std::filesystem::path folder;  ///< where relative paths start (the session file's folder)

  /// A path of the session made absolute (relative paths start at `folder`).
  std::filesystem::path resolve(const std::filesystem::path& path) const;
};

/// Parses a session file's text; relative paths are kept relative. Throws ReadError naming
/// the key ("trials[2].imu.head: expected a string").
Session parseSession(std::string_view text, const std::string& fileName);
/// Reads and parses a session file; `folder` is set to its folder. Throws ReadError, also when
/// the file cannot be read or is larger than 16 MiB.
Session loadSession(const std::filesystem::path& path);

/// The session as JSON text; paths written relative to `session.folder` when they lie in it.
std::string formatSession(const Session& session);
/// Writes atomically (a crash never leaves half a file). Throws WriteError.
void saveSession(const std::filesystem::path& path, const Session& session);

}  // namespace puttkin::io
