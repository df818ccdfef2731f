#pragma once
// One descriptor per setting (docs/SETTINGS.md): its key path, kind, unit, range, label,
// meaning and enum names, and how to read and write it on its settings struct. Each layer
// declares the schema of its own settings struct next to the struct; the settings document
// composes the sections (section()); the reader, the writer, the checker, the settings panel
// and the key tables of docs/SETTINGS.md all walk the same descriptors, so a setting is
// described once. Defaults are the struct's own member initialisers.
//
// No Qt, no JSON library: plain data and std::function accessors. Threads: a schema is built
// once (a function-local static) and immutable afterwards; call its accessors from any thread.

#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace puttkin::settings {

/// How a field is stored and written.
enum class FieldKind {
  Number,   ///< double, a finite JSON number
  Integer,  ///< int, a JSON integer
  Count,    ///< std::size_t, a JSON integer >= 0
  Switch,   ///< bool, true or false
  Choice,   ///< an enum, one of its names (Field::choices)
  Text,     ///< std::string
};

/// Whether a kind holds whole numbers only (Integer, Count).
inline bool isWhole(FieldKind kind) {
  return kind == FieldKind::Integer || kind == FieldKind::Count;
}

/// One end of a range: the value and whether it belongs to the range.
struct Bound {
  double value = 0.0;
  bool inclusive = true;
};

/// The values a number may take: an optional lower and upper end, each open or closed.
struct Range {
  std::optional<Bound> lower;
  std::optional<Bound> upper;

  static Range any() { return {}; }
  static Range positive() { return {Bound{0.0, false}, std::nullopt}; }
  static Range nonNegative() { return {Bound{0.0, true}, std::nullopt}; }
  static Range atLeast(double value) { return {Bound{value, true}, std::nullopt}; }
  static Range between(Bound lower, Bound upper) { return {lower, upper}; }

  bool contains(double value) const;
  /// For people: "> 0", ">= 0", "[0, 1]", "(0, 1]"; empty for any value.
  std::string text() const;
  /// Why `value` is outside, e.g. "must be > 0, found 0.0", "must lie in [0, 1], found 1.5",
  /// "must be at least 3, found 2" (whole kinds); empty when it is inside.
  std::string problem(double value, FieldKind kind) const;
};

/// One value of an enum field: the enum's underlying value and the file's name of it.
struct ChoiceName {
  int value = 0;
  const char* name = "";
};

/// A problem with settings: the key path it is about and why ("must be > 0, found 0.0").
struct Problem {
  std::string keyPath;
  std::string reason;

  /// "keyPath: reason" (the reason alone for an empty key path).
  std::string text() const;
};

/// The shortest text that reads back to the same double ("0", "0.5", "1e-06").
std::string shortestText(double value);

/// A number as the settings file writes it: the shortest form that reads back to the same
/// double, with ".0" on whole values ("0.0", "0.5", "1e-06"); "nan", "inf", "-inf".
std::string numberText(double value);

/// `path` + "." + `key`, or `key` alone for an empty path.
std::string joinKey(const std::string& path, const std::string& key);

/// What the panel and the documentation say of a field. `label` is short (a row of the
/// panel: "lower", "max evaluations"); `meaning` is the one short explanation (a tooltip, the
/// table of docs/SETTINGS.md); `step` is one arrow press in the panel, in the file's unit.
struct Description {
  const char* label = "";
  const char* unit = "";  ///< the file's unit ("rad/s", "m/s^2"); empty for none
  Range range;
  double step = 0.0;  ///< numbers only
  const char* meaning = "";
};

/// A titled part of a schema: the fields under one key prefix ("bounds"), a group of the
/// settings panel and a section of the documentation.
struct Group {
  std::string keyPrefix;  ///< empty for the fields at the top of the struct
  std::string title;      ///< "Parameter bounds"
  std::string summary;    ///< one sentence for the documentation; may be empty
};

/// One setting of the struct `S`. number/setNumber serve every kind but Text (a Switch is 0
/// or 1, a Choice its underlying value, exactly representable); text/setText serve Text.
template <typename S>
struct Field {
  std::string key;  ///< the key path in S, the file's keys joined by '.'
  FieldKind kind = FieldKind::Number;
  std::size_t group = 0;  ///< index into Schema::groups
  std::string caption;    ///< heading of rows that belong together ("gravity norm"), or empty
  Description description;
  std::vector<ChoiceName> choices;  ///< Choice only, in the order shown

