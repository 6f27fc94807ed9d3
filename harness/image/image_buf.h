#pragma once
// An image buffer: plain data, no hidden state. Image operations are free
// functions over these (in the style of OpenImageIO's ImageBufAlgo).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sheen {

// Row-major, interleaved channels, row 0 is the TOP row of the picture (the
// first row of a PNG or TGA as stb_image delivers it). Textures are uploaded
// as-is, so row 0 is texture row t = 0 (original-harness.md, "Textures").
template <class T>
struct ImageBuf {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<T> pixels;

  ImageBuf() = default;
  ImageBuf(int w, int h, int c, T fill = T{})
      : width(w), height(h), channels(c),
        pixels(static_cast<std::size_t>(w) * h * c, fill) {}

  bool empty() const { return pixels.empty(); }
  std::size_t index(int x, int y, int c = 0) const {
    return (static_cast<std::size_t>(y) * width + x) * channels + c;
  }
  T& at(int x, int y, int c = 0) { return pixels[index(x, y, c)]; }
  const T& at(int x, int y, int c = 0) const { return pixels[index(x, y, c)]; }
};

using Image8 = ImageBuf<std::uint8_t>;  // textures, PNG
using ImageF = ImageBuf<float>;         // render results, EXR

// FNV-1a over size and bytes: a content key for caches and golden sidecars.
std::uint64_t content_hash(const Image8& image);
std::uint64_t content_hash(const ImageF& image);

}  // namespace sheen
