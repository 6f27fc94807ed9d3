// PNG, JPEG and TGA through stb_image / stb_image_write (their
// implementations live in Debian's libstb.so; never define STB_*_IMPLEMENTATION).
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <vector>

#include <stb_image.h>
#include <stb_image_write.h>

#include "image/image_io.h"
#include "image/image_io_detail.h"
#include "image/tga_data.h"

namespace sheen {
namespace {

using image_detail::Bytes;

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
  if (encode(&bytes) == 0 || bytes.empty()) image_detail::throw_write_error(file, "encoder failed");
  image_detail::write_bytes_atomic(file, bytes);
}

// The whole file: stb decodes from memory what tga_data_missing checked.
Bytes read_file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) image_detail::throw_read_error(file, std::strerror(errno));
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

Image8 read_image8(const std::filesystem::path& file, int channels) {
  if (channels < 0 || channels > 4) {
    image_detail::throw_read_error(file, "asked for " + std::to_string(channels) + " channels");
  }
  image_detail::require_regular_file(file);
  const Bytes bytes = read_file_bytes(file);
  if (auto missing = image_detail::tga_data_missing(bytes.data(), bytes.size()))
    image_detail::throw_read_error(file, *missing);
  int w = 0;
  int h = 0;
  int file_channels = 0;
  // stb_image returns the picture's top row first for every format, TGA of
  // either origin included, as long as flip-on-load stays off (its default).
  std::unique_ptr<unsigned char, StbFree> data(stbi_load_from_memory(
      bytes.data(), static_cast<int>(bytes.size()), &w, &h, &file_channels, channels));
  if (!data) image_detail::throw_read_error(file, stbi_failure_reason());
  if (w <= 0 || h <= 0) image_detail::throw_read_error(file, "zero size");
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
