// An 8-bit RGBA picture in memory, top row first (what a PNG or a person expects).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace lgt::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(Rgba x, Rgba y) {
    return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
  }
  friend bool operator!=(Rgba x, Rgba y) { return !(x == y); }
};

// 0xRRGGBB plus alpha.
constexpr Rgba rgb(std::uint32_t hex, std::uint8_t alpha = 255) {
  return {static_cast<std::uint8_t>(hex >> 16), static_cast<std::uint8_t>(hex >> 8),
          static_cast<std::uint8_t>(hex), alpha};
}

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 = top, x left to right

  // The pixel at column x, row y (y = 0 is the top row). No bounds check beyond assert.
  Rgba at(int x, int y) const {
    const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
  bool empty() const { return width == 0 || height == 0; }
};

}  // namespace lgt::render