  std::function<double(const S&)> number;
  std::function<void(S&, double)> setNumber;
  std::function<std::string(const S&)> text;
  std::function<void(S&, const std::string&)> setText;

  /// The name of a Choice's value, or nullptr when it has none.
  const char* choiceName(int value) const {
    for (const ChoiceName& choice : choices) {
      if (choice.value == value) return choice.name;
    }
    return nullptr;
  }
};

/// A check across fields, reported at `keyPath`: the reason of a problem, or nothing.
template <typename S>
struct Rule {
  std::string keyPath;
  std::string description;  ///< for the documentation, e.g. "lower <= upper"
  std::function<std::optional<std::string>(const S&)> reason;
  std::size_t position = 0;  ///< checked after the fields before this index
};

template <typename S>
struct Schema {
  std::vector<Group> groups;
  std::vector<Field<S>> fields;  ///< in file order
  std::vector<Rule<S>> rules;

  const Field<S>* find(const std::string& key) const {
    for (const Field<S>& field : fields) {
      if (field.key == key) return &field;
    }
    return nullptr;
  }
};

namespace detail {

template <typename T>
constexpr FieldKind kindOf() {
  if constexpr (std::is_same_v<T, double>) {
    return FieldKind::Number;
  } else if constexpr (std::is_same_v<T, int>) {
    return FieldKind::Integer;
  } else if constexpr (std::is_same_v<T, std::size_t>) {
    return FieldKind::Count;
  } else if constexpr (std::is_same_v<T, bool>) {
    return FieldKind::Switch;
  } else if constexpr (std::is_same_v<T, std::string>) {
    return FieldKind::Text;
  } else {
    static_assert(std::is_enum_v<T>, "a setting is a double, int, size_t, bool, string or enum");
    return FieldKind::Choice;
  }
}

}  // namespace detail

/// Declares the fields of `S` in file order, under the current group and caption.
template <typename S>
class SchemaBuilder {
 public:
  /// Starts a group; the fields after it until the next belong to it.
  void group(std::string keyPrefix, std::string title, std::string summary = {}) {
    schema_.groups.push_back({std::move(keyPrefix), std::move(title), std::move(summary)});
    caption_.clear();
  }
  /// The heading of the rows that follow (a band's "lower" and "upper"), until endCaption().
  void caption(std::string caption) { caption_ = std::move(caption); }
  void endCaption() { caption_.clear(); }

  /// A field at `key`; `access(settings)` returns a reference to its member (for a const
  /// or a mutable S). `choices` for an enum only.
  template <typename Access>
  void add(const std::string& key, Access access, Description description,
           std::vector<ChoiceName> choices = {}) {
    using T = std::decay_t<decltype(access(std::declval<S&>()))>;
    Field<S> field;
    field.key = key;
    field.kind = detail::kindOf<T>();
    field.group = schema_.groups.empty() ? 0 : schema_.groups.size() - 1;
    field.caption = caption_;
    field.description = description;
    field.choices = std::move(choices);
    if constexpr (std::is_same_v<T, std::string>) {
      field.text = [access](const S& s) { return access(s); };
      field.setText = [access](S& s, const std::string& value) { access(s) = value; };
    } else if constexpr (std::is_enum_v<T>) {
      using Underlying = std::underlying_type_t<T>;
      field.number = [access](const S& s) { return static_cast<double>(Underlying(access(s))); };
      field.setNumber = [access](S& s, double value) {
        access(s) = static_cast<T>(static_cast<Underlying>(value));
      };
    } else if constexpr (std::is_same_v<T, bool>) {
      field.number = [access](const S& s) { return access(s) ? 1.0 : 0.0; };
      field.setNumber = [access](S& s, double value) { access(s) = value != 0.0; };
    } else {
      field.number = [access](const S& s) { return static_cast<double>(access(s)); };
      field.setNumber = [access](S& s, double value) { access(s) = static_cast<T>(value); };
    }
    schema_.fields.push_back(std::move(field));
  }

  /// A check across the fields declared so far, reported at `keyPath`.
  void rule(std::string keyPath, std::string description,
            std::function<std::optional<std::string>(const S&)> reason) {
    schema_.rules.push_back(
        {std::move(keyPath), std::move(description), std::move(reason), schema_.fields.size()});
  }

