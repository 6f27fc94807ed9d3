#include "compare/pixel_error.h"

#include <algorithm>
#include <bit>
#include <cstdint>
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

// |a - b| where finite, +inf otherwise: a NaN or an overflow never matches.
// Finite: both values are known to be finite, so |a - b| is a number (an
// overflow gives +inf as it is) and the check is left out.
template <bool Finite>
inline float finite_distance(float a, float b) {
  const float d = std::abs(a - b);
  if constexpr (Finite) return d;
  return d <= std::numeric_limits<float>::max() ? d : kInfinity;
}

// max over the first `channels` channels of finite_distance; Channels > 0
// fixes the count at compile time (1 and 3, the counts sheen diff compares),
// so the loop unrolls and no candidate leaves it early.
template <int Channels, bool Finite>
float pixel_distance(const float* pa, const float* pb, int channels) {
  const int n = Channels > 0 ? Channels : channels;
  float distance = 0.0f;
  for (int c = 0; c < n; ++c) distance = std::max(distance, finite_distance<Finite>(pa[c], pb[c]));
  return distance;
}

// r(p) = min over q in window(p) of max_c |fixed(p) - moving(q)|.
template <int Channels, bool Finite>
float window_min_distance(const ImageF& fixed, const ImageF& moving, int x, int y, int radius, int channels) {
  const int x0 = std::max(0, x - radius), x1 = std::min(fixed.width - 1, x + radius);
  const int y0 = std::max(0, y - radius), y1 = std::min(fixed.height - 1, y + radius);
  const float* p = &fixed.at(x, y);
  float best = kInfinity;
  for (int qy = y0; qy <= y1; ++qy) {
    const float* row = &moving.at(0, qy);
    for (int qx = x0; qx <= x1; ++qx) {
      const float* q = row + static_cast<std::ptrdiff_t>(qx) * moving.channels;
      best = std::min(best, pixel_distance<Channels, Finite>(p, q, channels));
    }
  }
  return best;
}

template <bool Finite>
float window_min_distance(const ImageF& fixed, const ImageF& moving, int x, int y, int radius, int channels) {
  if (channels == 3) return window_min_distance<3, Finite>(fixed, moving, x, y, radius, channels);
  if (channels == 1) return window_min_distance<1, Finite>(fixed, moving, x, y, radius, channels);
  return window_min_distance<0, Finite>(fixed, moving, x, y, radius, channels);
}

template <bool Finite>
float residual(const ImagePair& pair, int x, int y, int radius) {
  const float r_ab = window_min_distance<Finite>(pair.reference, pair.result, x, y, radius, pair.channels);
  const float r_ba = window_min_distance<Finite>(pair.result, pair.reference, x, y, radius, pair.channels);
  return std::max(r_ab, r_ba);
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
  return pixel_distance<0, false>(&a.at(ax, ay), &b.at(bx, by), channels);
}

bool all_finite(const ImageF& image, int channels) {
  // A float is NaN or infinite exactly when its exponent bits are all ones
  // (IEEE 754 binary32). The largest exponent field, an integer maximum
  // without a branch, vectorises (the whole buffer at once when every channel
  // counts).
  auto finite = [](const float* begin, const float* end) {
    constexpr std::uint32_t kExponent = 0x7f800000u;
    std::uint32_t largest = 0;
    for (const float* v = begin; v != end; ++v) largest = std::max(largest, std::bit_cast<std::uint32_t>(*v) & kExponent);
    return largest != kExponent;
  };
  if (channels == image.channels) return finite(image.pixels.data(), image.pixels.data() + image.pixels.size());
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float* p = &image.at(x, y);
      if (!finite(p, p + channels)) return false;
    }
  }
  return true;
}

float position_residual(const ImagePair& pair, int x, int y, int radius) {
  return pair.finite ? residual<true>(pair, x, y, radius) : residual<false>(pair, x, y, radius);
}

PixelClass classify_pixel(const ImagePair& pair, int x, int y, const Tolerances& tol) {
  const double limit = tol.threshold + envelope_at(pair, x, y);
  if (!exceeds(tier1_error(pair, x, y), limit)) return PixelClass::pass;
  if (is_edge(pair, x, y, tol) && !exceeds(position_residual(pair, x, y, tol.position_deviation_px), limit))
    return PixelClass::rescued;
  return PixelClass::failing;
}

}  // namespace sheen
