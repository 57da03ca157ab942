#include "lgt/scenarios/plot.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

#include "font5x7.h"
#include "lgt/maps/error.h"

namespace lgt::scenarios {
namespace {

using Rgb = std::array<std::uint8_t, 3>;
constexpr Rgb kWhite{255, 255, 255}, kBlack{20, 20, 20}, kGrid{225, 225, 225}, kGrey{110, 110, 110};
// Colour-blind-safe palette (Okabe-Ito).
const Rgb kPalette[] = {{0, 114, 178},  {230, 159, 0}, {0, 158, 115},  {204, 121, 167},
                        {86, 180, 233}, {213, 94, 0},  {240, 228, 66}, {0, 0, 0}};

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), px_(static_cast<std::size_t>(w) * h * 3, 255) {}

  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    std::uint8_t* p = &px_[(static_cast<std::size_t>(y) * w_ + x) * 3];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  }
  void rect(int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) set(x, y, c);
    }
  }
  // Bresenham, stamping a (2r+1)^2 square per step for thickness; dash > 0 draws dashes.
  void line(int x0, int y0, int x1, int y1, Rgb c, int r = 0, int dash = 0) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (int n = 0;; ++n) {
      if (dash == 0 || (n / dash) % 2 == 0) rect(x0 - r, y0 - r, x0 + r, y0 + r, c);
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
  void disc(int cx, int cy, int r, Rgb c) {
    for (int y = -r; y <= r; ++y) {
      for (int x = -r; x <= r; ++x) {
        if (x * x + y * y <= r * r) set(cx + x, cy + y, c);
      }
    }
  }
  // Text with its top-left corner at (x, y); glyphs scaled by s, 1 column of spacing.
  void text(int x, int y, const std::string& s, Rgb c, int scale = 2, bool vertical = false) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::uint8_t* g = internal::glyph(s[i]);
      const int off = static_cast<int>(i) * (internal::kGlyphW + 1) * scale;
      for (int col = 0; col < internal::kGlyphW; ++col) {
        for (int row = 0; row < internal::kGlyphH; ++row) {
          if (!(g[col] >> row & 1)) continue;
          // Vertical text reads bottom to top (rotated 90 degrees counter-clockwise).
          const int px = vertical ? x + row * scale : x + off + col * scale;
          const int py = vertical ? y - off - col * scale : y + row * scale;
          rect(px, py, px + scale - 1, py + scale - 1, c);
        }
      }
    }
  }
  static int text_width(const std::string& s, int scale = 2) {
    return s.empty() ? 0 : static_cast<int>(s.size()) * (internal::kGlyphW + 1) * scale - scale;
  }
  static int text_height(int scale = 2) { return internal::kGlyphH * scale; }

  void write_png(const std::string& path) const {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), std::fclose);
    if (!f) throw Error(path + ": cannot write the PNG");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
      png_destroy_write_struct(&png, nullptr);
      throw Error(path + ": libpng could not start");
    }
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      throw Error(path + ": libpng failed while writing");
    }
    png_init_io(png, f.get());
    png_set_IHDR(png, info, w_, h_, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < h_; ++y) {
      png_write_row(png, const_cast<png_bytep>(&px_[static_cast<std::size_t>(y) * w_ * 3]));
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
  }

 private:
  int w_, h_;
  std::vector<std::uint8_t> px_;
};

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

// A "nice" step (1, 2, 2.5 or 5 x 10^k) giving about `n` intervals over [0, hi].
double nice_step(double hi, int n) {
  const double raw = hi / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10.0 * mag;
}

