#include "image/image_buf.h"

#include <cstring>

namespace sheen {
namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= bytes[i];
    h *= kFnvPrime;
  }
  return h;
}

template <class T>
std::uint64_t hash_image(const ImageBuf<T>& image) {
  const int dims[3] = {image.width, image.height, image.channels};
  std::uint64_t h = fnv1a(kFnvOffset, dims, sizeof dims);
  return fnv1a(h, image.pixels.data(), image.pixels.size() * sizeof(T));
}

}  // namespace

std::uint64_t content_hash(const Image8& image) { return hash_image(image); }
std::uint64_t content_hash(const ImageF& image) { return hash_image(image); }

}  // namespace sheen
