#pragma once
// Per-pixel errors of the two-tier model (docs/tolerances.md), shared by
// compare_images and error_mask_image.
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

// Limits are widened by this much so that a difference of exactly N/255
// passes a threshold of N/255 whatever the float rounding of k/255 did
// (one 8-bit step is 3.9e-3; float k/255 is off by up to 3e-8).
inline constexpr double kToleranceSlack = 1e-6;
inline bool exceeds(double error, double limit) { return error > limit + kToleranceSlack; }

struct ImagePair {
  const ImageF& reference;
  const ImageF& result;
  int channels;            // the first `channels` channels are compared
  const ImageF* envelope;  // per-pixel tolerance envelope (one channel) or null
  // Every compared value of both images is finite (all_finite; always so for
  // 8-bit files): then no distance needs its non-finite check.
  bool finite = false;
};

// Whether the first `channels` channels of every pixel are finite.
bool all_finite(const ImageF& image, int channels);

// Throws SizeMismatch for unequal width/height, fewer than `channels`
// channels or empty images; Error(usage) for channels < 1.
void check_comparable(const ImageF& reference, const ImageF& result, int channels);

// The envelope to use: null for null or empty (no envelope, today's model).
// Throws SizeMismatch unless it has one channel and the reference's size,
// Error(input) naming the pixel of a negative or non-finite value.
const ImageF* checked_envelope(const ImageF* envelope, const ImageF& reference);

// E(p), 0 without an envelope: the thresholds of p are threshold + E(p).
inline float envelope_at(const ImagePair& pair, int x, int y) {
  return pair.envelope != nullptr ? pair.envelope->at(x, y) : 0.0f;
}

// Throws Error(usage) naming the scene key (tolerance.*) of a negative value
// (NaN fails every check too); a percent over 100 simply allows every pixel.
void check_tolerances(const Tolerances& tol);

// max over the compared channels of |a(ax, ay) - b(bx, by)|; +inf if any
// difference is not finite (a NaN must never look like a match).
float channel_distance(const ImageF& a, int ax, int ay, const ImageF& b, int bx, int by,
                       int channels);

// Tier 1: e1(p) = max_c |ref(p) - res(p)|.
inline float tier1_error(const ImagePair& pair, int x, int y) {
  return channel_distance(pair.reference, x, y, pair.result, x, y, pair.channels);
}

// Tier 2: e2(p) = max(r_ab, r_ba) over the (2 radius + 1)^2 window around p,
// clipped at the border. e2 <= e1 because q = p is in the window.
float position_residual(const ImagePair& pair, int x, int y, int radius);

enum class PixelClass { pass, rescued, failing };

// The pixel's fate at tol.threshold (+ E(p)): passes tier 1, rescued by
// tier 2 (an edge pixel only), or fails.
PixelClass classify_pixel(const ImagePair& pair, int x, int y, const Tolerances& tol);

}  // namespace sheen