  /// Appends the schema of the member `member` under `key` (a section of a document, a
  /// nested struct): its groups, fields and rules with their keys prefixed.
  template <typename Inner>
  void section(const std::string& key, Inner S::*member, const Schema<Inner>& inner) {
    const std::size_t groupOffset = schema_.groups.size();
    const std::size_t fieldOffset = schema_.fields.size();
    for (const Group& group : inner.groups) {
      schema_.groups.push_back({joinKey(key, group.keyPrefix), group.title, group.summary});
    }
    for (const Field<Inner>& field : inner.fields) {
      Field<S> outer;
      outer.key = joinKey(key, field.key);
      outer.kind = field.kind;
      outer.group = groupOffset + field.group;
      outer.caption = field.caption;
      outer.description = field.description;
      outer.choices = field.choices;
      if (field.number) {
        outer.number = [member, get = field.number](const S& s) { return get(s.*member); };
        outer.setNumber = [member, set = field.setNumber](S& s, double v) { set(s.*member, v); };
      }
      if (field.text) {
        outer.text = [member, get = field.text](const S& s) { return get(s.*member); };
        outer.setText = [member, set = field.setText](S& s, const std::string& v) {
          set(s.*member, v);
        };
      }
      schema_.fields.push_back(std::move(outer));
    }
    for (const Rule<Inner>& rule : inner.rules) {
      schema_.rules.push_back(
          {joinKey(key, rule.keyPath), rule.description,
           [member, reason = rule.reason](const S& s) { return reason(s.*member); },
           fieldOffset + rule.position});
    }
    caption_.clear();
  }

  Schema<S> take() { return std::move(schema_); }

 private:
  Schema<S> schema_;
  std::string caption_;
};

/// The key path and its accessor for SchemaBuilder::add: `PUTTKIN_SETTING(bounds.beta_rad_s)`
/// is the key "bounds.beta_rad_s" and the member `s.bounds.beta_rad_s`, spelled once so the
/// two cannot differ (the file's keys are the C++ member names).
#define PUTTKIN_SETTING(path)   \
#path, [](auto& s) -> auto& { \
    return s.path;              \
  }

/// The problem of one field's value, or nothing: a number that is not finite or outside its
/// range, a whole number outside its range, an enum value without a name.
template <typename S>
std::optional<std::string> fieldProblem(const Field<S>& field, const S& settings) {
  switch (field.kind) {
    case FieldKind::Number: {
      const double value = field.number(settings);
      if (!std::isfinite(value)) return "expected a finite number, found " + numberText(value);
      [[fallthrough]];
    }
    case FieldKind::Integer:
    case FieldKind::Count: {
      std::string reason = field.description.range.problem(field.number(settings), field.kind);
      if (!reason.empty()) return reason;
      return std::nullopt;
    }
    case FieldKind::Choice: {
      const int value = static_cast<int>(field.number(settings));
      if (field.choiceName(value) == nullptr) {
        return "not a known value (" + std::to_string(value) + ")";
      }
      return std::nullopt;
    }
    case FieldKind::Switch:
    case FieldKind::Text: return std::nullopt;
  }
  return std::nullopt;
}

/// The first problem of `settings` against `schema`, in file order (each rule after the
/// fields declared before it), or nothing when they are valid.
template <typename S>
std::optional<Problem> firstProblem(const Schema<S>& schema, const S& settings) {
  std::size_t nextRule = 0;
  for (std::size_t index = 0; index <= schema.fields.size(); ++index) {
    for (; nextRule < schema.rules.size() && schema.rules[nextRule].position <= index; ++nextRule) {
      const Rule<S>& rule = schema.rules[nextRule];
      if (auto reason = rule.reason(settings)) return Problem{rule.keyPath, *reason};
    }
    if (index == schema.fields.size()) break;
    const Field<S>& field = schema.fields[index];
    if (auto reason = fieldProblem(field, settings)) return Problem{field.key, *reason};
  }
  return std::nullopt;
}

/// Throws std::invalid_argument("`context`: " + the first problem's text) when `settings`
/// break `schema` (firstProblem()): the guard of a library function taking a settings struct.
template <typename S>
void requireValid(const Schema<S>& schema, const S& settings, const std::string& context) {
  if (const std::optional<Problem> problem = firstProblem(schema, settings)) {
    throw std::invalid_argument(context + ": " + problem->text());
  }
}

