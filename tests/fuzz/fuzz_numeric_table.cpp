// libFuzzer target for readNumericImuTable: with and without a user-supplied rate.

#include "core/io/imu_readers.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace puttkin;
  fuzz::readIgnoringReadErrors(
      data, size, [](std::string_view content) { io::readNumericImuTable(content, "fuzz-input"); });
  fuzz::readIgnoringReadErrors(data, size, [](std::string_view content) {
    io::ImuReadOptions options;
    options.rate_hz = 100.0;
    io::readNumericImuTable(content, "fuzz-input", options);
  });
  return 0;
}
