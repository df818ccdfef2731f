#include "core/io/json_document.h"

#include <algorithm>
#include <cstddef>

#include "core/io/read_error.h"

namespace puttkin::io::json {
namespace {

/// Follows the parser's events so that the key path of the value being parsed is known when
/// the parser refuses it ("trials[2].phases.top_s").
class KeyPathTracker {
 public:
  bool onEvent(Json::parse_event_t event, const Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start: levels_.push_back({false, {}, 0}); break;
      case Json::parse_event_t::array_start: levels_.push_back({true, {}, 0}); break;
      case Json::parse_event_t::key: levels_.back().key = parsed.get<std::string>(); break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        levels_.pop_back();
        advance();
        break;
      case Json::parse_event_t::value: advance(); break;
    }
    return true;  // keep every value
  }

  std::string path() const {
    std::string text;
    for (const Level& level : levels_) {
      text = level.array ? text + "[" + std::to_string(level.index) + "]" : join(text, level.key);
    }
    return text.empty() ? "(top level)" : text;
  }

 private:
  struct Level {
    bool array = false;
    std::string key;        ///< in an object: the key of the value being parsed
    std::size_t index = 0;  ///< in an array: the index of the value being parsed
  };

  void advance() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
  }

  std::vector<Level> levels_;
};

/// The number nlohmann quotes in "number overflow parsing '1e999'", or its whole message.
std::string overflowingNumber(const std::string& message) {
  const std::string marker = "parsing '";
  const std::size_t start = message.find(marker);
  if (start == std::string::npos) return message;
  const std::size_t begin = start + marker.size();
  const std::size_t end = message.find('\'', begin);
  return message.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

}  // namespace

Json parseObject(std::string_view text, const std::string& fileName) {
  KeyPathTracker tracker;
  Json document;
  try {
    document = Json::parse(text.begin(), text.end(),
                           [&tracker](int, Json::parse_event_t event, Json& parsed) {
                             return tracker.onEvent(event, parsed);
                           });
  } catch (const Json::parse_error& error) {
    // nlohmann counts bytes from 1 (the byte it stopped at); ReadError counts from 0.
    const std::size_t offset = error.byte > 0 ? error.byte - 1 : 0;
    std::string reason = error.what();
    const std::size_t start = reason.find("parse error");
    if (start != std::string::npos) reason = reason.substr(start);
    throw ReadError::atOffset(fileName, offset, "JSON " + reason);
  } catch (const Json::out_of_range& error) {
    throw ReadError::atLine(
        fileName, 0,
        tracker.path() + ": number out of range (" + overflowingNumber(error.what()) + ")");
  } catch (const Json::exception& error) {
    throw ReadError::atLine(fileName, 0, tracker.path() + ": JSON " + error.what());
  }
  if (!document.is_object()) {
    throw ReadError::atLine(fileName, 0, "(top level): expected a JSON object");
  }
  return document;
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string listText(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += i + 1 == items.size() ? " or " : ", ";
    text += items[i];
  }
  return text;
}

std::string quoted(const Json& value) {
  constexpr std::size_t kMaxLength = 40;
  std::string text = value.dump();
  if (text.size() > kMaxLength) text = text.substr(0, kMaxLength) + "...";
  return text;
}

void rejectUnknownKeys(const Json& object, const std::string& path,
                       const std::vector<std::string>& known, const std::string& fileName) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) == known.end()) {
      throw ReadError::atLine(
          fileName, 0, join(path, it.key()) + ": unknown key (expected " + listText(known) + ")");
    }
  }
}

}  // namespace puttkin::io::json