void draw_chart(Canvas& cv, int ox, int oy, int w, int h, const LineChart& c) {
  const int left = 78, right = 18, top = 44, bottom = 62;
  const int x0 = ox + left, x1 = ox + w - right, y0 = oy + top, y1 = oy + h - bottom;

  // Data ranges: y from 0 (errors and rates are non-negative) to a nice ceiling.
  double ymax = 0.0, xmin = INFINITY, xmax = -INFINITY;
  std::set<double> xs;
  for (const auto& s : c.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      ymax = std::max(ymax, s.y[i]);
      xs.insert(s.x[i]);
    }
  }
  const std::vector<double> xticks =
      c.x_ticks.empty() ? std::vector<double>(xs.begin(), xs.end()) : c.x_ticks;
  for (double x : xticks) {
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
  }
  if (!std::isfinite(xmin)) xmin = 0.0, xmax = 1.0;
  if (ymax <= 0.0) ymax = 1.0;
  const double ystep = nice_step(ymax * 1.08, 5);
  const double ytop = std::ceil(ymax * 1.08 / ystep) * ystep;
  const auto fx = [&](double x) {
    const bool lg = c.log_x && xmin > 0.0;
    const double a = lg ? std::log(xmin) : xmin, b = lg ? std::log(xmax) : xmax;
    const double v = lg ? std::log(x) : x;
    const double t = b > a ? (v - a) / (b - a) : 0.5;
    const int pad = 24;
    return static_cast<int>(std::lround(x0 + pad + t * (x1 - x0 - 2 * pad)));
  };
  const auto fy = [&](double y) {
    return static_cast<int>(std::lround(y1 - y / ytop * (y1 - y0)));
  };

  // Grid, axes, ticks.
  for (double y = 0.0; y <= ytop + 1e-9 * ytop; y += ystep) {
    const int py = fy(y);
    cv.line(x0, py, x1, py, kGrid);
    cv.line(x0 - 5, py, x0, py, kBlack);
    const std::string l = tick_label(y);
    cv.text(x0 - 9 - Canvas::text_width(l), py - Canvas::text_height() / 2, l, kBlack);
  }
  for (std::size_t i = 0; i < xticks.size(); ++i) {
    const int px = fx(xticks[i]);
    if (!c.bars) cv.line(px, y0, px, y1, kGrid);
    cv.line(px, y1, px, y1 + 5, kBlack);
    const std::string l = i < c.x_tick_labels.size() ? c.x_tick_labels[i] : tick_label(xticks[i]);
    cv.text(px - Canvas::text_width(l) / 2, y1 + 10, l, kBlack);
  }
  cv.line(x0, y0, x0, y1, kBlack, 1);
  cv.line(x0, y1, x1, y1, kBlack, 1);

  // Labels.
  cv.text(ox + (w - Canvas::text_width(c.title)) / 2, oy + 12, c.title, kBlack);
  cv.text(x0 + (x1 - x0 - Canvas::text_width(c.x_label)) / 2, y1 + 34, c.x_label, kGrey);
  cv.text(ox + 8, y0 + (y1 - y0 + Canvas::text_width(c.y_label)) / 2, c.y_label, kGrey, 2, true);

  // Bars: the series side by side within 70 % of the distance between two ticks.
  const int slot = xticks.size() > 1 ? std::abs(fx(xticks[1]) - fx(xticks[0])) : (x1 - x0) / 2;
  const int bar_w =
      std::max(2, static_cast<int>(0.7 * slot / std::max<std::size_t>(1, c.series.size())));
  for (std::size_t k = 0; c.bars && k < c.series.size(); ++k) {
    const Rgb col = kPalette[k % (sizeof(kPalette) / sizeof(kPalette[0]))];
    const auto& s = c.series[k];
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      const int left_px =
          fx(s.x[i]) - static_cast<int>(c.series.size()) * bar_w / 2 + static_cast<int>(k) * bar_w;
      cv.rect(left_px + 1, fy(s.y[i]), left_px + bar_w - 1, y1 - 1, col);
    }
  }
  // Series: polyline + markers, then the legend in the top-left corner of the plot area.
  for (std::size_t k = 0; !c.bars && k < c.series.size(); ++k) {
    const Rgb col = kPalette[k % (sizeof(kPalette) / sizeof(kPalette[0]))];
    const auto& s = c.series[k];
    int px = 0, py = 0;
    bool have = false;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) {
        have = false;
        continue;
      }
      const int qx = fx(s.x[i]), qy = fy(s.y[i]);
      if (have) cv.line(px, py, qx, qy, col, 1);
      cv.disc(qx, qy, 4, col);
      px = qx, py = qy, have = true;
    }
  }
  int widest = 0;
  for (const auto& s : c.series) widest = std::max(widest, Canvas::text_width(s.label));
  const int lx = x0 + 10, ly = y0 + 8, row = 22;
  const int lh = static_cast<int>(c.series.size()) * row + 8;
  if (!c.series.empty()) {
    cv.rect(lx, ly, lx + widest + 48, ly + lh, kWhite);
    cv.line(lx, ly, lx + widest + 48, ly, kGrey);
    cv.line(lx, ly + lh, lx + widest + 48, ly + lh, kGrey);
    cv.line(lx, ly, lx, ly + lh, kGrey);
    cv.line(lx + widest + 48, ly, lx + widest + 48, ly + lh, kGrey);
  }
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const Rgb col = kPalette[k % (sizeof(kPalette) / sizeof(kPalette[0]))];
    const int cy = ly + 15 + static_cast<int>(k) * row;
    cv.line(lx + 8, cy, lx + 32, cy, col, 1);
    cv.disc(lx + 20, cy, 4, col);
    cv.text(lx + 40, cy - Canvas::text_height() / 2, c.series[k].label, kBlack);
  }
}

}  // namespace

void write_line_charts_png(const std::string& path, const std::vector<LineChart>& charts,
                           int panel_width, int panel_height) {
  const int n = std::max<int>(1, static_cast<int>(charts.size()));
  Canvas cv(panel_width * n, panel_height);
  for (std::size_t i = 0; i < charts.size(); ++i) {
    draw_chart(cv, static_cast<int>(i) * panel_width, 0, panel_width, panel_height, charts[i]);
  }
  cv.write_png(path);
}

}  // namespace lgt::scenarios
