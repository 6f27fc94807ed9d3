#include "image/length_fields.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>

#include <fmt/format.h>

#include "image/png_layout.h"

namespace sheen::image_detail {
namespace {

std::int32_t little_endian32(const unsigned char* p) {
  const std::uint32_t u =
      std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
  return static_cast<std::int32_t>(u);
}

// A name or type as OpenEXR reads it (Xdr::read(is, Name::MAX_LENGTH, s)):
// the bytes up to and including a NUL, at most 256 of them, moving `pos`
// past them; nullopt where the file ends first (OpenEXR fails there too,
// before it allocates anything).
std::optional<std::string> exr_name_at(const unsigned char* data, std::size_t size, std::size_t& pos) {
  std::string name;
  for (int n = 0; n < 256; ++n) {
    if (pos >= size) return std::nullopt;
    const char c = static_cast<char>(data[pos++]);
    if (c == 0) break;
    name += c;
  }
  return name;
}

// How many bytes OpenEXR 3.1 reads (and may allocate) for an attribute's
// value (ImfAttribute.h, each type's readValueFrom): the fixed size of the
// fixed-size types whatever the size field says, the size field for the
// types that read that many bytes (strings, vectors, unknown types), the
// channels up to the empty name for chlist, 8 + 4 x width x height for a
// preview. nullopt where the file ends before that can be told.
std::optional<std::int64_t> exr_value_bytes(const std::string& type, std::int32_t declared, const unsigned char* data,
                                            std::size_t size, std::size_t pos) {
  static const std::map<std::string, std::int64_t> kFixed = {
      {"box2i", 16}, {"box2f", 16},   {"compression", 1}, {"lineOrder", 1}, {"envmap", 1},
      {"deepImageState", 1}, {"float", 4}, {"int", 4}, {"double", 8}, {"rational", 8},
      {"v2i", 8},    {"v2f", 8},     {"v2d", 16},  {"v3i", 12},  {"v3f", 12},  {"v3d", 24},
      {"m33f", 36},  {"m33d", 72},   {"m44f", 64}, {"m44d", 128}, {"chromaticities", 32},
      {"keycode", 28}, {"timecode", 8}, {"tiledesc", 9}};
  if (const auto it = kFixed.find(type); it != kFixed.end()) return it->second;
  if (type == "chlist") {  // name, then pixel type, linear, reserved, x and y sampling: 16 bytes
    std::size_t p = pos;
    for (;;) {
      const auto channel = exr_name_at(data, size, p);
      if (!channel) return std::nullopt;
      if (channel->empty()) return static_cast<std::int64_t>(p - pos);
      p += 16;
    }
  }
  if (type == "preview") {
    if (pos + 8 > size) return std::nullopt;
    const std::int64_t width = static_cast<std::uint32_t>(little_endian32(data + pos));
    const std::int64_t height = static_cast<std::uint32_t>(little_endian32(data + pos + 4));
    return 8 + 4 * width * height;
  }
  return declared;
}

}  // namespace

std::optional<std::string> jpeg_huffman_overrun(const unsigned char* data, std::size_t size) {
  if (size < 2 || data[0] != 0xFF || data[1] != 0xD8) return std::nullopt;
  // Marker segments (B.1.1.2): 0xFF, the marker, a 2-byte big-endian length
  // that counts itself; the tables come before the first scan (SOS, 0xDA).
  for (std::size_t pos = 2; pos + 4 <= size && data[pos] == 0xFF;) {
    const unsigned marker = data[pos + 1];
    if (marker == 0xDA || marker == 0xD9) break;
    if (marker == 0xFF) {  // fill byte
      ++pos;
      continue;
    }
    const std::size_t length = (std::size_t{data[pos + 2]} << 8) | data[pos + 3];
    const std::size_t end = std::min(size, pos + 2 + length);
    if (marker == 0xC4) {
      // Tables: class and id, 16 code counts, then that many values.
      for (std::size_t t = pos + 4; t < end;) {
        if (t + 17 > end) return fmt::format("truncated Huffman table at byte {}", t);
        std::size_t codes = 0;
        for (int i = 1; i <= 16; ++i) codes += data[t + i];
        if (codes > 256 || t + 17 + codes > end)
          return fmt::format("bad Huffman table at byte {}: {} codes", t, codes);
        t += 17 + codes;
      }
    }
    pos += 2 + length;
  }
  return std::nullopt;
}

std::optional<std::string> png_chunk_overrun(const unsigned char* data, std::size_t size) {
  if (!has_png_signature(data, size)) return std::nullopt;
  std::size_t pos = 8;
  while (pos + 8 <= size) {  // length and type
    const std::uint64_t length = big_endian32(data + pos);
    const std::string type(reinterpret_cast<const char*>(data + pos + 4), 4);
    const std::size_t left = size - pos - 8;
    if (length + 4 > left)  // data and CRC
      return fmt::format("truncated: chunk {} at byte {} says {} bytes, {} are left", type, pos, length,
                         left < 4 ? 0 : left - 4);
    if (type == "IEND") break;
    pos += 12 + static_cast<std::size_t>(length);
  }
  return std::nullopt;
}

std::optional<std::string> exr_attribute_overrun(const unsigned char* data, std::size_t size) {
  static const unsigned char kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
  if (size < 8 || std::memcmp(data, kMagic, 4) != 0) return std::nullopt;
  const bool multi_part = (little_endian32(data + 4) & 0x1000) != 0;
  std::size_t pos = 8;
  for (;;) {  // headers; a multi-part file ends them with an empty one
    bool header_empty = true;
    for (;;) {  // attributes: name, type, size, value; an empty name ends the header
      const auto name = exr_name_at(data, size, pos);
      if (!name) return std::nullopt;
      if (name->empty()) break;
      header_empty = false;
      const auto type = exr_name_at(data, size, pos);
      if (!type || pos + 4 > size) return std::nullopt;
      const std::int32_t declared = little_endian32(data + pos);
      pos += 4;
      const auto read = exr_value_bytes(*type, declared, data, size, pos);
      if (!read) return std::nullopt;
      if (*read < 0 || static_cast<std::uint64_t>(*read) > size - pos)
        return fmt::format("truncated: attribute {} ({}) says {} bytes, {} are left", name->substr(0, 40),
                           type->substr(0, 40), *read, size - pos);
      pos += static_cast<std::size_t>(*read);
    }
    if (!multi_part || header_empty) return std::nullopt;
  }
}

}  // namespace sheen::image_detail
