#pragma once
// How far a failing scene's picture is from its golden, for the severity of
// a fault no accepted variant explains (docs/grading.md, "Severity"). Only
// the comparator's own failing pixels count (docs/tolerances.md: after tier
// 2, at the scene's threshold and envelope), so what drivers differ by
// (within tolerance) never moves the measure.
#include <cstdint>
#include <optional>

#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

struct SceneDeviation {
  std::int64_t object_pixels = 0;   // pixels of the reference torus (grade/object_mask.h)
  std::int64_t failing_pixels = 0;  // pixels failing after tier 2, anywhere in the picture
  double mean_error = 0.0;  // mean over the failing pixels of max_c |golden - render|
  double max_error = 0.0;   // the largest of those (non-finite counts as 1)
  // Whether the render follows the golden's shading over the torus: the
  // Pearson correlation of their RGB values there (each channel about its
  // own mean; SSIM's structure term over one window, the whole torus).
  // Near 1 when only a term's strength is off (missing ambient), near 0
  // for a flat colour, negative for light on the wrong side. Unset when the
  // golden is uniform over the torus (nothing to follow) or there is no torus.
  std::optional<double> structure;

  // failing_pixels / object_pixels, at most 1 (1 if the torus covers nothing).
  double failing_fraction() const;
};

// golden, render: RGB(A); mask: one channel (object_mask); envelope: the
// golden's tolerance envelope or null.
SceneDeviation measure_deviation(const ImageF& golden, const ImageF& render, const ImageF& mask,
                                 const Tolerances& tol, const ImageF* envelope);

}  // namespace sheen
