// puttkin-cli inspect FILE [--json] [--rate HZ]

#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/options.h"
#include "core/io/file_format.h"
#include "core/io/read_error.h"
#include "core/io/recording_summary.h"

namespace puttkin::cli {

int runInspect(const Arguments& arguments) {
  OptionParser parser("inspect", "FILE [--json] [--rate HZ]");
  const bool* json = parser.flag("--json", "print the summary as JSON");
  const std::optional<double>* rate_hz =
      parser.number("--rate", "HZ", "sample rate for files without a clock of their own");
  const std::vector<std::string>* files = parser.positionals("FILE", 1, 1);
  if (const auto exitCode = parser.parse(arguments)) return *exitCode;

  io::ImuReadOptions options;
  options.rate_hz = *rate_hz;
  try {
    const io::RecordingSummary summary =
        io::summarize(io::readRecordingFile(files->front(), options));
    std::cout << (*json ? io::toJson(summary) + "\n" : io::toText(summary));
    return 0;
  } catch (const io::ReadError& error) {
    std::cerr << "puttkin-cli inspect: " << error.what() << '\n';
    return 1;
  }
}

}  // namespace puttkin::cli
