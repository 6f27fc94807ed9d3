#pragma once
// Filtering one 2D texture, GL 4.5 compatibility spec 8.14.2 (LINEAR) and
// 8.14.3 (LINEAR_MIPMAP_LINEAR), one texel at a time, as the sections read:
// the plain reference's sampler (docs/reference.md). Texels are byte / 255;
// a texture without G, B reads 0 there, without A reads 1 (table 15.1).
#include <glm/glm.hpp>

#include "assets/texture_data.h"
#include "cpu/texture_model.h"
#include "cpu/texture_sampler.h"  // Wrap
#include "image/image_buf.h"

namespace sheen::cpu::plain {

// 8.14.2 on one level: u = s w - 1/2, i0 = wrap(floor(u)), i1 = wrap(floor(u) + 1),
// alpha = frac(u) (likewise t, j, beta); the four texels weighted (1-a)(1-b),
// a(1-b), (1-a)b, ab. TextureModel::filter_unorm8 puts alpha and beta on the
// 1/256 grid.
glm::dvec4 bilinear(const Image8& level, Wrap wrap, const glm::dvec2& st, TextureModel model);

// 8.14 and 8.14.3: lambda <= 0 magnifies (LINEAR on level 0: c = 0 for mag
// LINEAR with a mipmapped min filter); lambda >= q (the last level) reads
// level q; else levels floor(lambda) and floor(lambda) + 1 blended by the
// fraction. filter_unorm8 also puts the fraction on the 1/256 grid and rounds
// the result to k/255.
glm::dvec4 mipmapped(const MipChain& mips, Wrap wrap, const glm::dvec2& st, double lambda, TextureModel model);

// A 2D lookup with the derivatives of (s, t): 8.14.1's lambda, then mipmapped.
glm::dvec4 texture_2d(const MipChain& mips, Wrap wrap, const glm::dvec2& st, const glm::dvec2& dst_dx,
                      const glm::dvec2& dst_dy, TextureModel model);

}  // namespace sheen::cpu::plain
