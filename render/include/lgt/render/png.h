// PNG encoding (libpng container; lgt's fast deflate or libdeflate) and decoding (libpng).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "lgt/render/image.h"

namespace lgt::render {

enum class PngCompression {
  // lgt's own deflate for pictures (render/src/fast_deflate.h): ~0.5 ms for a 1024x1024
  // forecast picture, files ~1.6x the size of kSmall's. The default.
  kFast,
  // libdeflate at compression_level: ~3.6 ms at level 1 for the same picture.
  kSmall,
};

struct PngOptions {
  PngCompression compression = PngCompression::kFast;
  int compression_level = 1;  // kSmall only: libdeflate 0..12
  bool keep_alpha = false;    // false: write RGB (our pictures are opaque), 25% less data
};

// The PNG file bytes of an image. Throws lgt::Error on an empty image or a libpng failure.
std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options = {});

// Encodes and writes atomically: the bytes go to a temporary file beside `path` that is
// renamed over it, so readers never see a half-written picture. Creates no directories.
// Throws lgt::InputError when the file cannot be written (the message names it).
void write_png(const Image& image, const std::filesystem::path& path,
               const PngOptions& options = {});

// Reads any 8-bit or 16-bit PNG as RGBA. Throws lgt::InputError naming the file when it is
// missing or not a PNG.
Image read_png(const std::filesystem::path& path);

}  // namespace lgt::render
