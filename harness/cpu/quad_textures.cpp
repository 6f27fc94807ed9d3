#include "cpu/quad_textures.h"

#include <stdexcept>

#include "cpu/texture_sampler.h"

namespace sheen::cpu {
namespace {

[[noreturn]] void fail(const char* what) {
  throw std::logic_error(std::string("CPU reference: ") + what);
}

}  // namespace

void QuadTextures::begin(int stage, int fragment) {
  stage_ = stage;
  fragment_ = fragment;
  count_ = 0;
}

int QuadTextures::end() { return count_; }

glm::dvec4 QuadTextures::call(int unit, bool cube, const glm::dvec3& coord) {
  const int k = count_++;
  if (k >= kMaxCalls) fail("a twin makes more texture calls than QuadTextures::kMaxCalls");
  if (k > stage_) return glm::dvec4(0.0);
  Call& c = calls_[k];
  if (k == stage_) {
    if (fragment_ == 0) {
      c.unit = unit;
      c.cube = cube;
    }
    c.coord[fragment_] = coord;
  }
  if (c.unit != unit || c.cube != cube) fail("texture call k differs between fragments of a quad");
  return k == stage_ ? glm::dvec4(0.0) : c.result[fragment_];
}

glm::dvec4 QuadTextures::texture2D(int unit, const glm::dvec2& st) {
  return call(unit, false, glm::dvec3(st, 0.0));
}

glm::dvec4 QuadTextures::textureCube(int unit, const glm::dvec3& direction) {
  return call(unit, true, direction);
}

void QuadTextures::resolve(int stage, unsigned fragments) {
  Call& c = calls_[stage];
  if (c.cube) {
    if (textures_->cube == nullptr) fail("cube map unit not bound");
    for (int k = 0; k < 4; ++k) {
      if (fragments & (1u << k)) c.result[k] = sample_cube(*textures_->cube, c.coord[k], c.coord, model_);
    }
    return;
  }
  const MipChain* mips = c.unit < 3 ? textures_->unit2d[c.unit] : nullptr;
  if (mips == nullptr) fail("2D texture unit not bound");
  // Coarse derivatives, one per quad (rasterizer.h's fragment order), so
  // one level of detail serves the four fragments.
  const glm::dvec2 dx = glm::dvec2(c.coord[1] - c.coord[0]);
  const glm::dvec2 dy = glm::dvec2(c.coord[2] - c.coord[0]);
  const Image8& level0 = mips->levels[0];
  const double lambda = lod_lambda({level0.width, level0.height}, dx, dy, model_);
  for (int k = 0; k < 4; ++k) {
    if (fragments & (1u << k)) c.result[k] = sample_mipmapped(*mips, Wrap::repeat, glm::dvec2(c.coord[k]), lambda, model_);
  }
}

}  // namespace sheen::cpu
