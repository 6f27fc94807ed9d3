#pragma once
// Texture lookups for the four fragments of a quad at once (lane k =
// fragment k, lanes.h): texture_sampler.h's arithmetic, the same operations
// in the same order lane by lane, so each lane equals the scalar function's
// result bit for bit (tests/unit/test_cpu_fast_paths.cpp checks it for every
// model). texture_sampler.h is the one that reads like the spec; this is the
// one the renderer runs. Lanes not in `lanes` (bit k) read zero. Only the
// first `channels` channels are filtered (the caller reads no others: a
// twin's vec3(texture2D(...))); the rest are left as a texture without them
// reads (G, B 0, A 1).
#include <glm/glm.hpp>

#include "assets/texture_data.h"
#include "cpu/quad_textures.h"
#include "cpu/texture_model.h"
#include "cpu/texture_sampler.h"

namespace sheen::cpu {

// Lane k: sample_mipmapped(mips, wrap, (s[k], t[k]), lambda[k / 4], model).
// One level of detail per quad, as a 2D call has.
QuadColor sample_mipmapped_quad(const MipChain& mips, Wrap wrap, const QuadCoord2& st,
                                const std::array<double, kQuads>& lambda, unsigned lanes,
                                TextureModel model = TextureModel::exact, int channels = 4);

// Lane k: sample_cube(mips, direction of lane k, ddx and ddy of lane k (its
// quad's derivatives), model).
QuadColor sample_cube_quad(const CubeMips& mips, const QuadCoord3& direction, const QuadCoord3& ddx,
                           const QuadCoord3& ddy, unsigned lanes, TextureModel model = TextureModel::exact,
                           int channels = 4);

// True only if no lane of sample_cube_quad(mips, direction, ddx, ddy, ...,
// model) is minified, by a bound that needs none of the derivatives'
// divisions; the sampler skips them where it holds (the backdrop, mostly).
// Exposed for the tests.
bool cube_quad_magnified_by_bound(const CubeMips& mips, const QuadCoord3& direction, const glm::dvec3& ddx,
                                  const glm::dvec3& ddy, TextureModel model);

}  // namespace sheen::cpu
