#pragma once
// Shared body of the reader fuzz targets. A reader may throw ReadError on any input; any
// other exception, crash, sanitizer report or hang is a bug that the fuzzer reports.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/read_error.h"

namespace puttkin::fuzz {

template <typename Read>
void readIgnoringReadErrors(const std::uint8_t* data, std::size_t size, Read read) {
  const std::string_view content(reinterpret_cast<const char*>(data), size);
  try {
    read(content);
  } catch (const io::ReadError&) {
    // Expected for malformed input: the error carries file, line/offset and reason.
  }
}

}  // namespace puttkin::fuzz
