// PNG, JPEG and TGA through stb_image / stb_image_write (their
// implementations live in Debian's libstb.so; never define STB_*_IMPLEMENTATION),
// the common PNG first through image/png_decode.h.
#include <climits>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <stb_image.h>
#include <stb_image_write.h>

#include "image/image_io.h"
#include "image/image_io_detail.h"
#include "image/length_fields.h"
#include "image/png_decode.h"
#include "image/png_layout.h"
#include "image/tga_data.h"
#include "util/input_limits.h"

namespace sheen {
namespace {

using image_detail::Bytes;

// stb sets a reason on every failure; the fallback guards a std::string
// made from a null pointer should one be missed.
const char* stb_reason() {
  const char* reason = stbi_failure_reason();
  return reason != nullptr ? reason : "not a PNG, JPEG or TGA file";
}

struct StbFree {
  void operator()(unsigned char* p) const { stbi_image_free(p); }
};

// stb_image_write callback: appends the encoded bytes to a Bytes.
void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<Bytes*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

// Encodes in memory with `encode` (an stbi_write_*_to_func call), then writes
// the bytes atomically.
template <class Encode>
void write_encoded(const std::filesystem::path& file, const Image8& image, Encode encode) {
  image_detail::require_writable(file, image);
  Bytes bytes;
  // With the arguments checked, stb's encoders fail only when malloc does:
  // out of memory (exit 8), not an output error.
  if (encode(&bytes) == 0 || bytes.empty()) throw std::bad_alloc();
  image_detail::write_bytes_atomic(file, bytes);
}

bool is_png_jpeg_or_tga(const unsigned char* data, std::size_t size) {
  static constexpr unsigned char kJpeg[] = {0xFF, 0xD8, 0xFF};  // SOI, then a marker (ITU T.81 B.1.1.2)
  const auto starts_with = [&](const unsigned char* magic, std::size_t n) {
    return size >= n && std::memcmp(data, magic, n) == 0;
  };
  return image_detail::has_png_signature(data, size) || starts_with(kJpeg, sizeof kJpeg) ||
         image_detail::could_be_tga(data, size);
}

}  // namespace

Image8 read_image8(const std::filesystem::path& file, int channels) {
  if (channels < 0 || channels > 4) {
    image_detail::throw_read_error(file, "asked for " + std::to_string(channels) + " channels");
  }
  const std::string bytes = image_detail::read_image_file(file);
  const auto* data_in = reinterpret_cast<const stbi_uc*>(bytes.data());
  static_assert(kMaxImageFileBytes <= INT_MAX, "stb takes an int length");
  const int size = static_cast<int>(bytes.size());
  int w = 0;
  int h = 0;
  int file_channels = 0;
  // Only the formats sheen reads go to stb_image, which would also sniff BMP,
  // GIF, PSD, PIC, HDR and PNM: their decoders are not what sheen's input
  // limits were written for (stb's PNM header parser overflows an int on a
  // long run of digits: fuzz/image, regress_pnm_header_digits).
  if (!is_png_jpeg_or_tga(data_in, bytes.size()))
    image_detail::throw_read_error(file, "not a PNG, JPEG or TGA file (the formats sheen reads)");
  // stb_image builds a JPEG's Huffman tables while it reads the header.
  if (auto overrun = image_detail::jpeg_huffman_overrun(data_in, bytes.size()))
    image_detail::throw_read_error(file, *overrun);
  // The header alone first: the size is checked before stb allocates pixels.
  if (stbi_info_from_memory(data_in, size, &w, &h, &file_channels) == 0)
    image_detail::throw_read_error(file, stb_reason());
  image_detail::require_image_size(file, w, h);
  // Then what the pixel data's length fields promise (stb would read or
  // allocate it first).
  if (auto missing = image_detail::tga_data_missing(data_in, bytes.size()))
    image_detail::throw_read_error(file, *missing);
  if (auto overrun = image_detail::png_chunk_overrun(data_in, bytes.size()))
    image_detail::throw_read_error(file, *overrun);
  if (auto common = image_detail::decode_common_png(data_in, bytes.size()))
    if (channels == 0 || channels == common->channels) return std::move(*common);
  // stb_image returns the picture's top row first for every format, TGA of
  // either origin included, as long as flip-on-load stays off (its default).
  std::unique_ptr<unsigned char, StbFree> data(
      stbi_load_from_memory(data_in, size, &w, &h, &file_channels, channels));
  if (!data) image_detail::throw_read_error(file, stb_reason());
  Image8 image(w, h, channels == 0 ? file_channels : channels);
  std::memcpy(image.pixels.data(), data.get(), image.pixels.size());
  return image;
}

void write_png(const std::filesystem::path& file, const Image8& image) {
  write_encoded(file, image, [&](Bytes* out) {
    return stbi_write_png_to_func(append_bytes, out, image.width, image.height, image.channels,
                                  image.pixels.data(), image.width * image.channels);
  });
}

// RLE-compressed, bottom-left origin, like the course's files
// (stbi_write_tga_with_rle defaults to 1).
void write_tga(const std::filesystem::path& file, const Image8& image) {
  write_encoded(file, image, [&](Bytes* out) {
    return stbi_write_tga_to_func(append_bytes, out, image.width, image.height, image.channels,
                                  image.pixels.data());
  });
}

}  // namespace sheen
