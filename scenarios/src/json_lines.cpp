#include "json_lines.h"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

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

bool parse_checked(const std::string& text, nlohmann::json* doc,
                   std::vector<JsonProblem>* problems) {
  using nlohmann::json;
  // JSON keeps only the last of two equal keys: the first would be ignored silently.
  std::vector<std::set<std::string>> keys;               // of each open object
  std::vector<std::pair<std::string, bool>> duplicates;  // key, at the top level
  const json::parser_callback_t cb = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty() &&
        !keys.back().insert(parsed.get<std::string>()).second) {
      duplicates.emplace_back(parsed.get<std::string>(), keys.size() == 1);
    }
    return true;
  };
  try {
    *doc = json::parse(text, cb);
  } catch (const json::parse_error& e) {
    // e.byte is 1-based: the byte at which the parser gave up.
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    const auto pos = position_of(text, offset);
    std::string what = e.what();
    const auto colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    const std::string key = last_key_before(text, offset);
    problems->push_back({pos.line, key.empty() ? "" : "/" + pointer_token(key),
                         "JSON syntax error at column " + std::to_string(pos.column) +
                             (key.empty() ? "" : " (in or after key '" + key + "')") + ": " +
                             what});
    return false;
  } catch (const json::out_of_range& e) {
    // nlohmann reports a number beyond double ("number overflow parsing '1e999'") without
    // a position: the number is found in the text instead.
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    const std::string number =
        open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const auto at = number.empty() ? std::string::npos : text.find(number);
    JsonProblem p;
    if (at != std::string::npos) {
      p.line = position_of(text, at).line;
      const std::string key = last_key_before(text, at);
      p.key = key.empty() ? "" : "/" + pointer_token(key);
    }
    p.message = "number " + (number.empty() ? std::string("") : number + " ") +
                "is beyond the range of a double";
    problems->push_back(p);
    return false;
  }
  const JsonLineIndex lines(text);
  for (const auto& [k, top] : duplicates) {
    const std::string pointer = top ? "/" + pointer_token(k) : "";
    problems->push_back({lines.line_of(pointer), pointer,
                         "key '" + k +
                             "' appears twice in one object (JSON would keep only the "
                             "last)"});
  }
  return true;
}

std::string type_name(const nlohmann::json& v) {
  if (v.is_number_integer()) return "an integer";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "a list";
  if (v.is_object()) return "an object";
  if (v.is_boolean()) return "a boolean";
  return "null";
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string did_you_mean(const std::string& key, const std::vector<std::string>& known) {
  std::string hint;
  for (const auto& k : known) {
    if (edit_distance(key, k) <= 2) hint = " (did you mean '" + k + "'?)";
  }
  return hint;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace lgt::scenarios::internal
