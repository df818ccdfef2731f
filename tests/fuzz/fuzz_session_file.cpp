// libFuzzer target for parseSession: any input either parses or throws ReadError, and what
// parses formats to a text that parses back to the same text (the workstation saves what it
// opened).

#include <cstdlib>
#include <string>

#include "core/session/session_file.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace puttkin;
  fuzz::readIgnoringReadErrors(data, size, [](std::string_view content) {
    const io::Session session = io::parseSession(content, "fuzz-input");
    const std::string text = io::formatSession(session);
    if (io::formatSession(io::parseSession(text, "formatted")) != text) std::abort();
  });
  return 0;
}
