// Line and bar charts for suite and run reports: axes, ticks with labels, one polyline with
// markers (or bars) per series, a legend. Drawn on the CPU into render's Canvas and written
// by render's PNG writer (atomic); nothing here needs a display, OpenGL or OSMesa.
#pragma once

#include <string>
#include <vector>

namespace lgt::scenarios {

struct Series {
  std::string label;
  std::vector<double> x, y;  // same length; non-finite y values are left out
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  bool log_x = false;           // x positions by log(x) (scales 0.5, 1, 2 equally spaced)
  std::vector<double> x_ticks;  // empty: chosen automatically
  // Labels of the x ticks (same length as x_ticks; empty: the numbers), e.g. categories.
  std::vector<std::string> x_tick_labels;
  // Bars instead of lines: each series' value at x is a bar, the series side by side.
  bool bars = false;
};

// Draws the charts side by side, each panel_width x panel_height pixels, and writes an
// RGB PNG atomically. Throws lgt::InputError when the file cannot be written.
void write_line_charts_png(const std::string& path, const std::vector<LineChart>& charts,
                           int panel_width = 520, int panel_height = 380);

}  // namespace lgt::scenarios
