#pragma once
// A scene as the exact renderer sees it: the draws of cpu/draw_list.h (the
// same twins, uniforms and bound mip levels as the raster reference) and, per
// window position, a camera ray and the nearest surface it meets: the torus
// (ray_torus.h), the light marker sphere, the backdrop cube.
#include <vector>

#include <glm/glm.hpp>

#include "assets/asset_library.h"
#include "cpu/draw_state.h"
#include "scene/scene.h"
#include "scene/scene_frame.h"

namespace sheen::exact {

enum class Surface { none, torus, marker, backdrop };

struct SurfaceHit {
  Surface surface = Surface::none;
  double depth = 0.0;          // eye-space depth, in (near, far]
  glm::dvec3 attribute{0.0};   // the vertex twin's input: torus (u, v, 0), else the position
  // The tangent plane (torus: object space, backdrop: world space) and the
  // torus's dF/du, dF/dv: the ray differentials of the helper fragments.
  glm::dvec3 point{0.0}, normal{0.0}, dp_du{0.0}, dp_dv{0.0};
};

class ExactScene {
 public:
  // Error(ExitCode::input) for a shader without a twin (as render_cpu).
  ExactScene(const Scene& scene, AssetLibrary& assets, const cpu::TwinVariant& variant = {});
  ExactScene(const ExactScene&) = delete;  // the draws point to frame_
  ExactScene& operator=(const ExactScene&) = delete;

  // The nearest surface at window position (x, y) (y = 0 at the bottom).
  SurfaceHit trace(double x, double y) const;
  // The attribute of a helper fragment at (x, y) of the quad around `hit`: its
  // ray meets the tangent plane of hit, which gives the offset of (u, v) to
  // first order (pbrt 10.1); the helper stays on hit's surface at silhouettes.
  glm::dvec3 helper_attribute(const SurfaceHit& hit, double x, double y) const;

  const cpu::DrawState& draw(Surface surface) const { return draws_[draw_index_[static_cast<int>(surface)]]; }
  glm::dvec4 background() const { return background_; }
  bool clamps_colour() const { return clamp_; }

 private:
  struct Ray {
    glm::dvec3 origin, direction;  // t along direction is the eye-space depth
  };
  glm::dvec3 eye_direction(double x, double y) const;
  Ray object_ray(const glm::dvec3& eye_dir) const;
  Ray world_ray(const glm::dvec3& eye_dir) const;
  bool has(Surface surface) const { return draw_index_[static_cast<int>(surface)] >= 0; }
  double depth_limit(const SurfaceHit& best) const;
  void hit_torus(const glm::dvec3& eye_dir, SurfaceHit& best) const;
  void hit_marker(const glm::dvec3& eye_dir, SurfaceHit& best) const;
  void hit_backdrop(const glm::dvec3& eye_dir, SurfaceHit& best) const;
  glm::dvec3 torus_helper(const SurfaceHit& hit, const glm::dvec3& eye_dir) const;

  SceneFrame frame_;
  std::vector<cpu::DrawState> draws_;
  int draw_index_[4] = {-1, -1, -1, -1};
  glm::dvec2 size_{1.0};
  glm::dmat4 inverse_projection_{1.0}, inverse_model_view_{1.0}, inverse_view_{1.0};
  double near_ = 0.1, far_ = 100.0;
  double R_ = 1.5, r_ = 0.5;
  glm::dvec3 marker_center_{0.0};
  double marker_radius_ = 0.1;
  glm::dvec3 box_lo_{0.0}, box_hi_{0.0};
  glm::dvec4 background_{0.0};
  bool clamp_ = true;
};

}  // namespace sheen::exact
