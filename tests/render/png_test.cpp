#include "lgt/render/png.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "lgt/maps/error.h"

namespace lgt::render {
namespace {

template <typename ColorAt>
Image filled(int w, int h, ColorAt&& color_at) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::array<std::uint8_t, 4> c = color_at(x, y);
      std::copy(c.begin(), c.end(), &img.rgba[(static_cast<std::size_t>(y) * w + x) * 4]);
    }
  }
  return img;
}

// A temporary path of this test process: ctest runs the cases of this file as separate
// processes side by side, and a shared name let one remove another's file.
std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("lgt_png_test_" + std::to_string(::getpid()) + "_" + name);
}

Image gradient(int w, int h) {
  return filled(w, h, [](int x, int y) {
    return std::array<std::uint8_t, 4>{static_cast<std::uint8_t>(x * 7),
                                       static_cast<std::uint8_t>(y * 13),
                                       static_cast<std::uint8_t>(x ^ y), 255};
  });
}

TEST(Png, RoundTripsPixelsTopRowFirst) {
  const Image img = gradient(37, 21);
  const auto path = temp_path("roundtrip.png");
  write_png(img, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.rgba, img.rgba);
  std::filesystem::remove(path);
}

Image decoded(const Image& img, const PngOptions& o, std::size_t* bytes = nullptr) {
  const std::vector<std::uint8_t> png = encode_png(img, o);
  if (bytes != nullptr) *bytes = png.size();
  const auto path = temp_path("codec.png");
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    std::fwrite(png.data(), 1, png.size(), f);
    std::fclose(f);
  }
  Image back = read_png(path);
  std::filesystem::remove(path);
  return back;
}

// The fast encoder against libpng's inflater, on what it finds no matches in (noise), what
// is all left-pixel matches (flat, horizontal runs), all row-above matches (vertical
// stripes), mixtures, tiny images, and a row longer than deflate's window.
TEST(Png, FastEncoderRoundTripsEveryKindOfPicture) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::pair<std::string, Image>> cases;
  cases.emplace_back("noise", filled(97, 61, [&](int, int) {
                       return std::array<std::uint8_t, 4>{static_cast<std::uint8_t>(byte(rng)),
                                                          static_cast<std::uint8_t>(byte(rng)),
                                                          static_cast<std::uint8_t>(byte(rng)),
                                                          static_cast<std::uint8_t>(byte(rng))};
                     }));
  cases.emplace_back("flat", filled(300, 200, [](int, int) {
                       return std::array<std::uint8_t, 4>{240, 240, 236, 255};
                     }));
  cases.emplace_back(
      "stripes", filled(257, 90, [](int x, int) {
        const auto v = static_cast<std::uint8_t>(x * 37);
        return std::array<std::uint8_t, 4>{v, static_cast<std::uint8_t>(v ^ 0x55), 9, 255};
      }));
  cases.emplace_back("blocks", filled(130, 130, [](int x, int y) {
                       const bool in = (x / 13 + y / 7) % 3 == 0;
                       return std::array<std::uint8_t, 4>{
                           static_cast<std::uint8_t>(in ? 200 : x),
                           static_cast<std::uint8_t>(in ? 30 : y), 77,
                           static_cast<std::uint8_t>(in ? 255 : 128)};
                     }));
  cases.emplace_back("gradient", gradient(37, 21));
  cases.emplace_back("1x1", gradient(1, 1));
  cases.emplace_back("1x40", gradient(1, 40));
  cases.emplace_back("40x1", gradient(40, 1));
  // 1 + 4 * 8192 = 32769 bytes per RGBA row: one more than the window holds.
  cases.emplace_back("wide", filled(8192, 3, [](int x, int y) {
                       return std::array<std::uint8_t, 4>{static_cast<std::uint8_t>(x / 50),
                                                          static_cast<std::uint8_t>(y), 1, 255};
                     }));
  for (const bool alpha : {false, true}) {
    for (const auto& [name, img] : cases) {
      SCOPED_TRACE(name + (alpha ? " RGBA" : " RGB"));
      PngOptions o;
      o.keep_alpha = alpha;
      const Image back = decoded(img, o);
      ASSERT_EQ(back.width, img.width);
      ASSERT_EQ(back.height, img.height);
      if (alpha) {
        EXPECT_EQ(back.rgba, img.rgba);
      } else {
        Image opaque = img;
        for (std::size_t i = 3; i < opaque.rgba.size(); i += 4) opaque.rgba[i] = 255;
        EXPECT_EQ(back.rgba, opaque.rgba);
      }
    }
  }
}

TEST(Png, FastEncoderCompressesFlatPicturesAndSmallIsSmaller) {
  const Image img = filled(512, 512, [](int x, int y) {
    const bool road = (x / 64 + y / 64) % 2 == 0;
    return std::array<std::uint8_t, 4>{static_cast<std::uint8_t>(road ? 190 : 244),
                                       static_cast<std::uint8_t>(road ? 194 : 244), 200, 255};
  });
  std::size_t fast = 0, small = 0;
  PngOptions o;
  EXPECT_EQ(decoded(img, o, &fast).rgba, img.rgba);
  o.compression = PngCompression::kSmall;
  EXPECT_EQ(decoded(img, o, &small).rgba, img.rgba);
  const std::size_t raw = 512u * 512u * 3u;
  EXPECT_LT(fast, raw / 50) << "fast: " << fast << " bytes";
  EXPECT_LE(small, fast);
}

TEST(Png, LibdeflateLevelOutsideItsRangeIsAnError) {
  PngOptions o;
  o.compression = PngCompression::kSmall;
  o.compression_level = 13;
  EXPECT_THROW(encode_png(gradient(4, 4), o), Error);
  o.compression = PngCompression::kFast;  // has no levels: the field is not read
  EXPECT_FALSE(encode_png(gradient(4, 4), o).empty());
}

TEST(Png, KeepsAlphaWhenAsked) {
  Image img = gradient(8, 8);
  img.rgba[3] = 17;
  PngOptions o;
  o.keep_alpha = true;
  const auto path = temp_path("alpha.png");
  write_png(img, path, o);
  EXPECT_EQ(read_png(path).rgba, img.rgba);
  std::filesystem::remove(path);
}

TEST(Png, WritesAtomicallyAndLeavesNoTemporaryFile) {
  const auto dir = temp_path("atomic");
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
