#include "assets/mip_chain.h"

#include <algorithm>
#include <cmath>

namespace sheen {
namespace {

using ImageD = ImageBuf<double>;

// The source texels and weights of destination texel x when a dimension of
// n texels shrinks to max(1, floor(n/2)) (mip_chain.h gives the weights).
struct Footprint {
  int first = 0;
  int count = 1;
  double weight[3] = {1.0, 0.0, 0.0};
};

Footprint footprint(int x, int n) {
  if (n == 1) return {};  // this dimension stays 1 texel: a copy
  if (n % 2 == 0) return {2 * x, 2, {0.5, 0.5, 0.0}};
  const int k = n / 2;
  const double d = n;
  return {2 * x, 3, {(k - x) / d, k / d, (x + 1) / d}};
}

// Halves one dimension (x when along_x, else y) with the box filter.
ImageD reduce(const ImageD& src, bool along_x) {
  const int n = along_x ? src.width : src.height;
  const int m = std::max(1, n / 2);
  ImageD dst(along_x ? m : src.width, along_x ? src.height : m, src.channels);
  for (int y = 0; y < dst.height; ++y) {
    for (int x = 0; x < dst.width; ++x) {
      const Footprint f = footprint(along_x ? x : y, n);
      for (int c = 0; c < src.channels; ++c) {
        double sum = 0.0;
        for (int i = 0; i < f.count; ++i) {
          const int s = f.first + i;
          sum += f.weight[i] * (along_x ? src.at(s, y, c) : src.at(x, s, c));
        }
        dst.at(x, y, c) = sum;
      }
    }
  }
  return dst;
}

ImageD to_double(const Image8& image) {
  ImageD out(image.width, image.height, image.channels);
  std::copy(image.pixels.begin(), image.pixels.end(), out.pixels.begin());
  return out;
}

Image8 round_to_bytes(const ImageD& image) {
  Image8 out(image.width, image.height, image.channels);
  std::transform(image.pixels.begin(), image.pixels.end(), out.pixels.begin(), [](double v) {
    return static_cast<std::uint8_t>(std::clamp(std::floor(v + 0.5), 0.0, 255.0));
  });
  return out;
}

// Level n+1 from level n: rows, then columns, rounded once.
Image8 next_level(const Image8& level) {
  return round_to_bytes(reduce(reduce(to_double(level), true), false));
}

}  // namespace

MipChain build_mip_chain(const Image8& level0) {
  MipChain chain;
  chain.levels.push_back(level0);
  // GL 4.5 compat 8.14.3: the chain ends with the 1 x 1 level.
  while (chain.levels.back().width > 1 || chain.levels.back().height > 1) {
    chain.levels.push_back(next_level(chain.levels.back()));
  }
  return chain;
}

}  // namespace sheen
