// Text into the HTML pages lgt writes (snapshots/index.html, report.html).
#pragma once

#include <string>
#include <string_view>

namespace lgt::core {

// & < > " as entities: safe inside element text and double-quoted attribute values.
std::string html_escape(std::string_view text);

}  // namespace lgt::core
