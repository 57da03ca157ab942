// Collects every problem found in an input before throwing one lgt::InputError (private).
#pragma once

#include <pugixml.hpp>
#include <string>
#include <vector>

namespace lgt::maps::internal {

class Problems {
 public:
  // text: the parsed document, for line numbers (may be null; it must outlive this object).
  explicit Problems(const std::string* text = nullptr) : text_(text) {}

  void add(std::string message) { messages_.push_back(std::move(message)); }
  bool empty() const { return messages_.empty(); }
  const std::vector<std::string>& messages() const { return messages_; }
  // 1-based line of a node of a document parsed from the text (0 without text).
  std::size_t line_of(const pugi::xml_node& node) const;
  // Throws lgt::InputError "<source>: <problem>; <problem>; ... (and N more)" on one line.
  void throw_if_any(const std::string& source) const;

 private:
  const std::string* text_;
  mutable std::vector<std::size_t> line_starts_;
  std::vector<std::string> messages_;
};

// The same one-line message for a list of problems.
[[noreturn]] void throw_problems(const std::string& source,
                                 const std::vector<std::string>& messages);

}  // namespace lgt::maps::internal
