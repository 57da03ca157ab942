// Where things are in a JSON text: nlohmann::json keeps no positions, so manifests are
// scanned once more to map every value (by JSON pointer) to the line it starts on.
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace lgt::scenarios::internal {

struct TextPos {
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in bytes
};

// The line and column of byte `offset` (0-based) of `text`.
TextPos position_of(const std::string& text, std::size_t offset);

// JSON pointer ("/seeds/1") -> position of the member's key (for object members) or of the
// element (for array elements); "" -> the root value. `text` must be valid JSON.
class JsonLineIndex {
 public:
  explicit JsonLineIndex(const std::string& text);
  // The line of `pointer`, or of its nearest recorded ancestor; 0 when nothing matches.
  int line_of(const std::string& pointer) const;

 private:
  std::map<std::string, TextPos> pos_;
};

// The last object key that starts before byte `offset` ("" when none): a syntax error is
// reported next to the key it broke.
std::string last_key_before(const std::string& text, std::size_t offset);

// "/a~1b" escaping of one pointer token.
std::string pointer_token(const std::string& key);

// A problem of a JSON file (suite manifest, events file): its line (0 = unknown), the
// JSON pointer of the value ("" = the whole file) and what is wrong.
struct JsonProblem {
  int line = 0;
  std::string key;
  std::string message;
};

// Parses `text` and reports what nlohmann's parser would let pass or say without a
// position: a key twice in one object (JSON keeps the last: one problem each, the document
// still parses), a syntax error (line, column and the key it broke) and a number beyond a
// double (its line). Returns false when the text does not parse.
bool parse_checked(const std::string& text, nlohmann::json* doc,
                   std::vector<JsonProblem>* problems);

// "an integer", "a number", "a string", "a list", "an object", "a boolean", "null".
std::string type_name(const nlohmann::json& v);
// " (did you mean 'k'?)" for the first of `known` within two edits of `key`, else "".
std::string did_you_mean(const std::string& key, const std::vector<std::string>& known);
std::string join(const std::vector<std::string>& v);  // "a, b, c"

}  // namespace lgt::scenarios::internal
