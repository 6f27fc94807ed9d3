#pragma once
// Which pixels of a scene are the torus: the reference surface drawn flat
// white on black, no backdrop. The severity measure (grade/scene_deviation.h)
// counts a failing scene's deviation over these pixels (docs/grading.md,
// "Severity").
#include "gl/gl_renderer.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

// One channel, the scene's size: 1 where the reference torus covers the
// pixel, 0 elsewhere. Rendered by `renderer`, so it costs one small draw.
ImageF object_mask(GlRenderer& renderer, const Scene& scene);

}  // namespace sheen
