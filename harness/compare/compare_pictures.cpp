// The pictures that explain a comparison: the error mask and the scaled
// difference. Both are RGB, so they can be written as PNG and looked at.
#include <algorithm>
#include <cmath>

#include "compare/compare.h"
#include "compare/parallel_rows.h"
#include "compare/pixel_error.h"

namespace sheen {
namespace {

// Rec. 709 luma of the compared colour (channel 0 alone for grey images),
// clamped so that EXR values above 1 stay a dim grey.
float reference_luma(const ImageF& image, int x, int y, int channels) {
  const float* p = &image.at(x, y);
  const float luma = channels >= 3 ? 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2] : p[0];
  return std::isfinite(luma) ? std::clamp(luma, 0.0f, 1.0f) : 0.0f;
}

void set_rgb(ImageF& image, int x, int y, float r, float g, float b) {
  float* p = &image.at(x, y);
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

void mask_pixel(ImageF& mask, const ImagePair& pair, const Tolerances& tol, int x, int y) {
  switch (classify_pixel(pair, x, y, tol)) {
    case PixelClass::failing: set_rgb(mask, x, y, 1.0f, 0.0f, 0.0f); return;
    case PixelClass::rescued: set_rgb(mask, x, y, 1.0f, 1.0f, 0.0f); return;
    case PixelClass::pass: break;
  }
  const float grey = 0.3f * reference_luma(pair.reference, x, y, pair.channels);
  set_rgb(mask, x, y, grey, grey, grey);
}

}  // namespace

ImageF error_mask_image(const ImageF& reference, const ImageF& result, const Tolerances& tol,
                        int channels, int threads, const ImageF* envelope) {
  check_comparable(reference, result, channels);
  check_tolerances(tol);
  const ImagePair pair{reference, result, channels, checked_envelope(envelope, reference)};
  ImageF mask(reference.width, reference.height, 3);
  parallel_rows(reference.height, threads, [&](int y) {
    for (int x = 0; x < reference.width; ++x) mask_pixel(mask, pair, tol, x, y);
  });
  return mask;
}

ImageF difference_image(const ImageF& reference, const ImageF& result, double scale,
                        int channels) {
  check_comparable(reference, result, channels);
  ImageF out(reference.width, reference.height, 3);
  for (int y = 0; y < reference.height; ++y) {
    for (int x = 0; x < reference.width; ++x) {
      for (int k = 0; k < 3; ++k) {
        const int c = std::min(k, channels - 1);
        const double v = std::abs(static_cast<double>(reference.at(x, y, c)) - result.at(x, y, c)) * scale;
        out.at(x, y, k) = std::isnan(v) ? 1.0f : static_cast<float>(std::clamp(v, 0.0, 1.0));
      }
    }
  }
  return out;
}

}  // namespace sheen
