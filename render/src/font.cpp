#include "font.h"

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb/stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>

#include "lgt/maps/error.h"

namespace lgt::render::internal {
namespace {

constexpr int kFirstChar = 32, kNumChars = 95;  // printable ASCII
constexpr int kWhiteRows = 4;                   // the atlas's bottom rows are opaque

// Font files are read once per process and kept (a few hundred KB).
const std::vector<unsigned char>& font_file(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::vector<unsigned char>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(path);
  if (it != cache.end()) return it->second;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error("render: cannot read font " + path + " (Debian package fonts-dejavu-core)");
  }
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  return cache.emplace(path, std::move(bytes)).first->second;
}

}  // namespace

struct FontAtlas::Baked {
  stbtt_fontinfo info{};
  std::vector<std::vector<stbtt_packedchar>> chars;  // per size
  std::vector<float> scale;                          // stbtt scale per size
  int ascent = 0, descent = 0, line_gap = 0;         // font units
};

FontAtlas::FontAtlas(const std::string& ttf_path, const std::vector<float>& pixel_heights)
    : baked_(std::make_unique<Baked>()), heights_(pixel_heights) {
  const std::vector<unsigned char>& ttf = font_file(ttf_path);
  if (!stbtt_InitFont(&baked_->info, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0))) {
    throw Error("render: " + ttf_path + " is not a TrueType font");
  }
  stbtt_GetFontVMetrics(&baked_->info, &baked_->ascent, &baked_->descent, &baked_->line_gap);
  // Atlas area needed ~ sum of (2h)^2 * 95 * 0.6 with 2x2 oversampling; grow until it packs.
  width_ = 512;
  int pack_h = 256;
  for (int attempt = 0; attempt < 8; ++attempt) {
    pixels_.assign(static_cast<std::size_t>(width_) * (pack_h + kWhiteRows), 0);
    stbtt_pack_context pc;
    if (!stbtt_PackBegin(&pc, pixels_.data(), width_, pack_h, width_, 1, nullptr)) {
      throw Error("render: stbtt_PackBegin failed");
    }
    stbtt_PackSetOversampling(&pc, 2, 2);
    bool ok = true;
    baked_->chars.assign(heights_.size(), std::vector<stbtt_packedchar>(kNumChars));
    for (std::size_t i = 0; i < heights_.size() && ok; ++i) {
      ok = stbtt_PackFontRange(&pc, ttf.data(), 0, heights_[i], kFirstChar, kNumChars,
                               baked_->chars[i].data()) != 0;
    }
    stbtt_PackEnd(&pc);
    if (ok) break;
    if (attempt == 7) throw Error("render: glyph atlas too small for the requested text sizes");
    if (pack_h < width_) {
      pack_h *= 2;
    } else {
      width_ *= 2;
    }
  }
  height_ = pack_h + kWhiteRows;
  std::fill(pixels_.begin() + static_cast<std::ptrdiff_t>(width_) * pack_h, pixels_.end(), 255);
  white_u_ = 2.0f / width_;
  white_v_ = (pack_h + kWhiteRows / 2.0f) / height_;
  for (float h : heights_) baked_->scale.push_back(stbtt_ScaleForPixelHeight(&baked_->info, h));
}

FontAtlas::~FontAtlas() = default;

float FontAtlas::text_width(const std::string& text, int size) const {
  float w = 0;
  for (unsigned char ch : text) {
    const int i =
        (ch >= kFirstChar && ch < kFirstChar + kNumChars) ? ch - kFirstChar : '?' - kFirstChar;
    w += baked_->chars[size][i].xadvance;
  }
  return w;
}

float FontAtlas::ascent(int size) const { return baked_->ascent * baked_->scale[size]; }
float FontAtlas::descent(int size) const { return -baked_->descent * baked_->scale[size]; }

float FontAtlas::draw(Batch& batch, const std::string& text, float x, float y, int size,
                      Rgba color) const {
  // Snap the baseline to whole pixels: crisper glyphs, identical results across runs.
  float px = std::round(x);
  float py = std::round(y);
  for (unsigned char ch : text) {
    const int i =
        (ch >= kFirstChar && ch < kFirstChar + kNumChars) ? ch - kFirstChar : '?' - kFirstChar;
    stbtt_aligned_quad q;
    stbtt_GetPackedQuad(baked_->chars[size].data(), width_, height_, i, &px, &py, &q, 0);
    if (ch != ' ') batch.textured_quad(q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1, color);
  }
  return px;
}

void FontAtlas::rasterize(const std::string& text, int size,
                          const std::function<void(int, int, float)>& plot) const {
  float px = 0.0f;
  float py = std::round(ascent(size));  // the baseline, the line's top at v = 0
  for (unsigned char ch : text) {
    const int i =
        (ch >= kFirstChar && ch < kFirstChar + kNumChars) ? ch - kFirstChar : '?' - kFirstChar;
    stbtt_aligned_quad q;
    stbtt_GetPackedQuad(baked_->chars[size].data(), width_, height_, i, &px, &py, &q, 0);
    if (ch == ' ' || q.x1 <= q.x0 || q.y1 <= q.y0) continue;
    // Each covered pixel samples the (2x2 oversampled) atlas bilinearly at its centre.
    for (int v = static_cast<int>(std::floor(q.y0)); v < static_cast<int>(std::ceil(q.y1)); ++v) {
      for (int u = static_cast<int>(std::floor(q.x0)); u < static_cast<int>(std::ceil(q.x1)); ++u) {
        const float fu = (u + 0.5f - q.x0) / (q.x1 - q.x0), fv = (v + 0.5f - q.y0) / (q.y1 - q.y0);
        if (fu < 0.0f || fu > 1.0f || fv < 0.0f || fv > 1.0f) continue;
        const float ax = (q.s0 + fu * (q.s1 - q.s0)) * width_ - 0.5f;
        const float ay = (q.t0 + fv * (q.t1 - q.t0)) * height_ - 0.5f;
        const int x0 = static_cast<int>(std::floor(ax)), y0 = static_cast<int>(std::floor(ay));
        const float wx = ax - x0, wy = ay - y0;
        const auto at = [&](int x, int y) {
          if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0f;
          return pixels_[static_cast<std::size_t>(y) * width_ + x] / 255.0f;
        };
        const float c = (1 - wy) * ((1 - wx) * at(x0, y0) + wx * at(x0 + 1, y0)) +
                        wy * ((1 - wx) * at(x0, y0 + 1) + wx * at(x0 + 1, y0 + 1));
        if (c > 0.0f) plot(u, v, c);
      }
    }
  }
}

}  // namespace lgt::render::internal
