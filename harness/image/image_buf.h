#pragma once
// An image buffer: plain data, no hidden state. Image operations are free
// functions over these (in the style of OpenImageIO's ImageBufAlgo).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace sheen {

// An allocator whose vectors leave new elements default-initialised: an
// image made with kNoFill is not zeroed before it is overwritten (the CPU
// reference's 640 x 480 picture: a 4.9 MB memset per frame). Sizes given a
// value are filled with it, as with std::allocator.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  using std::allocator<T>::allocator;
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
using PixelVector = std::vector<T, DefaultInitAllocator<T>>;

// Asks ImageBuf for pixels left unset (every one is written before it is read).
struct NoFill {};
inline constexpr NoFill kNoFill{};

// Row-major, interleaved channels, row 0 is the TOP row of the picture (the
// first row of a PNG or TGA as stb_image delivers it). Textures are uploaded
// as-is, so row 0 is texture row t = 0 (original-harness.md, "Textures").
template <class T>
struct ImageBuf {
  int width = 0;
  int height = 0;
  int channels = 0;
  PixelVector<T> pixels;

  ImageBuf() = default;
  ImageBuf(int w, int h, int c, T fill = T{})
      : width(w), height(h), channels(c),
        pixels(static_cast<std::size_t>(w) * h * c, fill) {}
  ImageBuf(int w, int h, int c, NoFill)
      : width(w), height(h), channels(c), pixels(static_cast<std::size_t>(w) * h * c) {}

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
