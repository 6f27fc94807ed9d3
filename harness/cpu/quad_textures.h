#pragma once
// Texture calls of a 2x2 quad, executed the way a GPU executes them: the
// four fragments run in lockstep, so when the quad reaches its k-th texture
// call the coordinates of all four are known, and their coarse differences
// give the derivatives for the level of detail (GL 4.5 compat 8.14.1, 15.2.3:
// dFdx, dFdy "may be computed ... with one value per 2x2 quad").
//
// A twin is plain straight-line C++, so the lockstep is replayed in stages:
// in stage s each fragment runs the twin once; calls before s return the
// results resolved in earlier stages, call s records its coordinate, later
// calls return zero. resolve(s) then samples call s for the fragments asked
// for. Stage n (n = calls per fragment) only replays results. Dependent reads
// (task 8: the cube map lookup depends on the normal map) therefore see the
// right coordinates; twins make no texture call in non-uniform control flow,
// which end() checks (same number and kinds of calls in every run).
#include <array>

#include <glm/glm.hpp>

#include "assets/texture_data.h"
#include "cpu/texture_model.h"

namespace sheen::cpu {

// What each texture unit holds for one draw; null where the twin reads none.
struct BoundTextures {
  std::array<const MipChain*, 3> unit2d{};  // 0 normalMap, 1 decal, 2 heightField
  const CubeMips* cube = nullptr;            // 3 envmap
};

class QuadTextures {
 public:
  static constexpr int kMaxCalls = 8;

  explicit QuadTextures(TextureModel model = TextureModel::exact) : model_(model) {}

  void bind(const BoundTextures* textures) { textures_ = textures; }
  // The four fragments sit one pixel apart unless told otherwise: the exact
  // renderer runs its quads h pixels apart and sets 1 / h, so the differences
  // become derivatives per pixel.
  void set_derivative_scale(double per_pixel) { derivative_scale_ = per_pixel; }

  // Starts one run of the twin for fragment k (0..3) in stage `stage`.
  void begin(int stage, int fragment) {
    stage_ = stage;
    fragment_ = fragment;
    count_ = 0;
  }
  // Ends it; returns how many texture calls it made.
  int end() const { return count_; }
  // Samples call `stage` for the fragments in `fragments` (bit k).
  void resolve(int stage, unsigned fragments);

  glm::dvec4 texture2D(int unit, const glm::dvec2& st) { return call(unit, false, glm::dvec3(st, 0.0)); }
  glm::dvec4 textureCube(int unit, const glm::dvec3& direction) { return call(unit, true, direction); }

 private:
  struct Call {
    int unit = 0;
    bool cube = false;
    std::array<glm::dvec3, 4> coord{};
    std::array<glm::dvec4, 4> result{};
  };
  // Inline (with begin, end): every twin run passes through here once per
  // texture call, several runs per fragment.
  glm::dvec4 call(int unit, bool cube, const glm::dvec3& coord) {
    const int k = count_++;
    if (k >= kMaxCalls) fail_call("a twin makes more texture calls than QuadTextures::kMaxCalls");
    if (k > stage_) return glm::dvec4(0.0);
    Call& c = calls_[k];
    if (k == stage_) {
      if (fragment_ == 0) {
        c.unit = unit;
        c.cube = cube;
      }
      c.coord[fragment_] = coord;
    }
    if (c.unit != unit || c.cube != cube) fail_call("texture call k differs between fragments of a quad");
    return k == stage_ ? glm::dvec4(0.0) : c.result[fragment_];
  }
  [[noreturn]] static void fail_call(const char* what);

  TextureModel model_;
  double derivative_scale_ = 1.0;
  const BoundTextures* textures_ = nullptr;
  std::array<Call, kMaxCalls> calls_{};
  int stage_ = 0;
  int fragment_ = 0;
  int count_ = 0;
};

}  // namespace sheen::cpu
