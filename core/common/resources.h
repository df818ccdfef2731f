#pragma once
// Where the bundled resources (models, the sample session) are: $PUTTKIN_RESOURCES, then the
// installed share/puttkin next to the program, then the trees the program was built from
// (the source tree's resources/, and the build tree for the sample session it simulates).
// Shared by puttkin-cli and the workstation.

#include <filesystem>
#include <string>

namespace puttkin {

/// Absolute path of a bundled resource, e.g. "models/blade_putter.json". Throws
/// std::runtime_error naming the places searched when it is nowhere.
std::filesystem::path findResource(const std::string& relative);

/// The bundled sample session's session.json: "samples/session/session.json" as
/// findResource() looks for it, then the build tree's sample-session folder. Throws
/// std::runtime_error naming the places searched.
std::filesystem::path findSampleSession();

}  // namespace puttkin
