// libFuzzer target for readViconCsv.

#include "core/io/marker_readers.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace puttkin;
  fuzz::readIgnoringReadErrors(
      data, size, [](std::string_view content) { io::readViconCsv(content, "fuzz-input"); });
  return 0;
}
