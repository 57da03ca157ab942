// Text with stb_truetype: ASCII glyphs baked once into one alpha atlas (2x2 oversampled,
// drawn with bilinear filtering), plus a white corner that untextured shapes sample.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "batch.h"

namespace lgt::render::internal {

class FontAtlas {
 public:
  // Bakes the font at each pixel height. Throws lgt::Error when the file cannot be read.
  FontAtlas(const std::string& ttf_path, const std::vector<float>& pixel_heights);
  ~FontAtlas();

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<unsigned char>& pixels() const { return pixels_; }  // alpha, row 0 first
  float white_u() const { return white_u_; }
  float white_v() const { return white_v_; }
  std::size_t sizes() const { return heights_.size(); }
  float pixel_height(int size) const { return heights_[size]; }

  // Advance width of a string in pixels at baked size `size` (index into pixel_heights).
  float text_width(const std::string& text, int size) const;
  float ascent(int size) const;   // pixels above the baseline
  float descent(int size) const;  // pixels below the baseline (positive)
  // Draws the text with its baseline starting at (x, y), y down. Returns the end x.
  float draw(Batch& batch, const std::string& text, float x, float y, int size, Rgba color) const;
  // The same glyphs on the CPU: calls plot(u, v, coverage in 0..1) for every pixel the text
  // covers, in text-local pixels (u right from the start, v down from the top of the line).
  void rasterize(const std::string& text, int size,
                 const std::function<void(int u, int v, float coverage)>& plot) const;

 private:
  struct Baked;
  std::unique_ptr<Baked> baked_;
  std::vector<float> heights_;
  std::vector<unsigned char> pixels_;
  int width_ = 0, height_ = 0;
  float white_u_ = 0, white_v_ = 0;
};

}  // namespace lgt::render::internal
