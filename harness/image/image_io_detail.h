#pragma once
// Private to the image module: the pieces image_io.cpp, png_tga_io.cpp and
// exr_io.cpp share. Not for use outside harness/image/.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "image/image_buf.h"

namespace sheen::image_detail {

// The file's extension in lower case, with its dot (".png"); "" if none.
std::string lower_extension(const std::filesystem::path& file);

// OpenEXR: R, G, B[, A] or Y[, A] channels, half or float, as float.
ImageF read_exr(const std::filesystem::path& file);

// Throws Error(ExitCode::input, "FILE: cannot read image: REASON").
[[noreturn]] void throw_read_error(const std::filesystem::path& file, const std::string& reason);
// Throws Error(ExitCode::output, "FILE: cannot write image: REASON").
[[noreturn]] void throw_write_error(const std::filesystem::path& file, const std::string& reason);

using Bytes = std::vector<unsigned char>;

// Writes an encoded file through write_file_atomic with every stdio step
// checked: the encoders work in memory, because stb's file writers ignore
// fclose's result and OpenEXR's ofstream drops errors of its final flush.
void write_bytes_atomic(const std::filesystem::path& file, const Bytes& bytes);

// The bytes of an image file: a regular file of at most kMaxImageFileBytes
// (util/input_limits.h), read once, so that a FIFO or a device is refused before a
// decoder sees it and the header checked is the one decoded.
std::string read_image_file(const std::filesystem::path& file);

// Throws a read error naming the limit if a header's width x height is
// outside util/input_limits.h; called before any pixel is allocated.
void require_image_size(const std::filesystem::path& file, std::int64_t width, std::int64_t height);

// Checks 1..4 channels, a positive size and a pixel count that matches, so
// that a writer never reads past the buffer.
template <class T>
void require_writable(const std::filesystem::path& file, const ImageBuf<T>& image) {
  if (image.width <= 0 || image.height <= 0) throw_write_error(file, "empty image");
  if (image.channels < 1 || image.channels > 4) {
    throw_write_error(file, std::to_string(image.channels) + " channels (1 to 4 allowed)");
  }
  if (image.pixels.size() != image.index(0, image.height)) {
    throw_write_error(file, "pixel buffer does not match its size");
  }
}

}  // namespace sheen::image_detail
