#include "lgt/render/png.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "lgt/maps/error.h"

namespace lgt::render {
namespace {

Image gradient(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>(x ^ y);
      p[3] = 255;
    }
  }
  return img;
}

TEST(Png, RoundTripsPixelsTopRowFirst) {
  const Image img = gradient(37, 21);
  const auto path = std::filesystem::temp_directory_path() / "lgt_png_roundtrip.png";
  write_png(img, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.rgba, img.rgba);
  std::filesystem::remove(path);
}

TEST(Png, KeepsAlphaWhenAsked) {
  Image img = gradient(8, 8);
  img.rgba[3] = 17;
  PngOptions o;
  o.keep_alpha = true;
  const auto path = std::filesystem::temp_directory_path() / "lgt_png_alpha.png";
  write_png(img, path, o);
  EXPECT_EQ(read_png(path).rgba, img.rgba);
  std::filesystem::remove(path);
}

TEST(Png, WritesAtomicallyAndLeavesNoTemporaryFile) {
  const auto dir = std::filesystem::temp_directory_path() / "lgt_png_atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_png(gradient(4, 4), dir / "a.png");
  write_png(gradient(5, 5), dir / "a.png");  // replaces
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1u);
  EXPECT_EQ(read_png(dir / "a.png").width, 5);
  std::filesystem::remove_all(dir);
}

TEST(Png, ErrorsNameTheFile) {
  EXPECT_THROW(write_png(gradient(2, 2), "/nonexistent-dir/x.png"), InputError);
  try {
    read_png("/nonexistent-dir/y.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("y.png"), std::string::npos);
  }
  EXPECT_THROW(encode_png(Image{}), Error);
}

}  // namespace
}  // namespace lgt::render