/// The value of `field` in `settings` as the documentation and the panel show it: "0.1",
/// "true", "\"interval-mean\"", "\"head\"".
template <typename S>
std::string valueText(const Field<S>& field, const S& settings) {
  switch (field.kind) {
    case FieldKind::Number: return numberText(field.number(settings));
    case FieldKind::Integer:
    case FieldKind::Count: return std::to_string(static_cast<long long>(field.number(settings)));
    case FieldKind::Switch: return field.number(settings) != 0.0 ? "true" : "false";
    case FieldKind::Choice: {
      const char* name = field.choiceName(static_cast<int>(field.number(settings)));
      return name == nullptr ? "?" : "\"" + std::string(name) + "\"";
    }
    case FieldKind::Text: return "\"" + field.text(settings) + "\"";
  }
  return {};
}

/// True when `field` has the same value in `a` and `b` (doubles compared exactly).
template <typename S>
bool sameValue(const Field<S>& field, const S& a, const S& b) {
  return field.kind == FieldKind::Text ? field.text(a) == field.text(b)
                                       : field.number(a) == field.number(b);
}

/// True when every field has the same value in `a` and `b` (doubles compared exactly).
template <typename S>
bool sameValues(const Schema<S>& schema, const S& a, const S& b) {
  for (const Field<S>& field : schema.fields) {
    if (!sameValue(field, a, b)) return false;
  }
  return true;
}

/// Copies the value of `field` from `from` into `to`.
template <typename S>
void copyValue(const Field<S>& field, const S& from, S& to) {
  if (field.kind == FieldKind::Text) {
    field.setText(to, field.text(from));
  } else {
    field.setNumber(to, field.number(from));
  }
}

/// The group whose key prefix is the longest that `keyPath` lies under.
template <typename S>
std::size_t groupOfKey(const Schema<S>& schema, const std::string& keyPath) {
  std::size_t best = 0;
  std::size_t bestLength = 0;
  for (std::size_t group = 0; group < schema.groups.size(); ++group) {
    const std::string& prefix = schema.groups[group].keyPrefix;
    const bool under = prefix.empty() || keyPath == prefix || keyPath.rfind(prefix + ".", 0) == 0;
    if (under && (prefix.size() >= bestLength)) {
      best = group;
      bestLength = prefix.size();
    }
  }
  return best;
}

/// The key tables of docs/SETTINGS.md: per group a heading "### `prefix`: title", its
/// summary, a table | key | unit | default | range | meaning | of its fields (keys relative
/// to the group's prefix, defaults from `defaults`), and its rules as "Checks: ...".
template <typename S>
std::string markdownTables(const Schema<S>& schema, const S& defaults) {
  std::string text;
  for (std::size_t group = 0; group < schema.groups.size(); ++group) {
    const Group& g = schema.groups[group];
    text += "### `" + g.keyPrefix + "`: " + g.title + "\n\n";
    if (!g.summary.empty()) text += g.summary + "\n\n";
    text += "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
    const std::size_t prefixLength = g.keyPrefix.empty() ? 0 : g.keyPrefix.size() + 1;
    for (const Field<S>& field : schema.fields) {
      if (field.group != group) continue;
      std::string range = field.description.range.text();
      if (field.kind == FieldKind::Choice) {
        for (const ChoiceName& choice : field.choices) {
          range += (range.empty() ? "`\"" : ", `\"") + std::string(choice.name) + "\"`";
        }
      }
      std::string meaning = field.description.meaning;
      for (std::size_t at = meaning.find('|'); at != std::string::npos;
           at = meaning.find('|', at + 2)) {
        meaning.insert(at, "\\");  // a table cell's "|" is "\|"
      }
      text += "| `" + field.key.substr(prefixLength) + "` | " + field.description.unit + " | `" +
              valueText(field, defaults) + "` | " + range + " | " + meaning + " |\n";
    }
    std::string checks;
    for (const Rule<S>& rule : schema.rules) {
      if (groupOfKey(schema, rule.keyPath) != group) continue;
      checks += (checks.empty() ? "" : "; ") + ("`" + rule.keyPath.substr(prefixLength) + "`: ") +
                rule.description;
    }
    if (!checks.empty()) text += "\nChecks: " + checks + ".\n";
    text += "\n";
  }
  return text;
}

}  // namespace puttkin::settings
