// image/png_decode.h: the common PNG's fast path gives stb_image's pixels for
// every filter type and channel count, and leaves every other PNG to stb.
#include <gtest/gtest.h>

#include <libdeflate.h>
#include <stb_image.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "image/png_decode.h"
#include "test_paths.h"

namespace sheen {
namespace {

using Bytes = std::vector<unsigned char>;

void put32(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

void put_chunk(Bytes& out, const std::string& type, const Bytes& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  Bytes typed(type.begin(), type.end());
  typed.insert(typed.end(), data.begin(), data.end());
  out.insert(out.end(), typed.begin(), typed.end());
  put32(out, libdeflate_crc32(0, typed.data(), typed.size()));
}

// Paeth predictor (PNG 1.2 section 6.6), for the encoder below.
int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// Row y filtered with filter type filter_of(y) (PNG 1.2 section 6).
Bytes filtered_rows(const Bytes& pixels, int w, int h, int bpp, int (*filter_of)(int)) {
  const std::size_t stride = static_cast<std::size_t>(w) * bpp;
  Bytes out;
  for (int y = 0; y < h; ++y) {
    const int f = filter_of(y);
    out.push_back(static_cast<unsigned char>(f));
    for (std::size_t i = 0; i < stride; ++i) {
      const std::size_t at = y * stride + i;
      const int a = i >= static_cast<std::size_t>(bpp) ? pixels[at - bpp] : 0;
      const int b = y > 0 ? pixels[at - stride] : 0;
      const int c = y > 0 && i >= static_cast<std::size_t>(bpp) ? pixels[at - stride - bpp] : 0;
      const int predicted = f == 0 ? 0 : f == 1 ? a : f == 2 ? b : f == 3 ? (a + b) / 2 : f == 4 ? paeth(a, b, c) : 0;
      out.push_back(static_cast<unsigned char>(pixels[at] - predicted));
    }
  }
  return out;
}

Bytes zlib(const Bytes& data) {
  std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> c(libdeflate_alloc_compressor(6),
                                                                             libdeflate_free_compressor);
  Bytes out(libdeflate_zlib_compress_bound(c.get(), data.size()));
  out.resize(libdeflate_zlib_compress(c.get(), data.data(), data.size(), out.data(), out.size()));
  return out;
}

struct PngSpec {
  int width = 37, height = 23;
  int colour_type = 2;  // 0 grey, 2 RGB, 4 grey + alpha, 6 RGBA
  int bit_depth = 8, interlace = 0;
  int (*filter_of)(int) = [](int y) { return y % 5; };  // every filter type, in turn
  std::vector<std::pair<std::string, Bytes>> extra_chunks;  // before IDAT
  int idat_parts = 1;
};

int channels_of(int colour_type) { return colour_type == 0 ? 1 : colour_type == 2 ? 3 : colour_type == 4 ? 2 : 4; }

// A noisy gradient, so that every predictor has work to do.
Bytes test_pixels(const PngSpec& s) {
  Bytes p(static_cast<std::size_t>(s.width) * s.height * channels_of(s.colour_type));
  std::uint32_t seed = 12345;
  for (std::size_t i = 0; i < p.size(); ++i) {
    seed = seed * 1103515245u + 12345u;
    p[i] = static_cast<unsigned char>(i * 7 / 5 + (seed >> 16) % 23);
  }
  return p;
}

Bytes make_png(const PngSpec& s, const Bytes& pixels) {
  Bytes png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  Bytes ihdr;
  put32(ihdr, static_cast<std::uint32_t>(s.width));
  put32(ihdr, static_cast<std::uint32_t>(s.height));
  ihdr.insert(ihdr.end(), {static_cast<unsigned char>(s.bit_depth), static_cast<unsigned char>(s.colour_type), 0, 0,
                           static_cast<unsigned char>(s.interlace)});
  put_chunk(png, "IHDR", ihdr);
  for (const auto& [type, data] : s.extra_chunks) put_chunk(png, type, data);
  const Bytes stream = zlib(filtered_rows(pixels, s.width, s.height, channels_of(s.colour_type), s.filter_of));
  const std::size_t part = stream.size() / s.idat_parts + 1;
  for (std::size_t at = 0; at < stream.size(); at += part)
    put_chunk(png, "IDAT", Bytes(stream.begin() + at, stream.begin() + std::min(stream.size(), at + part)));
  put_chunk(png, "IEND", {});
  return png;
}

std::optional<Bytes> stb_pixels(const Bytes& png) {
  int w = 0, h = 0, n = 0;
  unsigned char* p = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &n, 0);
  if (p == nullptr) return std::nullopt;
  Bytes out(p, p + static_cast<std::size_t>(w) * h * n);
  stbi_image_free(p);
  return out;
}

TEST(PngDecode, EveryFilterAndChannelCountGivesStbsPixels) {
  for (int colour_type : {0, 2, 4, 6}) {
    for (int parts : {1, 3}) {
      PngSpec s;
      s.colour_type = colour_type;
      s.idat_parts = parts;
      const Bytes pixels = test_pixels(s);
      const Bytes png = make_png(s, pixels);
      const auto fast = image_detail::decode_common_png(png.data(), png.size());
      ASSERT_TRUE(fast.has_value()) << "colour type " << colour_type;
      EXPECT_EQ(fast->width, s.width);
      EXPECT_EQ(fast->height, s.height);
      EXPECT_EQ(fast->channels, channels_of(colour_type));
      EXPECT_EQ(Bytes(fast->pixels.begin(), fast->pixels.end()), pixels) << "colour type " << colour_type;
      EXPECT_EQ(stb_pixels(png), pixels) << "colour type " << colour_type;
    }
  }
}

TEST(PngDecode, OneColumnAndOneRow) {
  for (auto [w, h] : {std::pair{1, 9}, std::pair{9, 1}}) {
    PngSpec s;
    s.width = w;
    s.height = h;
    s.colour_type = 6;
    const Bytes pixels = test_pixels(s);
    const Bytes png = make_png(s, pixels);
    const auto fast = image_detail::decode_common_png(png.data(), png.size());
    ASSERT_TRUE(fast.has_value());
    EXPECT_EQ(Bytes(fast->pixels.begin(), fast->pixels.end()), pixels);
  }
}

// The committed goldens (written by stb_image_write, whose filter choice
// varies by row) decode through the fast path to stb_image's pixels, so every
// comparison against them is unchanged.
TEST(PngDecode, GoldensGiveStbsPixels) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::filesystem::path(SHEEN_SOURCE_DIR) / "golden")) {
    if (entry.path().extension() != ".png") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const Bytes png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto fast = image_detail::decode_common_png(png.data(), png.size());
    ASSERT_TRUE(fast.has_value()) << entry.path();
    EXPECT_EQ(Bytes(fast->pixels.begin(), fast->pixels.end()), stb_pixels(png)) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 91);
}

