#include "util/plain_text.h"

namespace sheen {
namespace {

bool is_c0_or_del(unsigned char byte) { return (byte < 0x20 && byte != '\t' && byte != '\n') || byte == 0x7f; }

// The number of bytes of a two- or three-byte UTF-8 control at text[i], 0 if
// none starts there.
std::size_t utf8_control_length(std::string_view text, std::size_t i) {
  auto byte = [&](std::size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0; };
  if (byte(0) == 0xc2 && byte(1) >= 0x80 && byte(1) <= 0x9f) return 2;  // C1
  if (byte(0) == 0xe2 && byte(1) == 0x80 && byte(2) >= 0xaa && byte(2) <= 0xae) return 3;  // U+202A-U+202E
  if (byte(0) == 0xe2 && byte(1) == 0x81 && byte(2) >= 0xa6 && byte(2) <= 0xa9) return 3;  // U+2066-U+2069
  return 0;
}

}  // namespace

std::string plain_text(std::string_view text) {
  std::string kept;
  kept.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (const std::size_t n = utf8_control_length(text, i); n > 0) {
      i += n;
      continue;
    }
    if (!is_c0_or_del(static_cast<unsigned char>(text[i]))) kept += text[i];
    ++i;
  }
  return kept;
}

}  // namespace sheen
