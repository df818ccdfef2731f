#pragma once
// Where the bundled resources (models, samples) are: $PUTTKIN_RESOURCES, then the installed
// share/puttkin next to the program, then the source tree the program was built from.

#include <filesystem>
#include <string>

namespace puttkin::cli {

/// Absolute path of a bundled resource, e.g. "models/blade_putter.json". Throws
/// std::runtime_error naming the places searched when it is nowhere.
std::filesystem::path findResource(const std::string& relative);

}  // namespace puttkin::cli
