#include "problems.h"

#include <algorithm>

#include "lgt/maps/error.h"

namespace lgt::maps::internal {

std::size_t Problems::line_of(const pugi::xml_node& node) const {
  if (text_ == nullptr) return 0;
  if (line_starts_.empty()) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text_->size(); ++i) {
      if ((*text_)[i] == '\n') line_starts_.push_back(i + 1);
    }
  }
  const auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, node.offset_debug()));
  return static_cast<std::size_t>(
      std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) - line_starts_.begin());
}

void Problems::throw_if_any(const std::string& source) const {
  if (!messages_.empty()) throw_problems(source, messages_);
}

void throw_problems(const std::string& source, const std::vector<std::string>& messages) {
  constexpr std::size_t kShown = 8;
  std::string text = source + ": ";
  for (std::size_t i = 0; i < messages.size() && i < kShown; ++i) {
    if (i > 0) text += "; ";
    text += messages[i];
  }
  if (messages.size() > kShown) {
    text += "; (and " + std::to_string(messages.size() - kShown) + " more problems)";
  }
  throw InputError(text);
}

}  // namespace lgt::maps::internal
