#include "core/session/session_file.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/read_error.h"
#include "core/io/text.h"
#include "core/io_internal/json_document.h"

namespace puttkin::io {
namespace {

constexpr const char* kFormat = "puttkin-session/1";
using json::Json;

// A session file is a few hundred bytes per trial; refuse to read a large file given by mistake.
constexpr std::size_t kMaxSessionFileBytes = std::size_t{16} << 20;

std::string requireString(const Json& object, const std::string& key, const std::string& where,
                          const std::string& file, bool required = true) {
  const auto it = object.find(key);
  if (it == object.end()) {
    if (required) throw ReadError::atLine(file, 0, where + key + ": missing");
    return {};
  }
  if (!it->is_string()) throw ReadError::atLine(file, 0, where + key + ": expected a string");
  return it->get<std::string>();
}

/// The keys of a trial's "phases" object, in time order.
constexpr std::pair<const char*, estimation::PhaseBoundary> kPhaseKeys[] = {
    {"address_begin_s", estimation::PhaseBoundary::AddressBegin},
    {"swing_begin_s", estimation::PhaseBoundary::SwingBegin},
    {"top_s", estimation::PhaseBoundary::Top},
    {"impact_s", estimation::PhaseBoundary::Impact},
    {"swing_end_s", estimation::PhaseBoundary::SwingEnd},
    {"finish_end_s", estimation::PhaseBoundary::FinishEnd},
};

estimation::PhaseOverride parsePhaseOverride(const Json& phases, const std::string& where,
                                             const std::string& file) {
  if (!phases.is_object()) throw ReadError::atLine(file, 0, where + "phases: expected an object");
  std::vector<std::string> keys;
  for (const auto& entry : kPhaseKeys) keys.emplace_back(entry.first);
  json::rejectUnknownKeys(phases, where + "phases", keys, file);
  estimation::PhaseOverride parsed;
  for (const auto& [key, value] : phases.items()) {
    const auto known = std::find_if(std::begin(kPhaseKeys), std::end(kPhaseKeys),
                                    [&](const auto& entry) { return key == entry.first; });
    if (!value.is_number()) {
      throw ReadError::atLine(file, 0, where + "phases." + key + ": expected a number (s)");
    }
    estimation::boundaryTime(parsed, known->second) = value.get<double>();
  }
  return parsed;
}

std::string relativeTo(const std::filesystem::path& path, const std::filesystem::path& folder) {
  if (path.empty() || folder.empty() || path.is_relative()) return path.generic_string();
  const std::filesystem::path relative = path.lexically_relative(folder);
  if (relative.empty() || *relative.begin() == "..") return path.generic_string();
  return relative.generic_string();
}

}  // namespace

std::filesystem::path Session::resolve(const std::filesystem::path& path) const {
  return path.is_absolute() || path.empty() ? path : folder / path;
}

Session parseSession(std::string_view text, const std::string& fileName) {
  const Json document = json::parseObject(text, fileName);
  json::rejectUnknownKeys(
      document, "", {"format", "name", "model", "static_capture", "settings", "trials"}, fileName);
  if (requireString(document, "format", "", fileName) != kFormat) {
    throw ReadError::atLine(fileName, 0,
                            std::string("format: expected '") + kFormat + "', found " +
                                json::quoted(document["format"]));
  }
  Session session;
  session.name = requireString(document, "name", "", fileName, false);
  session.modelFile = requireString(document, "model", "", fileName);
  session.staticCaptureFile = requireString(document, "static_capture", "", fileName, false);
  session.settingsFile = requireString(document, "settings", "", fileName, false);
  const auto trials = document.find("trials");
  if (trials == document.end() || !trials->is_array()) {
    throw ReadError::atLine(fileName, 0, "trials: expected an array");
  }
  for (std::size_t i = 0; i < trials->size(); ++i) {
    const Json& entry = (*trials)[i];
    const std::string where = "trials[" + std::to_string(i) + "].";
    if (!entry.is_object())
      throw ReadError::atLine(fileName, 0,
                              where.substr(0, where.size() - 1) + ": expected an object");
    json::rejectUnknownKeys(entry, where.substr(0, where.size() - 1),
                            {"name", "imu", "markers", "truth", "phases"}, fileName);
    SessionTrial trial;
    trial.name = requireString(entry, "name", where, fileName);
    const auto imu = entry.find("imu");
    if (imu == entry.end() || !imu->is_object() || imu->empty()) {
      throw ReadError::atLine(fileName, 0, where + "imu: expected an object of sensor: file");
    }
    for (const auto& [sensor, file] : imu->items()) {
      if (!file.is_string()) {
        throw ReadError::atLine(fileName, 0, where + "imu." + sensor + ": expected a string");
      }
      trial.imuFiles[sensor] = file.get<std::string>();
    }
    trial.markerFile = requireString(entry, "markers", where, fileName, false);
    trial.truthFile = requireString(entry, "truth", where, fileName, false);
    if (const auto phases = entry.find("phases"); phases != entry.end()) {
      trial.phases = parsePhaseOverride(*phases, where, fileName);
    }
    session.trials.push_back(std::move(trial));
  }
  return session;
}

Session loadSession(const std::filesystem::path& path) {
  Session session = parseSession(readFileBytes(path.string(), kMaxSessionFileBytes), path.string());
  session.folder = path.parent_path();
  return session;
}

std::string formatSession(const Session& session) {
  Json json;
  json["format"] = kFormat;
  json["name"] = session.name;
  json["model"] = relativeTo(session.modelFile, session.folder);
  if (!session.staticCaptureFile.empty()) {
    json["static_capture"] = relativeTo(session.staticCaptureFile, session.folder);
  }
  if (!session.settingsFile.empty()) {
    json["settings"] = relativeTo(session.settingsFile, session.folder);
  }
  json["trials"] = Json::array();
  for (const SessionTrial& trial : session.trials) {
    Json entry;
    entry["name"] = trial.name;
    for (const auto& [sensor, file] : trial.imuFiles) {
      entry["imu"][sensor] = relativeTo(file, session.folder);
    }
    if (!trial.markerFile.empty()) entry["markers"] = relativeTo(trial.markerFile, session.folder);
    if (!trial.truthFile.empty()) entry["truth"] = relativeTo(trial.truthFile, session.folder);
    for (const auto& [key, boundary] : kPhaseKeys) {
      const double time_s = estimation::boundaryTime(trial.phases, boundary);
      if (!std::isnan(time_s)) entry["phases"][key] = time_s;
    }
    json["trials"].push_back(entry);
  }
  return json.dump(2) + "\n";
}

void saveSession(const std::filesystem::path& path, const Session& session) {
  writeFileAtomically(path, formatSession(session));
}

}  // namespace puttkin::io
