#pragma once
// A texture call of a 2x2 quad, one fragment at a time (the plain
// reference; QuadTextures::Sampler::plain). The quad's coarse derivatives
// (GL 4.5 compat 15.2.3, "one value per 2x2 quad"; 8.14.1) are fragment 1
// minus fragment 0 (d/dx) and fragment 2 minus fragment 0 (d/dy), times the
// derivative scale (quad_textures.h); each fragment in `fragments` (bit k:
// lane k, cpu/lanes.h) is then looked up with its own coordinate and its
// quad's derivatives. The others read 0.
#include "assets/texture_data.h"
#include "cpu/quad_textures.h"
#include "cpu/texture_model.h"

namespace sheen::cpu::plain {

// texture2D (REPEAT, as the course's textures are set up).
QuadColor texture_2d_fragments(const MipChain& mips, const QuadCoord2& st, unsigned fragments, double derivative_scale,
                               TextureModel model);
// textureCube.
QuadColor texture_cube_fragments(const CubeMips& mips, const QuadCoord3& direction, unsigned fragments,
                                 double derivative_scale, TextureModel model);

}  // namespace sheen::cpu::plain
