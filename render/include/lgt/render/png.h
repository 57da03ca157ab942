// PNG encoding (libpng container, libdeflate compression) and decoding (libpng).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "lgt/render/image.h"

namespace lgt::render {

struct PngOptions {
  int compression_level = 1;  // libdeflate 0..12; 1 is the fastest that still compresses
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
