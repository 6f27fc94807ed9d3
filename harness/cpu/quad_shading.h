#pragma once
// Fragment processing of one 2x2 quad (GL 4.5 compat 14.6.1, 15, 17.3.4):
// depth for the covered fragments and the depth test GL_LESS against the
// double depth buffer; perspective-correct varyings for all four fragments
// (helpers get the values the primitive's interpolation extrapolates to
// their centres), computed in lanes (lanes.h); the fragment twin run once
// for the quad, its four fragments in lockstep (texture derivatives:
// quad_textures.h); colour and depth written for the covered fragments that
// passed. No blending, no dithering (17.3.5, 17.3.10 off).
//
// The depth test runs before the twin here; the result is the same as GL's
// order (15 then 17.3.4) because the twins neither discard nor write depth.
#include "cpu/draw_state.h"
#include "cpu/framebuffer.h"
#include "cpu/line_rasterizer.h"
#include "cpu/quad_textures.h"
#include "cpu/rasterizer.h"

namespace sheen::cpu {

// Runs draw's fragment twin on a quad whose fragments `shaded` (bit k) reach
// a pixel; the others are helpers. The exact renderer shares it
// (exact/exact_shading.cpp).
glsl_quad::vec4 run_fragment_twin(const DrawState& draw, const QuadVaryings& varyings, unsigned shaded,
                                  QuadTextures& textures);

// The varyings of one thread's quads, reused from quad to quad: a quad
// overwrites the ones its draw's twin reads (FragmentTwin::varyings) and the
// others stay 0, so nothing is cleared per quad (clearing all kMaxVaryings
// per quad took about 3% of a frame); they are cleared when the draw changes.
class VaryingScratch {
 public:
  QuadVaryings& for_draw(const DrawState& draw) {
    if (&draw != draw_) {
      values_ = {};
      draw_ = &draw;
    }
    return values_;
  }

 private:
  QuadVaryings values_{};
  const DrawState* draw_ = nullptr;
};

// Shades triangles' blocks of quads (rasterizer.h). With two quads per lane
// vector (lanes.h), small triangles leave many blocks with one quad to
// shade, which would waste half the lanes: such a quad (its depth tested)
// is held until the next such quad of the same draw joins it, each quad with
// its own triangle's vertices and derivatives, so every lane computes what
// it computes in its own block. The held quad is shaded first (alone) when
// a block at its place arrives, the draw changes, or flush is called;
// nothing else can read or write its pixels in between.
class QuadPairs {
 public:
  void shade(const Quad& quad, const RasterTriangle& triangle, const DrawState& draw, TileTarget& target,
             QuadTextures& textures, VaryingScratch& varyings);
  // Before anything else writes the target (a line, the tile's end).
  void flush(TileTarget& target, QuadTextures& textures, VaryingScratch& varyings);
  // How many times two held-back quads were shaded together (tests read it).
  std::size_t paired() const { return paired_; }

 private:
  struct Held {
    const DrawState* draw = nullptr;
    TileTarget::QuadSpot at;
    unsigned passed = 0;  // its four fragments' bits
    std::array<std::uint32_t, 3> id{};
    Lanes depth{};  // the quad's values in every quad's lanes
    std::array<Lanes, 3> weights{};
  };
  bool overlaps(const TileTarget::QuadPos& at) const;

  Held held_;
  bool holding_ = false;
  std::size_t paired_ = 0;
};

// A line's block of quads at (x, y) (rasterizer.h's Quad); mask bit k: lane
// k's fragment is one of the line's. Varyings and depth per 14.5.1 from
// line_parameter: perspective-correct, depth linear in t.
void shade_line_quad(int x, int y, unsigned mask, const RasterLine& line, const DrawState& draw,
                     TileTarget& target, QuadTextures& textures, VaryingScratch& varyings);

}  // namespace sheen::cpu
