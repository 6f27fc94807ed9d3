#include "cpu/quad_textures.h"

#include <stdexcept>
#include <string>

#include "cpu/quad_sampler.h"
#include "cpu/texture_sampler.h"

namespace sheen::cpu {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::logic_error("CPU reference: " + what); }

// Lane k's coordinates as one vector.
glm::dvec2 lane(const QuadCoord2& c, int k) { return {c[0][k], c[1][k]}; }
glm::dvec3 lane(const QuadCoord3& c, int k) { return {c[0][k], c[1][k], c[2][k]}; }

// Coarse derivatives, one per quad (rasterizer.h's fragment order).
template <class Coord>
auto ddx(const Coord& c, double scale) { return (lane(c, 1) - lane(c, 0)) * scale; }
template <class Coord>
auto ddy(const Coord& c, double scale) { return (lane(c, 2) - lane(c, 0)) * scale; }

}  // namespace

void QuadTextures::end_quad() const {
  if (made_ != calls_) {
    fail("a twin made " + std::to_string(made_) + " texture calls, its FragmentTwin declares " +
         std::to_string(calls_));
  }
}

unsigned QuadTextures::next_call_fragments() {
  const int k = made_++;
  if (k >= calls_) fail("a twin makes more texture calls than its FragmentTwin declares");
  return k + 1 < calls_ ? (kDerivativeFragments | shaded_) : shaded_;
}

QuadColor QuadTextures::texture2D(int unit, const QuadCoord2& st, int channels) {
  const unsigned fragments = next_call_fragments();
  const auto u = static_cast<std::size_t>(unit);
  const MipChain* mips = u < textures_->unit2d.size() ? textures_->unit2d[u] : nullptr;
  if (mips == nullptr) fail("2D texture unit not bound");
  // One level of detail serves the four fragments.
  const Image8& level0 = mips->levels[0];
  const double lambda = filter_lambda({level0.width, level0.height}, ddx(st, derivative_scale_),
                                      ddy(st, derivative_scale_), model_);
  return sample_mipmapped_quad(*mips, Wrap::repeat, st, lambda, fragments, model_, channels);
}

QuadColor QuadTextures::textureCube(int /*unit*/, const QuadCoord3& direction, int channels) {
  const unsigned fragments = next_call_fragments();
  if (textures_->cube == nullptr) fail("cube map unit not bound");  // the only cube unit
  const glm::dvec3 dx = ddx(direction, derivative_scale_), dy = ddy(direction, derivative_scale_);
  return sample_cube_quad(*textures_->cube, direction, dx, dy, fragments, model_, channels);
}

}  // namespace sheen::cpu
