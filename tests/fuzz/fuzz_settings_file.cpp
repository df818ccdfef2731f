// libFuzzer target for parseSettings: any input either parses or throws ReadError, and what
// parses formats to a text that parses back to the same text (the GUI saves what it loaded).

#include <cstdlib>
#include <string>

#include "core/session/settings_file.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace puttkin;
  fuzz::readIgnoringReadErrors(data, size, [](std::string_view content) {
    const analysis::AnalysisSettings settings = io::parseSettings(content, "fuzz-input");
    const std::string text = io::formatSettings(settings);
    if (io::formatSettings(io::parseSettings(text, "formatted")) != text) std::abort();
  });
  return 0;
}