// Left to stb_image: what it treats differently or what this path does not
// decode, and any stream that is not exactly right.
TEST(PngDecode, UncommonOrOddFilesAreLeftToStb) {
  auto declined = [](const PngSpec& s, const Bytes& pixels) {
    const Bytes png = make_png(s, pixels);
    return !image_detail::decode_common_png(png.data(), png.size()).has_value();
  };
  PngSpec base;
  const Bytes pixels = test_pixels(base);
  PngSpec trns = base;
  trns.extra_chunks = {{"tRNS", {0, 1, 0, 2, 0, 3}}};
  EXPECT_TRUE(declined(trns, pixels));
  PngSpec plte = base;
  plte.extra_chunks = {{"PLTE", {1, 2, 3}}};
  EXPECT_TRUE(declined(plte, pixels));
  PngSpec interlaced = base;
  interlaced.interlace = 1;
  EXPECT_TRUE(declined(interlaced, pixels));
  PngSpec bad_filter = base;
  bad_filter.filter_of = [](int y) { return y == 5 ? 5 : 0; };
  EXPECT_TRUE(declined(bad_filter, pixels));
  PngSpec ancillary = base;
  ancillary.extra_chunks = {{"gAMA", {0, 0, 0xb1, 0x8f}}};
  EXPECT_FALSE(declined(ancillary, pixels));  // ancillary chunks stb ignores are ignored here too

  PngSpec smaller = base;  // a stream one row short of the header's size
  smaller.height = base.height - 1;
  Bytes short_stream = make_png(smaller, Bytes(pixels.begin(), pixels.end() - base.width * 3));
  short_stream[8 + 8 + 7] = static_cast<unsigned char>(base.height);  // IHDR height's low byte
  EXPECT_FALSE(image_detail::decode_common_png(short_stream.data(), short_stream.size()).has_value());

  Bytes bad_checksum = make_png(base, pixels);
  const std::size_t iend = bad_checksum.size() - 12;
  bad_checksum[iend - 5] ^= 0xff;  // the last byte of the zlib stream's adler-32
  EXPECT_FALSE(image_detail::decode_common_png(bad_checksum.data(), bad_checksum.size()).has_value());

  Bytes no_iend = make_png(base, pixels);
  no_iend.resize(no_iend.size() - 12);
  EXPECT_FALSE(image_detail::decode_common_png(no_iend.data(), no_iend.size()).has_value());
}

}  // namespace
}  // namespace sheen
