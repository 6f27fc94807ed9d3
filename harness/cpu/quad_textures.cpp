#include "cpu/quad_textures.h"

#include <stdexcept>

#include "cpu/texture_sampler.h"

namespace sheen::cpu {
namespace {

[[noreturn]] void fail(const char* what) {
  throw std::logic_error(std::string("CPU reference: ") + what);
}

}  // namespace

void QuadTextures::fail_call(const char* what) { fail(what); }

void QuadTextures::resolve(int stage, unsigned fragments) {
  Call& c = calls_[stage];
  // Coarse derivatives, one per quad (rasterizer.h's fragment order).
  const glm::dvec3 ddx = (c.coord[1] - c.coord[0]) * derivative_scale_;
  const glm::dvec3 ddy = (c.coord[2] - c.coord[0]) * derivative_scale_;
  if (c.cube) {
    if (textures_->cube == nullptr) fail("cube map unit not bound");
    for (int k = 0; k < 4; ++k) {
      if (fragments & (1u << k)) c.result[k] = sample_cube(*textures_->cube, c.coord[k], ddx, ddy, model_);
    }
    return;
  }
  const MipChain* mips = c.unit < 3 ? textures_->unit2d[c.unit] : nullptr;
  if (mips == nullptr) fail("2D texture unit not bound");
  // One level of detail serves the four fragments.
  const glm::dvec2 dx = glm::dvec2(ddx);
  const glm::dvec2 dy = glm::dvec2(ddy);
  const Image8& level0 = mips->levels[0];
  const double lambda = filter_lambda({level0.width, level0.height}, dx, dy, model_);
  for (int k = 0; k < 4; ++k) {
    if (fragments & (1u << k)) c.result[k] = sample_mipmapped(*mips, Wrap::repeat, glm::dvec2(c.coord[k]), lambda, model_);
  }
}

}  // namespace sheen::cpu
