// Flat pictures drawn on the CPU into an Image (no OpenGL, no OSMesa context): charts and
// anything else made of axis-aligned rectangles, lines, discs and text. Text is the
// renderer's font (DejaVu Sans via stb_truetype), so charts and forecast pictures read
// alike. Written with render's PNG writer (png.h).
#pragma once

#include <memory>
#include <string>

#include "lgt/render/image.h"

namespace lgt::render {

namespace internal {
class FontAtlas;
}

class Canvas {
 public:
  // An opaque width x height picture filled with `background`; text `text_px` pixels high.
  // Throws lgt::InputError on a size outside 1..16384, lgt::Error when the font is missing.
  Canvas(int width, int height, Rgba background = rgb(0xFFFFFF), float text_px = 15.0f);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return image_.width; }
  int height() const { return image_.height; }
  const Image& image() const { return image_; }

  // Pixels outside the picture are ignored. Colours are painted opaque, text is blended.
  void set(int x, int y, Rgba c);
  void rect(int x0, int y0, int x1, int y1, Rgba c);  // corners inclusive
  // Bresenham, a (2 radius + 1)^2 square per step; dash > 0: dashes of that many steps.
  void line(int x0, int y0, int x1, int y1, Rgba c, int radius = 0, int dash = 0);
  void disc(int cx, int cy, int radius, Rgba c);
  // Text with the top-left corner of its box at (x, y); `vertical` turns it 90 degrees
  // counter-clockwise (it reads bottom to top, starting at (x, y), its top to the left).
  void text(int x, int y, const std::string& s, Rgba c, bool vertical = false);
  int text_width(const std::string& s) const;
  int text_height() const;  // ascent + descent

 private:
  Image image_;
  std::unique_ptr<internal::FontAtlas> font_;
};

}  // namespace lgt::render
