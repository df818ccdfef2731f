#pragma once
// A small command-line option parser for the subcommands: declare the options, then parse.
// The returned pointers stay valid for the parser's lifetime and are filled by parse().

#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace puttkin::cli {

class OptionParser {
 public:
  OptionParser(std::string command, std::string usage);

  const bool* flag(const std::string& name, const std::string& help);
  const std::optional<double>* number(const std::string& name, const std::string& metavar,
                                      const std::string& help);
  const std::optional<std::string>* text(const std::string& name, const std::string& metavar,
                                         const std::string& help);
  /// An option that may be given several times ("--imu shaft=a.txt --imu head=b.txt").
  const std::vector<std::string>* repeated(const std::string& name, const std::string& metavar,
                                           const std::string& help);
  const std::vector<std::string>* positionals(const std::string& metavar, std::size_t minCount,
                                              std::size_t maxCount);

  /// Parses the arguments. Returns nothing when the command should go on, otherwise the
  /// exit code to return: 0 after --help, 2 after a usage error (printed to stderr).
  std::optional<int> parse(const std::vector<std::string>& arguments);

  std::string help() const;

 private:
  enum class Kind { Flag, Number, Text, Repeated };
  struct Option {
    std::string name, metavar, help;
    Kind kind;
    bool* flagValue = nullptr;
    std::optional<double>* numberValue = nullptr;
    std::optional<std::string>* textValue = nullptr;
    std::vector<std::string>* repeatedValue = nullptr;
  };

  int usageError(const std::string& message) const;

  std::string command_, usage_;
  std::vector<Option> options_;
  std::deque<bool> flags_;
  std::deque<std::optional<double>> numbers_;
  std::deque<std::optional<std::string>> texts_;
  std::deque<std::vector<std::string>> lists_;
  std::vector<std::string>* positionals_ = nullptr;
  std::string positionalMetavar_;
  std::size_t minPositionals_ = 0, maxPositionals_ = 0;
};

}  // namespace puttkin::cli
