#include "lgt/render/canvas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "lgt/core/error.h"

namespace lgt::render {
namespace {

// The bounding box of pixels that differ from white: {x0, y0, x1, y1}, or x0 = -1.
std::array<int, 4> ink(const Image& img) {
  std::array<int, 4> b{-1, -1, -1, -1};
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (img.at(x, y) == rgb(0xFFFFFF)) continue;
      if (b[0] < 0) b = {x, y, x, y};
      b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], x), std::max(b[3], y)};
    }
  }
  return b;
}

TEST(Canvas, ShapesLandOnTheirPixels) {
  Canvas c(40, 30);
  c.rect(2, 3, 5, 4, rgb(0xFF0000));
  EXPECT_EQ(c.image().at(2, 3), rgb(0xFF0000));
  EXPECT_EQ(c.image().at(5, 4), rgb(0xFF0000));
  EXPECT_EQ(c.image().at(6, 4), rgb(0xFFFFFF));
  c.line(0, 20, 39, 20, rgb(0x00FF00));
  for (int x = 0; x < 40; ++x) EXPECT_EQ(c.image().at(x, 20), rgb(0x00FF00)) << x;
  c.disc(30, 8, 3, rgb(0x0000FF));
  EXPECT_EQ(c.image().at(30, 5), rgb(0x0000FF));
  EXPECT_EQ(c.image().at(33, 11), rgb(0xFFFFFF));  // the corner of the square is not the disc
  c.rect(-5, -5, 100, -1, rgb(0));                 // off the picture: ignored
  EXPECT_EQ(c.image().at(0, 0), rgb(0xFFFFFF));
}

TEST(Canvas, TextFillsItsBoxAndTurnsCounterClockwise) {
  Canvas h(200, 100);
  const std::string s = "minFDE6 (m)";
  const int w = h.text_width(s), th = h.text_height();
  EXPECT_GT(w, 50);
  EXPECT_GT(th, 10);
  h.text(20, 30, s, rgb(0));
  const auto b = ink(h.image());
  ASSERT_GE(b[0], 0);
  EXPECT_NEAR(b[0], 20, 2);
  EXPECT_LE(b[2], 20 + w + 1);
  EXPECT_GE(b[1], 30);
  EXPECT_LE(b[3], 30 + th);
  EXPECT_GT(b[2] - b[0], b[3] - b[1]);  // wider than high

  Canvas v(100, 200);
  v.text(30, 150, s, rgb(0), true);
  const auto r = ink(v.image());
  ASSERT_GE(r[0], 0);
  EXPECT_GT(r[3] - r[1], r[2] - r[0]);  // higher than wide
  EXPECT_LE(r[3], 150);                 // it reads upwards from (30, 150)
  EXPECT_GE(r[1], 150 - w - 1);
  EXPECT_GE(r[0], 30);
}

TEST(Canvas, BadSizesAreBadInput) {
  EXPECT_THROW(Canvas(0, 10), InputError);
  EXPECT_THROW(Canvas(10, 20000), InputError);
}

}  // namespace
}  // namespace lgt::render
