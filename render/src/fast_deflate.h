// A zlib stream (RFC 1950/1951) made for PNG scanlines of flat-coloured pictures, about
// seven times faster than libdeflate's fastest level on our forecast pictures (0.5 vs 3.6 ms
// for a 1024x1024 RGB picture, results/bench_render.md) and ~1.6x larger.
//
// How: one fixed-Huffman deflate block; the only matches looked for are "same bytes as one
// pixel to the left" (distance = bytes per pixel) and "same bytes as the row above"
// (distance = bytes per row), the two repeats that make up almost all of a picture made of
// filled shapes. Each candidate is compared 8 bytes at a time; the longer one wins (greedy);
// anything else is a literal. No hash tables, no block splitting, no Huffman tables to build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lgt::render::internal {

// Writes a complete zlib stream of `data` (header, one deflate block, Adler-32) to the start
// of `out` and returns its length; `out` is grown to fast_zlib_bound(size) when smaller
// (never shrunk: a buffer kept between pictures is not cleared again each time).
// pixel_bytes and row_bytes are the distances tried for matches; a distance beyond
// deflate's 32768-byte window is not tried. Decodes with any inflater (zlib, libpng).
std::size_t fast_zlib_compress(const std::uint8_t* data, std::size_t size, std::size_t pixel_bytes,
                               std::size_t row_bytes, std::vector<std::uint8_t>& out);

// The most bytes fast_zlib_compress can produce for `size` input bytes.
std::size_t fast_zlib_bound(std::size_t size);

}  // namespace lgt::render::internal
