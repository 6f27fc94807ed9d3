#include "mutate/picture_effect.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sheen {

PictureEffect picture_effect(const ImageF& reference, const ImageF& mutant) {
  if (reference.width != mutant.width || reference.height != mutant.height || reference.channels < 3 ||
      mutant.channels < 3)
    throw std::invalid_argument("picture_effect: pictures of different sizes or fewer than 3 channels");
  PictureEffect e;
  double sum = 0.0;
  // RGBA8 renders hold k/255 exactly; a hair below 8/255 still counts.
  const double visible = kVisibleChange - 1e-6;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      double pixel_max = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(static_cast<double>(reference.at(x, y, c)) - mutant.at(x, y, c));
        pixel_max = std::max(pixel_max, std::isnan(d) ? 1.0 : d);
        sum += std::isnan(d) ? 1.0 : d;
      }
      e.max = std::max(e.max, pixel_max);
      e.changed += pixel_max > 0.0;
      e.visible += pixel_max >= visible;
    }
  e.mean = sum / (3.0 * std::max<double>(1.0, static_cast<double>(reference.width) * reference.height));
  return e;
}

}  // namespace sheen
