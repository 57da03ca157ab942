#include "lgt/render/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "font.h"
#include "lgt/maps/error.h"
#include "lgt/render/scene_renderer.h"

namespace lgt::render {

Canvas::Canvas(int width, int height, Rgba background, float text_px) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw InputError("canvas: size " + std::to_string(width) + " x " + std::to_string(height) +
                     " px is outside 1..16384");
  }
  image_.width = width;
  image_.height = height;
  image_.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  background.a = 255;
  for (std::size_t i = 0; i < image_.rgba.size(); i += 4) {
    image_.rgba[i] = background.r;
    image_.rgba[i + 1] = background.g;
    image_.rgba[i + 2] = background.b;
    image_.rgba[i + 3] = 255;
  }
  font_ = std::make_unique<internal::FontAtlas>(kDefaultFontPath, std::vector<float>{text_px});
}

Canvas::~Canvas() = default;

void Canvas::set(int x, int y, Rgba c) {
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
  std::uint8_t* p = &image_.rgba[(static_cast<std::size_t>(y) * image_.width + x) * 4];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = 255;
}

void Canvas::rect(int x0, int y0, int x1, int y1, Rgba c) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image_.width - 1);
  y1 = std::min(y1, image_.height - 1);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) set(x, y, c);
  }
}

void Canvas::line(int x0, int y0, int x1, int y1, Rgba c, int radius, int dash) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (int n = 0;; ++n) {
    if (dash <= 0 || (n / dash) % 2 == 0) {
      rect(x0 - radius, y0 - radius, x0 + radius, y0 + radius, c);
    }
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

void Canvas::disc(int cx, int cy, int radius, Rgba c) {
  for (int y = -radius; y <= radius; ++y) {
    for (int x = -radius; x <= radius; ++x) {
      if (x * x + y * y <= radius * radius) set(cx + x, cy + y, c);
    }
  }
}

void Canvas::text(int x, int y, const std::string& s, Rgba c, bool vertical) {
  // The glyphs' coverage in text-local pixels (u along the text, v down from its top),
  // blended into the picture at (x + u, y + v), or turned: (x + v, y - u).
  font_->rasterize(s, 0, [&](int u, int v, float coverage) {
    const int px = vertical ? x + v : x + u, py = vertical ? y - u : y + v;
    if (px < 0 || py < 0 || px >= image_.width || py >= image_.height || coverage <= 0.0f) return;
    std::uint8_t* p = &image_.rgba[(static_cast<std::size_t>(py) * image_.width + px) * 4];
    const float a = std::min(1.0f, coverage);
    p[0] = static_cast<std::uint8_t>(std::lround(c.r * a + p[0] * (1.0f - a)));
    p[1] = static_cast<std::uint8_t>(std::lround(c.g * a + p[1] * (1.0f - a)));
    p[2] = static_cast<std::uint8_t>(std::lround(c.b * a + p[2] * (1.0f - a)));
  });
}

int Canvas::text_width(const std::string& s) const {
  return static_cast<int>(std::ceil(font_->text_width(s, 0)));
}

int Canvas::text_height() const {
  return static_cast<int>(std::ceil(font_->ascent(0) + font_->descent(0)));
}

}  // namespace lgt::render
