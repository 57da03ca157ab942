#include "lgt/scenarios/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "lgt/core/error.h"
#include "lgt/render/image.h"
#include "lgt/render/png.h"

namespace lgt::scenarios {
namespace {

namespace fs = std::filesystem;

int count(const render::Image& img, render::Rgba c, int x0 = 0, int x1 = -1) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = x0; x < (x1 < 0 ? img.width : x1); ++x) n += img.at(x, y) == c;
  }
  return n;
}

// Pixels darker than the light grid lines: text, axes, ticks.
int dark(const render::Image& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += img.at(x, y).r < 128;
  }
  return n;
}

TEST(Plot, TwoPanelsWithTheirSeriesColoursTitlesAndNoTemporaryFile) {
  const fs::path dir = fs::temp_directory_path() / ("lgt_plot_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  LineChart lines;
  lines.title = "minFDE6 vs demand scale";
  lines.x_label = "demand scale";
  lines.y_label = "metres";
  lines.log_x = true;
  lines.series = {{"lgt", {0.5, 1, 2}, {1.0, 1.5, 2.5}}, {"lane", {0.5, 1, 2}, {3, NAN, 4}}};
  LineChart bars = lines;
  bars.bars = true;
  bars.x_ticks = {1, 2, 3};
  bars.x_tick_labels = {"a", "b", "c"};
  bars.series = {{"only", {1, 2, 3}, {1, 2, 3}}};
  const fs::path png = dir / "charts.png";
  write_line_charts_png(png.string(), {lines, bars}, 400, 300);

  const render::Image img = render::read_png(png);
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.height, 300);
  const render::Rgba blue = render::rgb(0x0072B2), orange = render::rgb(0xE69F00);
  // The left panel holds both series (lines and markers), the right one only its bars.
  EXPECT_GT(count(img, blue, 0, 400), 100);
  EXPECT_GT(count(img, orange, 0, 400), 40);
  EXPECT_GT(count(img, blue, 400, 800), 3000);  // three filled bars
  EXPECT_EQ(count(img, orange, 400, 800), 0);
  // Each title is drawn: dark text pixels in the top band of each panel.
  EXPECT_GT(dark(img, 0, 0, 400, 40), 50);
  EXPECT_GT(dark(img, 400, 0, 800, 40), 50);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path(), png);
  fs::remove_all(dir);
}

TEST(Plot, AnUnwritableFileIsBadInputNamingIt) {
  LineChart c;
  c.series = {{"s", {1}, {1}}};
  try {
    write_line_charts_png("/no/such/folder/c.png", {c});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/folder/c.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lgt::scenarios
