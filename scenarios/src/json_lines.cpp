#include "json_lines.h"

#include <cctype>
#include <nlohmann/json.hpp>

namespace lgt::scenarios::internal {

TextPos position_of(const std::string& text, std::size_t offset) {
  TextPos p{1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

std::string pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

namespace {

// A recursive scanner over text that nlohmann has already accepted; it only needs to find
// where values and keys start, so it never reports errors (it stops at anything odd).
class Scanner {
 public:
  Scanner(const std::string& text, std::map<std::string, TextPos>& out) : t_(text), out_(out) {}

  void root() {
    skip_ws();
    out_[""] = position_of_here();
    value("", 0);
  }

 private:
  void skip_ws() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) advance();
  }
  void advance() {
    if (t_[i_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++i_;
  }
  TextPos position_of_here() const { return {line_, col_}; }

  // Returns the decoded string; i_ is on the opening quote.
  std::string string_token() {
    const std::size_t start = i_;
    advance();
    while (i_ < t_.size() && t_[i_] != '"') {
      if (t_[i_] == '\\' && i_ + 1 < t_.size()) advance();
      advance();
    }
    if (i_ < t_.size()) advance();
    try {
      return nlohmann::json::parse(t_.substr(start, i_ - start)).get<std::string>();
    } catch (const std::exception&) {
      return t_.substr(start + 1, i_ - start - 2);
    }
  }

  void value(const std::string& ptr, int depth) {
    if (i_ >= t_.size() || depth > 200) return;
    const char c = t_[i_];
    if (c == '{') {
      advance();
      skip_ws();
      while (i_ < t_.size() && t_[i_] == '"') {
        const TextPos at = position_of_here();
        const std::string key = string_token();
        const std::string child = ptr + "/" + pointer_token(key);
        out_[child] = at;
        skip_ws();
        if (i_ < t_.size() && t_[i_] == ':') advance();
        skip_ws();
        value(child, depth + 1);
        skip_ws();
        if (i_ < t_.size() && t_[i_] == ',') {
          advance();
          skip_ws();
        }
      }
      if (i_ < t_.size() && t_[i_] == '}') advance();
    } else if (c == '[') {
      advance();
      skip_ws();
      for (int n = 0; i_ < t_.size() && t_[i_] != ']'; ++n) {
        const std::string child = ptr + "/" + std::to_string(n);
        out_[child] = position_of_here();
        const std::size_t before = i_;
        value(child, depth + 1);
        skip_ws();
        if (i_ < t_.size() && t_[i_] == ',') {
          advance();
          skip_ws();
        }
        if (i_ == before) return;  // not valid JSON after all
      }
      if (i_ < t_.size()) advance();
    } else if (c == '"') {
      string_token();
    } else {
      while (i_ < t_.size() && t_[i_] != ',' && t_[i_] != '}' && t_[i_] != ']' &&
             !std::isspace(static_cast<unsigned char>(t_[i_]))) {
        advance();
      }
    }
  }

  const std::string& t_;
  std::map<std::string, TextPos>& out_;
  std::size_t i_ = 0;
  int line_ = 1, col_ = 1;
};

}  // namespace

JsonLineIndex::JsonLineIndex(const std::string& text) { Scanner(text, pos_).root(); }

int JsonLineIndex::line_of(const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    const auto it = pos_.find(p);
    if (it != pos_.end()) return it->second.line;
    if (p.empty()) return 0;
    p.resize(p.rfind('/'));
  }
}

std::string last_key_before(const std::string& text, std::size_t offset) {
  // Walk forward tracking strings; a string followed by ':' is a key.
  std::string last;
  const std::size_t end = std::min(offset, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] != '"') continue;
    std::size_t j = i + 1;
    while (j < text.size() && text[j] != '"' && text[j] != '\n') {
      if (text[j] == '\\') ++j;
      ++j;
    }
    if (j >= text.size() || text[j] != '"') break;
    std::size_t k = j + 1;
    while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
    // Only keys read completely before the failure: the token the parser choked on is not one.
    if (k < text.size() && text[k] == ':' && j + 1 < end) last = text.substr(i + 1, j - i - 1);
    i = j;
  }
  return last;
}

}  // namespace lgt::scenarios::internal
