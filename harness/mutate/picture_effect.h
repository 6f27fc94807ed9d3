#pragma once
// The visible effect of a mutant: its picture against the unmodified
// shader's picture on the same renderer (not against the golden, so that the
// renderer's own error is not counted as the mutant's).
#include <cstdint>

#include "image/image_buf.h"

namespace sheen {

// issue 17, point 4: a change is visible when it reaches 8/255 on at least
// 100 pixels of some scene.
inline constexpr double kVisibleChange = 8.0 / 255.0;
inline constexpr std::int64_t kVisiblePixels = 100;

struct PictureEffect {
  double max = 0.0;               // largest |mutant - reference| of any RGB channel
  double mean = 0.0;              // over all RGB channels of all pixels
  std::int64_t changed = 0;       // pixels with any RGB channel different
  std::int64_t visible = 0;       // pixels with a channel at least kVisibleChange apart
  bool is_visible() const { return visible >= kVisiblePixels; }
};

// Both RGB or RGBA of one size (std::invalid_argument otherwise); alpha is not
// compared (the course harness does not show it).
PictureEffect picture_effect(const ImageF& reference, const ImageF& mutant);

}  // namespace sheen
