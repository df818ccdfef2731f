#include "core/common/settings_schema.h"

#include <charconv>

namespace puttkin::settings {
namespace {

std::string foundText(double value, FieldKind kind) {
  if (isWhole(kind)) {
    return std::to_string(static_cast<long long>(value));
  }
  return numberText(value);
}

}  // namespace

bool Range::contains(double value) const {
  if (lower && !(lower->inclusive ? value >= lower->value : value > lower->value)) return false;
  if (upper && !(upper->inclusive ? value <= upper->value : value < upper->value)) return false;
  return true;
}

std::string Range::text() const {
  if (lower && upper) {
    return std::string(lower->inclusive ? "[" : "(") + shortestText(lower->value) + ", " +
           shortestText(upper->value) + (upper->inclusive ? "]" : ")");
  }
  if (lower) return std::string(lower->inclusive ? ">= " : "> ") + shortestText(lower->value);
  if (upper) return std::string(upper->inclusive ? "<= " : "< ") + shortestText(upper->value);
  return {};
}

std::string Range::problem(double value, FieldKind kind) const {
  if (contains(value)) return {};
  const std::string found = ", found " + foundText(value, kind);
  if (lower && !upper && lower->inclusive && isWhole(kind)) {
    return "must be at least " + shortestText(lower->value) + found;
  }
  if (lower && upper) return "must lie in " + text() + found;
  return "must be " + text() + found;
}

std::string Problem::text() const {
  return keyPath.empty() ? reason : keyPath + ": " + reason;
}

std::string shortestText(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

std::string numberText(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::string text = shortestText(value);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string joinKey(const std::string& path, const std::string& key) {
  if (path.empty()) return key;
  if (key.empty()) return path;
  return path + "." + key;
}

}  // namespace puttkin::settings
