#pragma once
// Helpers shared by the tests: where the external real files are, and skipping when absent.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace puttkin::test {

/// Absolute path of a file under ../shared/data/external (set by CMake).
inline std::filesystem::path externalData(const std::string& relative) {
  return std::filesystem::path(PUTTKIN_EXTERNAL_DATA_DIR) / relative;
}

}  // namespace puttkin::test

/// Skips the current test (with the reason printed) when an external file is absent.
#define PUTTKIN_REQUIRE_EXTERNAL(path)                                  \
  do {                                                                  \
    if (!std::filesystem::exists(path)) {                               \
      GTEST_SKIP() << "external test data absent: " << (path).string(); \
    }                                                                   \
  } while (false)
