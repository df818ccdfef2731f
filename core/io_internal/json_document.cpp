#include "core/io_internal/json_document.h"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "core/common/settings_schema.h"
#include "core/io/read_error.h"

namespace puttkin::io::json {
namespace {

/// Builds the document from nlohmann's SAX events, knowing the key path of the value being
/// parsed ("trials[2].phases.top_s"), so that an error names it. A repeated key keeps its first
/// place and its last value, as nlohmann's own parser does.
class DocumentBuilder {
 public:
  explicit DocumentBuilder(const std::string& fileName) : fileName_(fileName) {}

  Json take() { return std::move(document_); }

  bool null() { return put(nullptr); }
  bool boolean(bool value) { return put(value); }
  bool number_integer(Json::number_integer_t value) { return put(value); }
  bool number_unsigned(Json::number_unsigned_t value) { return put(value); }
  bool number_float(Json::number_float_t value, const Json::string_t&) { return put(value); }
  bool string(Json::string_t& value) { return put(std::move(value)); }
  bool binary(Json::binary_t& value) { return put(Json::binary(std::move(value))); }
  bool start_object(std::size_t) { return open(Json::object(), false); }
  bool start_array(std::size_t) { return open(Json::array(), true); }
  bool key(Json::string_t& key) {
    levels_.back().key = std::move(key);
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  /// Throws the ReadError for what the parser refused: a number beyond the doubles (406,
  /// whose token the parser hands over) with its key path, a syntax error at its byte offset.
  bool parse_error(std::size_t, const std::string& lastToken, const Json::exception& error) {
    constexpr int kNumberOverflow = 406;
    if (error.id == kNumberOverflow) {
      throw ReadError::atLine(fileName_, 0, path() + ": number out of range (" + lastToken + ")");
    }
    if (const auto* syntax = dynamic_cast<const Json::parse_error*>(&error)) {
      // nlohmann counts bytes from 1 (the byte it stopped at); ReadError counts from 0.
      const std::size_t offset = syntax->byte > 0 ? syntax->byte - 1 : 0;
      std::string reason = syntax->what();
      const std::size_t start = reason.find("parse error");
      if (start != std::string::npos) reason = reason.substr(start);
      throw ReadError::atOffset(fileName_, offset, "JSON " + reason);
    }
    throw ReadError::atLine(fileName_, 0, path() + ": JSON " + error.what());
  }

 private:
  struct Level {
    Json* container = nullptr;
    bool array = false;
    std::string key;  ///< in an object: the key of the value being parsed
  };

  /// Places `value` where the parser is and returns it. The containers above it do not grow
  /// while it is open, so the pointers to them stay valid.
  Json& place(Json value) {
    if (levels_.empty()) {
      document_ = std::move(value);
      return document_;
    }
    Level& level = levels_.back();
    if (level.array) {
      level.container->push_back(std::move(value));
      return level.container->back();
    }
    Json& slot = (*level.container)[level.key];
    slot = std::move(value);
    return slot;
  }

  bool put(Json value) {
    place(std::move(value));
    return true;
  }

  bool open(Json container, bool array) {
    Json& placed = place(std::move(container));
    levels_.push_back({&placed, array, {}});
    return true;
  }

  bool close() {
    levels_.pop_back();
    return true;
  }

  std::string path() const {
    std::string text;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      const Level& level = levels_[i];
      if (level.array) {
        // An open container is already in its array; the value being parsed is not yet.
        const std::size_t size = level.container->size();
        const bool inner = i + 1 < levels_.size();
        text += "[" + std::to_string(inner ? size - 1 : size) + "]";
      } else {
        text = settings::joinKey(text, level.key);
      }
    }
    return text.empty() ? "(top level)" : text;
  }

  const std::string& fileName_;
  Json document_;
  std::vector<Level> levels_;
};

}  // namespace

Json parseObject(std::string_view text, const std::string& fileName) {
  DocumentBuilder builder(fileName);
  try {
    Json::sax_parse(text.begin(), text.end(), &builder);
  } catch (const Json::exception& error) {
    throw ReadError::atLine(fileName, 0, "(top level): JSON " + std::string(error.what()));
  }
  Json document = builder.take();
  if (!document.is_object()) {
    throw ReadError::atLine(fileName, 0, "(top level): expected a JSON object");
  }
  return document;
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
          fileName, 0,
          settings::joinKey(path, it.key()) + ": unknown key (expected " + listText(known) + ")");
    }
  }
}

}  // namespace puttkin::io::json
