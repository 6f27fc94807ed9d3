#pragma once
// What an RGBA8 colour target holds for a fragment's float colour, read back
// as GlRenderer reads an RGBA8 target (byte / 255): so that one float render
// gives both the float picture and the 8-bit one (grade/grade_task.cpp).
#include "image/image_buf.h"

namespace sheen {

// Each channel clamped to [0, 1], scaled by 255 and rounded to the nearest
// integer (GL 4.5 core spec, 2.3.5.2, conversion from floating-point to
// normalized fixed-point), then divided by 255. NaN is stored as 0.
// Exact for single-sampled targets without blending, as the renderer draws
// (tests/unit/test_unorm8_target.cpp renders every grading scene both ways).
ImageF unorm8_target_colours(const ImageF& float_render);

}  // namespace sheen
