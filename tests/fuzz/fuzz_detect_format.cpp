// libFuzzer target for format detection and dispatch (what `puttkin-cli inspect` runs).

#include "core/io/file_format.h"
#include "core/io/recording_summary.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace puttkin;
  fuzz::readIgnoringReadErrors(data, size, [](std::string_view content) {
    io::ImuReadOptions options;
    options.rate_hz = 100.0;
    const io::RecordingSummary summary =
        io::summarize(io::readRecording(content, "fuzz-input", options));
    (void)io::toJson(summary);
  });
  return 0;
}
