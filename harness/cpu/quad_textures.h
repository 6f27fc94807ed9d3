#pragma once
// Texture calls of a 2x2 quad, executed the way a GPU executes them: the
// fragment twin runs the four fragments in lockstep (cpu/lanes.h), so each
// texture call receives the coordinates of all four at once, and their
// coarse differences give the derivatives for the level of detail (GL 4.5
// compat 8.14.1, 15.2.3: dFdx, dFdy "may be computed ... with one value per
// 2x2 quad"). Dependent reads (task 8: the cube map lookup depends on the
// normal map) see their fragments' own earlier results, helpers included.
//
// Which fragments are sampled: every call before the twin's last samples
// the derivative fragments 0, 1, 2 (of a quad with a shaded fragment) and
// the shaded ones (a later call's derivatives may depend on its result);
// the last call samples only the shaded ones. Lanes not sampled read zero;
// nothing reaches a pixel from them. The twin declares its number of calls
// (FragmentTwin::texture_calls) and end_quad checks it.
#include <array>

#include <glm/glm.hpp>

#include "assets/texture_data.h"
#include "cpu/lanes.h"
#include "cpu/texture_model.h"

namespace sheen::cpu {

// What each texture unit holds for one draw; null where the twin reads none.
struct BoundTextures {
  std::array<const MipChain*, 3> unit2d{};  // 0 normalMap, 1 decal, 2 heightField
  const CubeMips* cube = nullptr;            // 3 envmap
};

// RGBA of the four fragments; (s, t) and (x, y, z) coordinates likewise.
using QuadColor = std::array<Lanes, 4>;
using QuadCoord2 = std::array<Lanes, 2>;
using QuadCoord3 = std::array<Lanes, 3>;

// Fragments 0, 1, 2 give every texture call's derivatives: those of each
// quad with a shaded fragment (of the lanes' quads, lanes.h). A quad with
// none reaches no pixel, so nothing in it is sampled.
inline unsigned derivative_fragments(unsigned shaded) {
  unsigned fragments = 0;
  for (int q = 0; q < kQuads; ++q) {
    if (quad_bits(shaded, q) != 0) fragments |= 0x7u << (q * kQuadLanes);
  }
  return fragments;
}

class QuadTextures {
 public:
  // Which sampler serves the calls: the lanes' (quad_sampler.h, the fast
  // path's) or the plain one, one fragment at a time (plain/quad_texture_calls.h:
  // the plain reference and the exact renderer). Their results are the same bits.
  enum class Sampler { lanes, plain };

  explicit QuadTextures(TextureModel model = TextureModel::exact, Sampler sampler = Sampler::lanes)
      : model_(model), sampler_(sampler) {}

  void bind(const BoundTextures* textures) { textures_ = textures; }
  // The four fragments sit one pixel apart unless told otherwise: the exact
  // renderer runs its quads h pixels apart and sets 1 / h, so the differences
  // become derivatives per pixel.
  void set_derivative_scale(double per_pixel) { derivative_scale_ = per_pixel; }

  // Before a twin's run on a quad: `shaded` (bit k: fragment k) reach the
  // framebuffer; `calls` is the twin's texture call count.
  void begin_quad(unsigned shaded, int calls) {
    shaded_ = shaded;
    calls_ = calls;
    made_ = 0;
  }
  // After it: std::logic_error unless the twin made `calls` calls.
  void end_quad() const;
  // The fragments of this run that reach the framebuffer.
  unsigned shaded() const { return shaded_; }

  // The first `channels` of RGBA filtered (quad_sampler.h); the caller
  // reads no others.
  QuadColor texture2D(int unit, const QuadCoord2& st, int channels = 4);
  QuadColor textureCube(int unit, const QuadCoord3& direction, int channels = 4);

 private:
  // The fragments the next call samples; counts the call.
  unsigned next_call_fragments();

  TextureModel model_;
  Sampler sampler_;
  double derivative_scale_ = 1.0;
  const BoundTextures* textures_ = nullptr;
  unsigned shaded_ = 0;
  int calls_ = 0;
  int made_ = 0;
};

}  // namespace sheen::cpu
