// The classic 5x7 bitmap font, ASCII 32..126: 5 columns per glyph, bit 0 = top row.
#pragma once

#include <cstdint>

namespace lgt::scenarios::internal {

inline constexpr int kGlyphW = 5, kGlyphH = 7;
// Columns of `c`; a blank glyph for characters outside 32..126.
const std::uint8_t* glyph(char c);

}  // namespace lgt::scenarios::internal
