#include "app/cli/resources.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace puttkin::cli {

std::filesystem::path findResource(const std::string& relative) {
  std::vector<std::filesystem::path> roots;
  if (const char* fromEnvironment = std::getenv("PUTTKIN_RESOURCES"))
    roots.emplace_back(fromEnvironment);
  std::error_code error;
  const auto program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) roots.push_back(program.parent_path().parent_path() / "share" / "puttkin");
  roots.emplace_back(PUTTKIN_SOURCE_RESOURCES_DIR);
  std::string searched;
  for (const auto& root : roots) {
    if (std::filesystem::exists(root / relative)) return std::filesystem::absolute(root / relative);
    searched += "\n  " + (root / relative).string();
  }
  throw std::runtime_error("bundled resource '" + relative + "' not found; looked in:" + searched);
}

}  // namespace puttkin::cli
