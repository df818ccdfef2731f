#pragma once
// Runs the real puttkin-cli as a separate process, the way scripts run it.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ProcessResult {
  int exitCode = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `program arguments` through the shell; `program` defaults to puttkin-cli.
ProcessResult runCommand(const std::string& program, const std::string& arguments) {
  const auto errPath = std::filesystem::temp_directory_path() /
                       ("puttkin_cli_err_" + std::to_string(::getpid()) + ".txt");
  const std::string command = program + " " + arguments + " 2>" + errPath.string();
  ProcessResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream errFile(errPath);
  result.err.assign(std::istreambuf_iterator<char>(errFile), std::istreambuf_iterator<char>());
  std::filesystem::remove(errPath);
  return result;
}

ProcessResult runCli(const std::string& arguments) {
  return runCommand(PUTTKIN_CLI_PATH, arguments);
}

/// The cells of every line of a CSV file without quoted commas (the tables the CLI writes);
/// a trailing empty cell is left out, as std::getline leaves it.
std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(file, line)) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    std::string cell;
    while (std::getline(stream, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::string sample(const std::string& name) {
  return std::string(PUTTKIN_SAMPLE_SESSION_DIR) + "/" + name;
}

}  // namespace
