#pragma once
// Where a recording came from and what the reader noticed on the way in.

#include <cstddef>
#include <string>
#include <vector>

namespace puttkin {

/// A non-fatal observation made while reading a file ("3 packets dropped, filled by
/// interpolation"). `line` is 1-based (0 when the warning is not about one line);
/// `byteOffset` is used by binary formats instead (npos when unused).
struct ReadWarning {
  static constexpr std::size_t kNoOffset = static_cast<std::size_t>(-1);
  std::size_t line = 0;
  std::size_t byteOffset = kNoOffset;
  std::string message;
};

/// File, detected format and the reader's warnings; carried by every recording.
struct Provenance {
  std::string file;    ///< path or name as given to the reader
  std::string format;  ///< detected format id, see core/io/file_format.h
  std::vector<ReadWarning> warnings;

  void warn(std::string message, std::size_t line = 0) {
    warnings.push_back({line, ReadWarning::kNoOffset, std::move(message)});
  }
  void warnAtOffset(std::string message, std::size_t byteOffset) {
    warnings.push_back({0, byteOffset, std::move(message)});
  }
};

}  // namespace puttkin
