#include "compare/pixel_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "compare/compare.h"
#include "compare/local_edge.h"

namespace sheen {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

std::string describe(const ImageF& image) {
  return fmt::format("{}x{} with {} channel{}", image.width, image.height, image.channels,
                     image.channels == 1 ? "" : "s");
}

// r(p) = min over q in window(p) of max_c |fixed(p) - moving(q)|.
float window_min_distance(const ImageF& fixed, const ImageF& moving, int x, int y, int radius,
                          int channels) {
  const int x0 = std::max(0, x - radius), x1 = std::min(fixed.width - 1, x + radius);
  const int y0 = std::max(0, y - radius), y1 = std::min(fixed.height - 1, y + radius);
  float best = kInfinity;
  for (int qy = y0; qy <= y1; ++qy) {
    for (int qx = x0; qx <= x1; ++qx) {
      best = std::min(best, channel_distance(fixed, x, y, moving, qx, qy, channels));
    }
  }
  return best;
}

}  // namespace

void check_comparable(const ImageF& reference, const ImageF& result, int channels) {
  if (channels < 1) throw Error(ExitCode::usage, fmt::format("channels: {} must be >= 1", channels));
  const bool same_size = reference.width == result.width && reference.height == result.height;
  if (!same_size || reference.channels < channels || result.channels < channels ||
      reference.empty()) {
    throw SizeMismatch(fmt::format("reference is {}, result is {}; comparing {} channel{} needs equal non-zero sizes",
                                   describe(reference), describe(result), channels,
                                   channels == 1 ? "" : "s"));
  }
}

const ImageF* checked_envelope(const ImageF* envelope, const ImageF& reference) {
  if (envelope == nullptr || envelope->empty()) return nullptr;
  if (envelope->channels != 1 || envelope->width != reference.width || envelope->height != reference.height)
    throw SizeMismatch(fmt::format("envelope is {}, reference is {}; an envelope needs one channel and the same size",
                                   describe(*envelope), describe(reference)));
  for (int y = 0; y < envelope->height; ++y) {
    for (int x = 0; x < envelope->width; ++x) {
      const float e = envelope->at(x, y);
      if (!(e >= 0.0f && std::isfinite(e)))
        throw Error(ExitCode::input, fmt::format("envelope pixel ({},{}) is {}; it must be finite and >= 0", x, y, e));
    }
  }
  return envelope;
}

void check_tolerances(const Tolerances& tol) {
  auto require = [](bool ok, const char* key, const char* what) {
    if (!ok) throw Error(ExitCode::usage, fmt::format("tolerance.{}: {}", key, what));
  };
  require(tol.threshold >= 0.0, "threshold", "must be >= 0");
  require(tol.warn_threshold >= 0.0, "warn_threshold", "must be >= 0");
  require(tol.hard_cap >= 0.0, "hard_cap", "must be >= 0");
  require(tol.position_deviation_px >= 0, "position_deviation", "must be >= 0");
  require(tol.edge_threshold >= 0.0, "edge_threshold", "must be >= 0");
  require(tol.bias_threshold >= 0.0, "bias_threshold", "must be >= 0");
  require(tol.bias_tile_px >= 1 && tol.bias_tile_px <= Tolerances::kMaxBiasTilePx, "bias_tile", "must be in 1..256");
  // Percentages: allowed_pixels converts percent% of the pixel count to an
  // integer, which a larger value overflows.
  require(tol.allowed_failing_percent >= 0.0 && tol.allowed_failing_percent <= 100.0, "allowed_failing_percent",
          "must be in 0..100");
  require(tol.warn_failing_percent >= 0.0 && tol.warn_failing_percent <= 100.0, "warn_failing_percent",
          "must be in 0..100");
}

float channel_distance(const ImageF& a, int ax, int ay, const ImageF& b, int bx, int by,
                       int channels) {
  const float* pa = &a.at(ax, ay);
  const float* pb = &b.at(bx, by);
  float distance = 0.0f;
  for (int c = 0; c < channels; ++c) {
    const float d = std::abs(pa[c] - pb[c]);
    if (!std::isfinite(d)) return kInfinity;
    distance = std::max(distance, d);
  }
  return distance;
}

float position_residual(const ImagePair& pair, int x, int y, int radius) {
  const float r_ab = window_min_distance(pair.reference, pair.result, x, y, radius, pair.channels);
  const float r_ba = window_min_distance(pair.result, pair.reference, x, y, radius, pair.channels);
  return std::max(r_ab, r_ba);
}

PixelClass classify_pixel(const ImagePair& pair, int x, int y, const Tolerances& tol) {
  const double limit = tol.threshold + envelope_at(pair, x, y);
  if (!exceeds(tier1_error(pair, x, y), limit)) return PixelClass::pass;
  if (is_edge(pair, x, y, tol) && !exceeds(position_residual(pair, x, y, tol.position_deviation_px), limit))
    return PixelClass::rescued;
  return PixelClass::failing;
}

}  // namespace sheen
