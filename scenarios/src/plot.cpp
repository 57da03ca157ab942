#include "lgt/scenarios/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "lgt/maps/error.h"
#include "lgt/render/canvas.h"
#include "lgt/render/png.h"

namespace lgt::scenarios {
namespace {

using render::Canvas;
using Rgb = render::Rgba;
constexpr Rgb kBlack = render::rgb(0x141414), kGrid = render::rgb(0xE1E1E1),
              kGrey = render::rgb(0x6E6E6E);
// Colour-blind-safe palette (Okabe-Ito).
constexpr Rgb kPalette[] = {render::rgb(0x0072B2), render::rgb(0xE69F00), render::rgb(0x009E73),
                            render::rgb(0xCC79A7), render::rgb(0x56B4E9), render::rgb(0xD55E00),
                            render::rgb(0xF0E442), render::rgb(0x000000)};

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
  const int left = 78, right = 18, top = c.series.empty() ? 44 : 62, bottom = 62;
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
    // Bars: every tick gets an equal slot, its bars centred in it, none past the axes.
    const int pad =
        c.bars ? (x1 - x0) / (2 * std::max<int>(1, static_cast<int>(xticks.size()))) : 24;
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
    cv.text(x0 - 9 - cv.text_width(l), py - cv.text_height() / 2, l, kBlack);
  }
  for (std::size_t i = 0; i < xticks.size(); ++i) {
    const int px = fx(xticks[i]);
    if (!c.bars) cv.line(px, y0, px, y1, kGrid);
    cv.line(px, y1, px, y1 + 5, kBlack);
    const std::string l = i < c.x_tick_labels.size() ? c.x_tick_labels[i] : tick_label(xticks[i]);
    cv.text(px - cv.text_width(l) / 2, y1 + 10, l, kBlack);
  }
  cv.line(x0, y0, x0, y1, kBlack, 1);
  cv.line(x0, y1, x1, y1, kBlack, 1);

  // Labels.
  cv.text(ox + (w - cv.text_width(c.title)) / 2, oy + 12, c.title, kBlack);
  cv.text(x0 + (x1 - x0 - cv.text_width(c.x_label)) / 2, y1 + 34, c.x_label, kGrey);
  cv.text(ox + 8, y0 + (y1 - y0 + cv.text_width(c.y_label)) / 2, c.y_label, kGrey, true);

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
  // The legend: one row under the title, outside the plot area, so it hides no data.
  const int swatch = 30, gap = 18;
  int row_w = 0;
  for (const auto& s : c.series) row_w += swatch + 6 + cv.text_width(s.label) + gap;
  int lx = ox + (w - (row_w - gap)) / 2;
  const int cy = oy + 40;
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const Rgb col = kPalette[k % (sizeof(kPalette) / sizeof(kPalette[0]))];
    if (c.bars) {
      cv.rect(lx + 7, cy - 6, lx + swatch - 7, cy + 6, col);
    } else {
      cv.line(lx, cy, lx + swatch, cy, col, 1);
      cv.disc(lx + swatch / 2, cy, 4, col);
    }
    cv.text(lx + swatch + 6, cy - cv.text_height() / 2, c.series[k].label, kBlack);
    lx += swatch + 6 + cv.text_width(c.series[k].label) + gap;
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
  render::write_png(cv.image(), path);
}

}  // namespace lgt::scenarios
