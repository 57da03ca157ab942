// Where things are in a JSON text: nlohmann::json keeps no positions, so manifests are
// scanned once more to map every value (by JSON pointer) to the line it starts on.
#pragma once

#include <cstddef>
#include <map>
#include <string>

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

}  // namespace lgt::scenarios::internal
