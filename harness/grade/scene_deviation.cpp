#include "grade/scene_deviation.h"

#include <algorithm>
#include <cmath>

#include "compare/pixel_error.h"

namespace sheen {
namespace {

// Sums for the correlation of golden (a) and render (b) over the torus, per channel.
struct CorrelationSums {
  double n = 0.0;
  double a[3] = {}, b[3] = {}, aa[3] = {}, bb[3] = {}, ab[3] = {};

  void add(const ImageF& golden, const ImageF& render, int x, int y) {
    n += 1.0;
    for (int c = 0; c < 3; ++c) {
      const double va = golden.at(x, y, c);
      const double vb = std::isfinite(render.at(x, y, c)) ? render.at(x, y, c) : 1.0;
      a[c] += va, b[c] += vb, aa[c] += va * va, bb[c] += vb * vb, ab[c] += va * vb;
    }
  }

  // A standard deviation under 1/255 is a uniform picture: no structure.
  std::optional<double> correlation() const {
    if (n < 2.0) return std::nullopt;
    double cov = 0.0, var_a = 0.0, var_b = 0.0;
    for (int c = 0; c < 3; ++c) {
      cov += ab[c] - a[c] * b[c] / n;
      var_a += aa[c] - a[c] * a[c] / n;
      var_b += bb[c] - b[c] * b[c] / n;
    }
    constexpr double kUniform = 1.0 / 255.0;
    if (var_a / n < kUniform * kUniform) return std::nullopt;
    if (var_b / n < kUniform * kUniform) return 0.0;  // a flat render follows nothing
    return std::clamp(cov / std::sqrt(var_a * var_b), -1.0, 1.0);
  }
};

}  // namespace

double SceneDeviation::failing_fraction() const {
  if (object_pixels <= 0) return 1.0;
  return std::min(1.0, static_cast<double>(failing_pixels) / static_cast<double>(object_pixels));
}

SceneDeviation measure_deviation(const ImageF& golden, const ImageF& render, const ImageF& mask,
                                 const Tolerances& tol, const ImageF* envelope) {
  check_comparable(golden, render, 3);
  const ImagePair pair{golden, render, 3, checked_envelope(envelope, golden)};
  SceneDeviation d;
  CorrelationSums sums;
  double sum = 0.0;
  for (int y = 0; y < golden.height; ++y)
    for (int x = 0; x < golden.width; ++x) {
      if (mask.at(x, y) > 0.5f) {
        ++d.object_pixels;
        sums.add(golden, render, x, y);
      }
      if (classify_pixel(pair, x, y, tol) != PixelClass::failing) continue;
      const float e = tier1_error(pair, x, y);
      const double error = std::isfinite(e) ? std::min(1.0, static_cast<double>(e)) : 1.0;
      ++d.failing_pixels;
      sum += error;
      d.max_error = std::max(d.max_error, error);
    }
  if (d.failing_pixels > 0) d.mean_error = sum / static_cast<double>(d.failing_pixels);
  d.structure = sums.correlation();
  return d;
}

}  // namespace sheen
