#include "fast_deflate.h"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cstring>

namespace lgt::render::internal {
namespace {

constexpr std::size_t kMinMatch = 3, kMaxMatch = 258, kWindow = 32768;

// A Huffman code as written: deflate sends codes most significant bit first into an
// LSB-first bit stream, so the tables hold them bit-reversed.
struct Code {
  std::uint32_t bits = 0;
  int length = 0;
};

constexpr std::uint32_t reversed(std::uint32_t code, int length) {
  std::uint32_t r = 0;
  for (int i = 0; i < length; ++i, code >>= 1) r = (r << 1) | (code & 1u);
  return r;
}

// RFC 1951 3.2.6: the fixed literal/length code, and for every match length 3..258 its
// code followed by its extra bits, as one bit string.
struct FixedCodes {
  std::array<Code, 288> literal{};
  std::array<Code, kMaxMatch + 1> length{};  // code + extra bits of each match length

  FixedCodes() {
    for (std::uint32_t s = 0; s < 288; ++s) {
      std::uint32_t c;
      int n;
      if (s < 144) {
        c = 0x30 + s, n = 8;
      } else if (s < 256) {
        c = 0x190 + (s - 144), n = 9;
      } else if (s < 280) {
        c = s - 256, n = 7;
      } else {
        c = 0xC0 + (s - 280), n = 8;
      }
      literal[s] = {reversed(c, n), n};
    }
    static constexpr int kBase[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                      15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                      67, 83, 99, 115, 131, 163, 195, 227, 258};
    static constexpr int kExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    for (int len = kMinMatch; len <= static_cast<int>(kMaxMatch); ++len) {
      int k = 28;
      while (kBase[k] > len) --k;
      const Code& sym = literal[257 + k];
      length[len] = {sym.bits | (static_cast<std::uint32_t>(len - kBase[k]) << sym.length),
                     sym.length + kExtra[k]};
    }
  }
};

const FixedCodes& fixed_codes() {
  static const FixedCodes codes;
  return codes;
}

// Distance code (5 bits, fixed) followed by its extra bits.
Code distance_code(std::size_t distance) {
  const auto d = static_cast<std::uint32_t>(distance - 1);
  if (distance <= 4) return {reversed(d, 5), 5};
  const int top = 31 - __builtin_clz(d);  // floor(log2(d)) >= 2
  const int extra = top - 1;
  const std::uint32_t sym = 2u * top + ((d >> extra) & 1u);
  return {reversed(sym, 5) | ((d & ((1u << extra) - 1u)) << 5), 5 + extra};
}

// Bytes in common at a and b, up to max. Called twice per output symbol: inlined.
[[gnu::always_inline]] inline std::size_t common_prefix(const std::uint8_t* a,
                                                        const std::uint8_t* b, std::size_t max) {
  std::size_t n = 0;
  for (; n + 8 <= max; n += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a + n, 8);
    std::memcpy(&y, b + n, 8);
    if (const std::uint64_t diff = x ^ y; diff != 0) {
      return n + static_cast<std::size_t>(__builtin_ctzll(diff) >> 3);  // little-endian
    }
  }
  while (n < max && a[n] == b[n]) ++n;
  return n;
}

class BitWriter {
 public:
  explicit BitWriter(std::uint8_t* out) : out_(out) {}
  void put(const Code& c) {  // c.length <= 32
    buf_ |= static_cast<std::uint64_t>(c.bits) << count_;
    count_ += c.length;
    if (count_ >= 32) {
      const auto word = static_cast<std::uint32_t>(buf_);
      for (int i = 0; i < 4; ++i) *out_++ = static_cast<std::uint8_t>(word >> (8 * i));
      buf_ >>= 32;
      count_ -= 32;
    }
  }
  std::uint8_t* finish() {  // pads the last byte with zero bits
    for (; count_ > 0; count_ -= 8, buf_ >>= 8) *out_++ = static_cast<std::uint8_t>(buf_);
    count_ = 0;
    return out_;
  }

 private:
  std::uint8_t* out_;
  std::uint64_t buf_ = 0;
  int count_ = 0;
};

}  // namespace

std::size_t fast_zlib_bound(std::size_t size) {
  // A literal costs at most 9 bits and every match less than 9 bits per byte it covers.
  return 2 + size + size / 8 + 8 + 4;
}

std::size_t fast_zlib_compress(const std::uint8_t* data, std::size_t size, std::size_t pixel_bytes,
                               std::size_t row_bytes, std::vector<std::uint8_t>& out) {
  const FixedCodes& fixed = fixed_codes();
  if (out.size() < fast_zlib_bound(size)) out.resize(fast_zlib_bound(size));
  std::uint8_t* o = out.data();
  *o++ = 0x78;  // deflate, 32 KiB window
  *o++ = 0x01;  // no dictionary, "fastest"; (0x78 << 8 | 0x01) % 31 == 0
  BitWriter bits(o);
  bits.put({0b011, 3});  // BFINAL = 1, BTYPE = 01 (fixed Huffman)

  const bool left_ok = pixel_bytes >= 1 && pixel_bytes <= kWindow;
  const bool up_ok = row_bytes >= 1 && row_bytes <= kWindow && row_bytes != pixel_bytes;
  const Code left_code = left_ok ? distance_code(pixel_bytes) : Code{};
  const Code up_code = up_ok ? distance_code(row_bytes) : Code{};
  std::size_t i = 0;
  while (i < size) {
    const std::size_t max = std::min(kMaxMatch, size - i);
    const std::size_t left =
        left_ok && i >= pixel_bytes ? common_prefix(data + i, data + i - pixel_bytes, max) : 0;
    const std::size_t up =
        up_ok && i >= row_bytes ? common_prefix(data + i, data + i - row_bytes, max) : 0;
    const std::size_t len = std::max(left, up);
    if (len >= kMinMatch) {
      bits.put(fixed.length[len]);
      bits.put(up >= left ? up_code : left_code);
      i += len;
    } else {
      bits.put(fixed.literal[data[i]]);
      ++i;
    }
  }
  bits.put(fixed.literal[256]);  // end of block
  o = bits.finish();
  const std::uint32_t adler = libdeflate_adler32(1, data, size);
  for (int shift = 24; shift >= 0; shift -= 8) *o++ = static_cast<std::uint8_t>(adler >> shift);
  return static_cast<std::size_t>(o - out.data());
}

}  // namespace lgt::render::internal
