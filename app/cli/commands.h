#pragma once
// The subcommands of puttkin-cli. Each takes its own arguments (after the command name)
// and returns the process exit code; errors go to stderr.

#include <string>
#include <vector>

namespace puttkin::cli {

using Arguments = std::vector<std::string>;

int runAnalyze(const Arguments& arguments);
int runBatch(const Arguments& arguments);
int runInspect(const Arguments& arguments);
int runReport(const Arguments& arguments);
int runSimulate(const Arguments& arguments);

}  // namespace puttkin::cli
