// PNG files: libpng writes the container (signature, IHDR, chunks with their CRCs) and reads
// files back; the image data (rows without filters) is compressed in one call, by
// fast_deflate.h (default) or libdeflate. Measured on 1024x1024 forecast pictures
// (results/bench_render.md): zlib level 1 through libpng took ~5 ms, libdeflate level 1
// 3.6 ms, the fast encoder 0.5 ms; row filters (SUB, UP, Paeth) and zlib's RLE /
// Huffman-only strategies were all slower or larger on our flat-coloured pictures.
#include "lgt/render/png.h"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "fast_deflate.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/error.h"

namespace lgt::render {
namespace {

struct Sink {
  std::vector<std::uint8_t>* bytes;
};

void write_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  sink->bytes->insert(sink->bytes->end(), data, data + n);
}
void flush_nothing(png_structp) {}

[[noreturn]] void on_error(png_structp png, png_const_charp msg) {
  auto* what = static_cast<std::string*>(png_get_error_ptr(png));
  if (what != nullptr) *what = msg;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options) {
  if (image.empty() ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw Error("png: cannot encode an empty or inconsistent image");
  }
  if (options.compression == PngCompression::kSmall &&
      (options.compression_level < 0 || options.compression_level > 12)) {
    throw Error("png: compression level " + std::to_string(options.compression_level) +
                " is out of 0..12");
  }
  // The image data as PNG scanlines (filter byte 0, then RGB or RGBA), compressed in one
  // call. Buffers and compressor are kept per thread: a picture is 3-4 MB of scanlines.
  const int channels = options.keep_alpha ? 4 : 3;
  const std::size_t row_bytes = 1 + static_cast<std::size_t>(image.width) * channels;
  thread_local std::vector<std::uint8_t> scanlines, compressed;
  thread_local std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> deflater{
      nullptr, libdeflate_free_compressor};
  thread_local int deflater_level = -1;
  scanlines.resize(row_bytes * image.height);
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* out = &scanlines[row_bytes * y];
    const std::uint8_t* in = &image.rgba[static_cast<std::size_t>(y) * image.width * 4];
    *out++ = 0;  // filter type None
    if (channels == 4) {
      std::memcpy(out, in, static_cast<std::size_t>(image.width) * 4);
    } else {
      // Four bytes per pixel copied, three kept: the next pixel overwrites the alpha byte
      // (the last pixel of a row copies three, so nothing lands beyond the row).
      for (int x = 0; x + 1 < image.width; ++x, in += 4, out += 3) std::memcpy(out, in, 4);
      std::memcpy(out, in, 3);
    }
  }
  std::size_t packed = 0;
  if (options.compression == PngCompression::kFast) {
    packed =
        internal::fast_zlib_compress(scanlines.data(), scanlines.size(),
                                     static_cast<std::size_t>(channels), row_bytes, compressed);
  } else {
    if (!deflater || deflater_level != options.compression_level) {
      deflater.reset(libdeflate_alloc_compressor(options.compression_level));
      deflater_level = options.compression_level;
      if (!deflater) throw Error("png: cannot allocate a deflate compressor");
    }
    const std::size_t bound = libdeflate_zlib_compress_bound(deflater.get(), scanlines.size());
    if (compressed.size() < bound) compressed.resize(bound);
    packed = libdeflate_zlib_compress(deflater.get(), scanlines.data(), scanlines.size(),
                                      compressed.data(), compressed.size());
    if (packed == 0) throw Error("png: compression failed");
  }

  std::string what;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &what, on_error, on_warning);
  if (png == nullptr) throw Error("png: png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  std::vector<std::uint8_t> bytes;
  bytes.reserve(packed + 1024);
  Sink sink{&bytes};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error("png: encoding failed: " + what);
  }
  png_set_write_fn(png, &sink, write_bytes, flush_nothing);
  png_set_IHDR(png, info, image.width, image.height, 8,
               options.keep_alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);  // signature and IHDR
  // IDAT chunks are limited to 2^31 - 1 bytes; ours are far smaller, but split anyway.
  constexpr std::size_t kMaxChunk = std::size_t{1} << 30;
  for (std::size_t off = 0; off < packed; off += kMaxChunk) {
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), compressed.data() + off,
                    std::min(kMaxChunk, packed - off));
  }
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

void write_png(const Image& image, const std::filesystem::path& path, const PngOptions& options) {
  const std::vector<std::uint8_t> bytes = encode_png(image, options);
  AtomicFile out(path.string());  // InputError naming the file when it cannot be created
  out.stream().write(reinterpret_cast<const char*>(bytes.data()),
                     static_cast<std::streamsize>(bytes.size()));
  out.commit();
}

Image read_png(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(path.string() + ": cannot open PNG file");
  unsigned char sig[8] = {};
  if (std::fread(sig, 1, 8, f) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    std::fclose(f);
    throw InputError(path.string() + ": not a PNG file");
  }
  std::string what;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &what, on_error, on_warning);
  png_infop info = png_create_info_struct(png);
  Image image;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    throw InputError(path.string() + ": broken PNG: " + what);
  }
  png_init_io(png, f);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  rows.resize(image.height);
  for (int y = 0; y < image.height; ++y) {
    rows[y] = &image.rgba[static_cast<std::size_t>(y) * image.width * 4];
  }
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return image;
}

}  // namespace lgt::render
