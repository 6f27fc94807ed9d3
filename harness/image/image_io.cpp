// Conversions, channel selection, dispatch by extension and the module's
// shared error helpers. The readers and writers are in png_tga_io.cpp (stb)
// and exr_io.cpp (OpenEXR).
#include "image/image_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "image/image_io_detail.h"
#include "util/input_limits.h"
#include "util/atomic_file.h"
#include "util/bounded_file.h"
#include "util/error.h"

namespace sheen {

namespace image_detail {

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void throw_read_error(const std::filesystem::path& file, const std::string& reason) {
  throw Error(ExitCode::input, file.string() + ": cannot read image: " + reason);
}

void throw_write_error(const std::filesystem::path& file, const std::string& reason) {
  throw Error(ExitCode::output, file.string() + ": cannot write image: " + reason);
}

void write_bytes_atomic(const std::filesystem::path& file, const Bytes& bytes) {
  write_bytes_file(file, bytes.data(), bytes.size(), "cannot write image");
}

std::string read_image_file(const std::filesystem::path& file) {
  return read_bounded_file(file, kMaxImageFileBytes, "image");
}

void require_image_size(const std::filesystem::path& file, std::int64_t width, std::int64_t height) {
  const std::string problem = image_size_problem(width, height);
  if (!problem.empty()) throw_read_error(file, problem);
}

}  // namespace image_detail

namespace {

// Round to nearest; "!(v > 0)" also sends NaN to 0.
std::uint8_t to_byte(float v) {
  if (!(v > 0.0f)) return 0;
  if (v >= 1.0f) return 255;
  return static_cast<std::uint8_t>(v * 255.0f + 0.5f);
}

}  // namespace

Image8 to_image8(const ImageF& image) {
  Image8 out(image.width, image.height, image.channels);
  std::transform(image.pixels.begin(), image.pixels.end(), out.pixels.begin(), to_byte);
  return out;
}

ImageF to_float(const Image8& image) {
  ImageF out(image.width, image.height, image.channels, kNoFill);  // every value is written below
  std::transform(image.pixels.begin(), image.pixels.end(), out.pixels.begin(),
                 [](std::uint8_t v) { return static_cast<float>(v) / 255.0f; });
  return out;
}

template <class T>
ImageBuf<T> keep_channels(const ImageBuf<T>& image, int channels) {
  if (channels < 1 || channels > image.channels) {
    throw std::invalid_argument("keep_channels: cannot keep " + std::to_string(channels) +
                                " of " + std::to_string(image.channels) + " channels");
  }
  ImageBuf<T> out(image.width, image.height, channels);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      std::copy_n(&image.at(x, y), channels, &out.at(x, y));
    }
  }
  return out;
}

template Image8 keep_channels(const Image8& image, int channels);
template ImageF keep_channels(const ImageF& image, int channels);

ImageF read_image_float(const std::filesystem::path& file) {
  if (image_detail::lower_extension(file) == ".exr") return image_detail::read_exr(file);
  return to_float(read_image8(file));
}

void write_image(const std::filesystem::path& file, const ImageF& image) {
  const std::string ext = image_detail::lower_extension(file);
  if (ext == ".png") return write_png(file, to_image8(image));
  if (ext == ".exr") return write_exr(file, image);
  image_detail::throw_write_error(file, "unknown extension '" + ext + "' (use .png or .exr)");
}

ImageF read_image(const std::filesystem::path& file) {
  const std::string ext = image_detail::lower_extension(file);
  if (ext == ".png" || ext == ".exr") return read_image_float(file);
  image_detail::throw_read_error(file, "unknown extension '" + ext + "' (use .png or .exr)");
}

}  // namespace sheen
