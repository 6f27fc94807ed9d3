#pragma once
// The first NaN or infinity of an image (docs/stress.md, check "finite"):
// float targets keep them (GL 4.5 compatibility spec 2.3.4.1: an RGBA32F
// colour buffer stores the shader's value unclamped), so a non-finite value
// in a render is a shader or harness instability, never a rounding detail.
#include <cstdint>
#include <optional>
#include <string>

#include "image/image_buf.h"

namespace sheen {

struct NonFinite {
  int x = 0;  // column, row 0 = top
  int y = 0;
  int channel = 0;
  float value = 0.0f;
  std::int64_t count = 0;  // non-finite values in the whole image
};

// The first non-finite value in row-major order, channels in order; nullopt
// if every value is finite. `channels` limits the search to the first ones
// (0: all).
std::optional<NonFinite> find_nonfinite(const ImageF& image, int channels = 0);

// "gpu: NaN at (12,40) ch 1 (3 non-finite values)".
std::string describe_nonfinite(const std::string& renderer, const NonFinite& bad);

}  // namespace sheen
