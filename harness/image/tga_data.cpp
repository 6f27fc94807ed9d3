// The TGA layout: Truevision TGA File Format Specification 2.0, "Data Type
// 1/2/3" (colour-mapped, true-colour, black-and-white) and "9/10/11" (their
// run-length encoded forms).
#include "image/tga_data.h"

#include <cstdint>

#include <fmt/format.h>

namespace sheen::image_detail {
namespace {

constexpr std::size_t kHeaderBytes = 18;

unsigned le16(const unsigned char* p) { return p[0] | (unsigned{p[1]} << 8); }

bool is_tga_type(unsigned type) { return type == 1 || type == 2 || type == 3 || (type >= 9 && type <= 11); }

// Bytes a run-length packet stream of `pixels` pixels of `pixel_bytes` each
// takes from `begin`, or nullopt if it runs past `size`. A packet header's
// high bit says repeat one pixel, else copy that many; the low 7 bits are
// the count minus one.
std::optional<std::size_t> rle_bytes(const unsigned char* data, std::size_t size, std::size_t begin,
                                     std::uint64_t pixels, std::size_t pixel_bytes) {
  std::size_t at = begin;
  for (std::uint64_t covered = 0; covered < pixels;) {
    if (at >= size) return std::nullopt;
    const unsigned char packet = data[at++];
    const std::size_t count = (packet & 0x7Fu) + 1u;
    at += (packet & 0x80u) ? pixel_bytes : count * pixel_bytes;
    if (at > size) return std::nullopt;
    covered += count;
  }
  return at - begin;
}

}  // namespace

bool could_be_tga(const unsigned char* data, std::size_t size) {
  return size >= kHeaderBytes && data[1] <= 1 && is_tga_type(data[2]);
}

std::optional<std::string> tga_data_missing(const unsigned char* data, std::size_t size) {
  if (size < kHeaderBytes) return std::nullopt;  // stb refuses it itself
  const unsigned map_type = data[1], type = data[2];
  if (map_type > 1 || !is_tga_type(type)) return std::nullopt;
  const std::uint64_t map_bytes = map_type == 1 ? std::uint64_t{le16(data + 5)} * ((data[7] + 7u) / 8u) : 0;
  const unsigned width = le16(data + 12), height = le16(data + 14);
  const std::size_t pixel_bytes = (data[16] + 7u) / 8u;
  const std::uint64_t pixels = std::uint64_t{width} * height;
  const std::uint64_t begin = kHeaderBytes + data[0] + map_bytes;
  if (begin > size)
    return fmt::format("truncated: the header's ID and colour map need {} bytes, the file has {}", begin, size);
  if (type < 9) {
    const std::uint64_t need = pixels * pixel_bytes;
    if (size - begin >= need) return std::nullopt;
    return fmt::format("truncated: the header's {} x {} pixels need {} bytes of pixel data, the file has {}",
                       width, height, need, size - begin);
  }
  if (rle_bytes(data, size, static_cast<std::size_t>(begin), pixels, pixel_bytes)) return std::nullopt;
  return fmt::format("truncated: the run-length packets end before the header's {} x {} pixels", width, height);
}

}  // namespace sheen::image_detail
