#include "core/common/resources.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace puttkin {

namespace {

/// The first of `candidates` that exists, made absolute; else a runtime_error listing them.
std::filesystem::path firstExisting(const std::string& what,
                                    const std::vector<std::filesystem::path>& candidates) {
  std::string searched;
  for (const auto& candidate : candidates) {
    if (std::filesystem::exists(candidate)) return std::filesystem::absolute(candidate);
    searched += "\n  " + candidate.string();
  }
  throw std::runtime_error(what + " not found; looked in:" + searched);
}

std::vector<std::filesystem::path> resourceCandidates(const std::string& relative) {
  std::vector<std::filesystem::path> candidates;
  if (const char* fromEnvironment = std::getenv("PUTTKIN_RESOURCES"))
    candidates.push_back(std::filesystem::path(fromEnvironment) / relative);
  std::error_code error;
  const auto program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    candidates.push_back(program.parent_path().parent_path() / "share" / "puttkin" / relative);
  }
  candidates.push_back(std::filesystem::path(PUTTKIN_SOURCE_RESOURCES_DIR) / relative);
  return candidates;
}

}  // namespace

std::filesystem::path findResource(const std::string& relative) {
  return firstExisting("bundled resource '" + relative + "'", resourceCandidates(relative));
}

std::filesystem::path findSampleSession() {
  std::vector<std::filesystem::path> candidates =
      resourceCandidates("samples/session/session.json");
  candidates.push_back(std::filesystem::path(PUTTKIN_BUILD_SAMPLE_SESSION_DIR) / "session.json");
  return firstExisting("the bundled sample session", candidates);
}

}  // namespace puttkin
