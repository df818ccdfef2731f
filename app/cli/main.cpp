// puttkin-cli: everything Puttkin does, headless, for scripts and batches.

#include <exception>
#include <functional>
#include <iostream>
#include <map>

#include "app/cli/commands.h"

namespace {

struct Command {
  std::function<int(const puttkin::cli::Arguments&)> run;
  const char* summary;
};

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> table = {
      {"analyze",
       {puttkin::cli::runAnalyze, "estimate one trial's trajectories (and validate with markers)"}},
      {"batch",
       {puttkin::cli::runBatch, "analyze every trial of a session on all cores, with tables"}},
      {"inspect", {puttkin::cli::runInspect, "describe a recording file before importing it"}},
#ifdef PUTTKIN_CLI_WITH_REPORT
      {"report",
       {puttkin::cli::runReport, "analyze a session and write the PDF report and CSV tables"}},
#endif
      {"simulate", {puttkin::cli::runSimulate, "write a simulated session of strokes with truth"}},
  };
  return table;
}

void printUsage(std::ostream& out) {
  out << "usage: puttkin-cli COMMAND [OPTIONS]   (puttkin-cli COMMAND --help for details)\n\n"
         "commands:\n";
  for (const auto& [name, command] : commands()) {
    out << "  " << name << std::string(12 - name.size(), ' ') << command.summary << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const puttkin::cli::Arguments arguments(argv + 1, argv + argc);
    if (arguments.empty()) {
      printUsage(std::cerr);
      return 2;
    }
    if (arguments.front() == "--help" || arguments.front() == "-h") {
      printUsage(std::cout);
      return 0;
    }
    if (arguments.front() == "--version") {
      std::cout << "puttkin-cli " << PUTTKIN_VERSION << '\n';
      return 0;
    }
    const auto command = commands().find(arguments.front());
    if (command == commands().end()) {
      std::cerr << "puttkin-cli: unknown command '" << arguments.front() << "'\n";
      printUsage(std::cerr);
      return 2;
    }
    return command->second.run({arguments.begin() + 1, arguments.end()});
  } catch (const std::exception& error) {
    std::cerr << "puttkin-cli: error: " << error.what() << '\n';
    return 1;
  }
}
