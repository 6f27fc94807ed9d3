#pragma once
// The one image module: PNG, JPEG and TGA through stb_image / stb_image_write,
// EXR through OpenEXR. Nothing here links OpenImageIO (docs/architecture.md
// says why). Every failure throws Error(ExitCode::input) for reads or
// Error(ExitCode::output) for writes, with a one-line message naming the file.
#include <filesystem>

#include "image/image_buf.h"

namespace sheen {

// PNG, JPEG, TGA (RLE, colour-mapped, bottom-left origin: stb_image returns
// the picture's top row first whatever the file's origin). channels = 0 keeps
// the file's channel count, otherwise converts to 1..4.
Image8 read_image8(const std::filesystem::path& file, int channels = 0);

// EXR (half or float channels R, G, B[, A], or Y) as float; an 8-bit format
// is read with read_image8 and divided by 255.
ImageF read_image_float(const std::filesystem::path& file);

// Atomic writes (util/atomic_file.h). write_png takes 1..4 channels.
void write_png(const std::filesystem::path& file, const Image8& image);
void write_tga(const std::filesystem::path& file, const Image8& image);  // for `sheen assets`
void write_exr(const std::filesystem::path& file, const ImageF& image);  // 32-bit float, ZIP

// Float [0,1] -> 8 bits, round to nearest, clamped (NaN -> 0).
Image8 to_image8(const ImageF& image);
// Image8 -> float, value / 255.
ImageF to_float(const Image8& image);
// Keeps the first `channels` channels (e.g. RGBA -> RGB).
template <class T>
ImageBuf<T> keep_channels(const ImageBuf<T>& image, int channels);

// Dispatch on extension: .png / .exr (the formats sheen writes results in).
void write_image(const std::filesystem::path& file, const ImageF& image);
ImageF read_image(const std::filesystem::path& file);

}  // namespace sheen
