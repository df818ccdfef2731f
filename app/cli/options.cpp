#include "app/cli/options.h"

#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>

namespace puttkin::cli {

OptionParser::OptionParser(std::string command, std::string usage)
    : command_(std::move(command)), usage_(std::move(usage)) {}

const bool* OptionParser::flag(const std::string& name, const std::string& help) {
  bool* value = &flags_.emplace_back(false);
  options_.push_back({name, "", help, Kind::Flag, value});
  return value;
}

const std::optional<double>* OptionParser::number(const std::string& name,
                                                  const std::string& metavar,
                                                  const std::string& help) {
  auto* value = &numbers_.emplace_back();
  Option option{name, metavar, help, Kind::Number};
  option.numberValue = value;
  options_.push_back(option);
  return value;
}

const std::optional<std::string>* OptionParser::text(const std::string& name,
                                                     const std::string& metavar,
                                                     const std::string& help) {
  auto* value = &texts_.emplace_back();
  Option option{name, metavar, help, Kind::Text};
  option.textValue = value;
  options_.push_back(option);
  return value;
}

const std::vector<std::string>* OptionParser::repeated(const std::string& name,
                                                       const std::string& metavar,
                                                       const std::string& help) {
  auto* value = &lists_.emplace_back();
  Option option{name, metavar, help, Kind::Repeated};
  option.repeatedValue = value;
  options_.push_back(option);
  return value;
}

const std::vector<std::string>* OptionParser::positionals(const std::string& metavar,
                                                          std::size_t minCount,
                                                          std::size_t maxCount) {
  positionals_ = &lists_.emplace_back();
  positionalMetavar_ = metavar;
  minPositionals_ = minCount;
  maxPositionals_ = maxCount;
  return positionals_;
}

std::string OptionParser::help() const {
  std::ostringstream text;
  text << "usage: puttkin-cli " << command_ << ' ' << usage_ << "\n\noptions:\n";
  for (const Option& option : options_) {
    std::string left = option.name + (option.metavar.empty() ? "" : " " + option.metavar);
    left.resize(std::max<std::size_t>(left.size() + 2, 24), ' ');
    text << "  " << left << option.help << '\n';
  }
  text << "  --help                  show this help\n";
  return text.str();
}

int OptionParser::usageError(const std::string& message) const {
  std::cerr << "puttkin-cli " << command_ << ": " << message << "\n"
            << "usage: puttkin-cli " << command_ << ' ' << usage_ << '\n';
  return 2;
}

std::optional<int> OptionParser::parse(const std::vector<std::string>& arguments) {
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if (argument == "--help" || argument == "-h") {
      std::cout << help();
      return 0;
    }
    if (argument.size() < 2 || argument.compare(0, 2, "--") != 0) {
      if (!positionals_ || positionals_->size() >= maxPositionals_) {
        return usageError("unexpected argument '" + argument + "'");
      }
      positionals_->push_back(argument);
      continue;
    }
    Option* option = nullptr;
    for (Option& candidate : options_) {
      if (candidate.name == argument) option = &candidate;
    }
    if (!option) return usageError("unknown option '" + argument + "'");
    if (option->kind == Kind::Flag) {
      *option->flagValue = true;
      continue;
    }
    if (i + 1 >= arguments.size()) return usageError(argument + " needs a value");
    const std::string& value = arguments[++i];
    switch (option->kind) {
      case Kind::Number: {
        double number = 0.0;
        const auto [end, error] =
            std::from_chars(value.data(), value.data() + value.size(), number);
        if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(number)) {
          return usageError(argument + ": '" + value + "' is not a number");
        }
        *option->numberValue = number;
        break;
      }
      case Kind::Text: *option->textValue = value; break;
      case Kind::Repeated: option->repeatedValue->push_back(value); break;
      case Kind::Flag: break;
    }
  }
  if (positionals_ && positionals_->size() < minPositionals_) {
    return usageError("missing " + positionalMetavar_);
  }
  return std::nullopt;
}

}  // namespace puttkin::cli
