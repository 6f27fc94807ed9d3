#include "image/png_decode.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string_view>
#include <vector>

#include <libdeflate.h>

#include "image/png_layout.h"

namespace sheen::image_detail {
namespace {

struct Header {
  int width = 0, height = 0, channels = 0;
};

// IHDR (PNG 1.2 section 11.2.2): bit depth 8; colour type 0 grey, 2 RGB,
// 4 grey + alpha, 6 RGBA; compression, filter and interlace methods 0.
std::optional<Header> common_header(const unsigned char* ihdr) {
  const std::uint32_t w = big_endian32(ihdr), h = big_endian32(ihdr + 4);
  const int depth = ihdr[8], colour = ihdr[9];
  if (depth != 8 || ihdr[10] != 0 || ihdr[11] != 0 || ihdr[12] != 0) return std::nullopt;
  if (w == 0 || h == 0 || w > INT32_MAX || h > INT32_MAX) return std::nullopt;
  const int channels = colour == 0 ? 1 : colour == 2 ? 3 : colour == 4 ? 2 : colour == 6 ? 4 : 0;
  if (channels == 0) return std::nullopt;
  return Header{static_cast<int>(w), static_cast<int>(h), channels};
}

// The header and the zlib stream (every IDAT's data, in order); nullopt for
// a chunk stb_image would treat differently: a critical chunk other than
// IHDR, IDAT and IEND (PLTE included), or tRNS, which can add alpha.
struct Chunks {
  Header header;
  std::vector<std::string_view> idat;
};

std::optional<Chunks> read_chunks(const unsigned char* data, std::size_t size) {
  if (size < 8 + 25 || !has_png_signature(data, size)) return std::nullopt;
  if (big_endian32(data + 8) != 13 || std::memcmp(data + 12, "IHDR", 4) != 0) return std::nullopt;
  const auto header = common_header(data + 16);
  if (!header) return std::nullopt;
  Chunks chunks{*header, {}};
  for (std::size_t pos = 8 + 25; pos + 12 <= size;) {
    const std::size_t length = big_endian32(data + pos);
    const std::string_view type(reinterpret_cast<const char*>(data + pos + 4), 4);
    if (length > size - pos - 12) return std::nullopt;
    if (type == "IEND") return chunks.idat.empty() ? std::nullopt : std::optional<Chunks>(chunks);
    if (type == "IDAT") {
      chunks.idat.emplace_back(reinterpret_cast<const char*>(data + pos + 8), length);
    } else if (type == "tRNS" || (type[0] & 0x20) == 0) {  // bit 5 of the first byte clear: critical
      return std::nullopt;
    }
    pos += 12 + length;
  }
  return std::nullopt;  // no IEND
}

struct DecompressorFree {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

// Inflates the zlib stream (adler-32 checked) into exactly `size` bytes.
bool inflate_exactly(const std::vector<std::string_view>& idat, unsigned char* out, std::size_t size) {
  std::string joined;
  std::string_view stream = idat.front();
  if (idat.size() > 1) {
    for (std::string_view part : idat) joined += part;
    stream = joined;
  }
  std::unique_ptr<libdeflate_decompressor, DecompressorFree> d(libdeflate_alloc_decompressor());
  if (!d) return false;
  std::size_t written = 0;
  return libdeflate_zlib_decompress(d.get(), stream.data(), stream.size(), out, size, &written) ==
             LIBDEFLATE_SUCCESS &&
         written == size;
}

// The Paeth predictor (PNG 1.2 section 6.6).
int paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// Reverses one row's filter (PNG 1.2 section 6): a is the byte Bpp to the
// left (0 for the first pixel), b the byte above (the row above is zeros on
// the first row), c the one above a. Bpp is fixed at compile time so that the
// left pixel's bytes stay in registers: read back from `out`, each byte would
// wait for the store of the one before.
template <std::size_t Bpp>
bool unfilter_row(int filter, const unsigned char* in, const unsigned char* above, unsigned char* out,
                  std::size_t length) {
  auto byte = [](int v) { return static_cast<unsigned char>(v); };
  int a[Bpp] = {}, c[Bpp] = {};  // the left pixel's bytes and the ones above them
  switch (filter) {
    case 0: std::memcpy(out, in, length); return true;
    case 1:
      for (std::size_t i = 0; i < length; i += Bpp)
        for (std::size_t k = 0; k < Bpp; ++k) out[i + k] = byte(a[k] = byte(in[i + k] + a[k]));
      return true;
    case 2:
      for (std::size_t i = 0; i < length; ++i) out[i] = byte(in[i] + above[i]);
      return true;
    case 3:
      for (std::size_t i = 0; i < length; i += Bpp)
        for (std::size_t k = 0; k < Bpp; ++k) out[i + k] = byte(a[k] = byte(in[i + k] + ((a[k] + above[i + k]) >> 1)));
      return true;
    case 4:
      for (std::size_t i = 0; i < length; i += Bpp) {
        for (std::size_t k = 0; k < Bpp; ++k) {
          const int b = above[i + k];
          out[i + k] = byte(a[k] = byte(in[i + k] + paeth(a[k], b, c[k])));
          c[k] = b;
        }
      }
      return true;
    default: return false;
  }
}

bool unfilter_row(int filter, const unsigned char* in, const unsigned char* above, unsigned char* out,
                  std::size_t length, int bpp) {
  switch (bpp) {
    case 1: return unfilter_row<1>(filter, in, above, out, length);
    case 2: return unfilter_row<2>(filter, in, above, out, length);
    case 3: return unfilter_row<3>(filter, in, above, out, length);
    default: return unfilter_row<4>(filter, in, above, out, length);
  }
}

}  // namespace

std::optional<Image8> decode_common_png(const unsigned char* data, std::size_t size) {
  const auto chunks = read_chunks(data, size);
  if (!chunks) return std::nullopt;
  const Header& h = chunks->header;
  const std::size_t row_bytes = static_cast<std::size_t>(h.width) * h.channels;
  const std::size_t filtered_row = row_bytes + 1;  // each row starts with its filter type byte
  std::vector<unsigned char> filtered(filtered_row * static_cast<std::size_t>(h.height));
  if (!inflate_exactly(chunks->idat, filtered.data(), filtered.size())) return std::nullopt;
  Image8 image(h.width, h.height, h.channels, kNoFill);  // every row is written below
  const std::vector<unsigned char> zero_row(row_bytes, 0);  // "above" the first row
  for (int y = 0; y < h.height; ++y) {
    const unsigned char* in = filtered.data() + filtered_row * static_cast<std::size_t>(y);
    unsigned char* out = &image.at(0, y);
    const unsigned char* above = y > 0 ? &image.at(0, y - 1) : zero_row.data();
    if (!unfilter_row(in[0], in + 1, above, out, row_bytes, h.channels))
      return std::nullopt;
  }
  return image;
}

}  // namespace sheen::image_detail
