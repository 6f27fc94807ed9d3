#pragma once
// One sample of the exact renderer: the surface at the sample's window
// position, the vertex twin run at that exact surface point (no per-vertex
// interpolation), then the fragment twin, through the plain path's quad entry
// (cpu/plain/fragment_quad.h) and sampler. A twin that samples textures runs
// as a quad whose helper fragments sit `step` pixels to the right and above
// (quad_textures.h, with the derivative scale 1 / step): the level of detail
// sees the derivative of the exact mapping, to O(step). (render_exact passes
// QuadTextures with Sampler::plain.)
#include <glm/glm.hpp>

#include "cpu/quad_textures.h"
#include "exact/exact_scene.h"

namespace sheen::exact {

// RGBA of the sample at window (x, y) (y = 0 at the bottom): clamped to [0, 1]
// (NaN -> 0) for PNG scenes, as an RGBA8 target clamps each fragment (17.3.x).
glm::dvec4 shade_sample(const ExactScene& scene, double x, double y, double step, cpu::QuadTextures& textures);

}  // namespace sheen::exact
