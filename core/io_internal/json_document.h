#pragma once
// The one strict reader of the JSON documents (settings, session, putter model): parsing with
// the key path of every value known, so that every error names its key. An internal header
// of io and session (core/CMakeLists.txt gives only those two its include root): its
// interface is nlohmann's JSON type, which stays out of core's public headers.
//
// Threads: pure functions; call them from any thread.

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace puttkin::io::json {

using Json = nlohmann::ordered_json;

/// Parses a document's text; `fileName` only labels errors. Throws ReadError: a syntax error
/// at its byte offset (0-based) with nlohmann's reason ("JSON parse error at line 1, column
/// 12: ..."); a number beyond the doubles naming its key path and the number
/// ("estimation.bounds.beta_rad_s.lower: number out of range (1e999)"); a top level that is
/// not an object ("(top level): expected a JSON object").
Json parseObject(std::string_view text, const std::string& fileName);

/// "a", "a or b", "a, b or c".
std::string listText(const std::vector<std::string>& items);

/// A JSON value quoted in an error message, shortened to about 40 characters.
std::string quoted(const Json& value);

/// Throws ReadError "path.key: unknown key (expected a, b or c)" for the first key of
/// `object` that is not in `known` (in the order given).
void rejectUnknownKeys(const Json& object, const std::string& path,
                       const std::vector<std::string>& known, const std::string& fileName);

}  // namespace puttkin::io::json
