#pragma once
// The two facts of PNG's layout that every reader of a PNG's bytes needs
// (the length-field check, the fast decoder, the format check before
// stb_image): the 8-byte signature (PNG 1.2, section 3.1) and the big-endian
// 4-byte integers of chunk lengths and the header (section 2.1).
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace sheen::image_detail {

inline bool has_png_signature(const unsigned char* data, std::size_t size) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return size >= sizeof kSignature && std::memcmp(data, kSignature, sizeof kSignature) == 0;
}

inline std::uint32_t big_endian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

}  // namespace sheen::image_detail
