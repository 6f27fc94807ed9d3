#include "exact/exact_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "cpu/draw_list.h"
#include "cpu/twins/twins.h"
#include "exact/ray_shapes.h"
#include "exact/ray_torus.h"

namespace sheen::exact {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// A helper's (u, v) offset is at most a quarter turn: at a silhouette the
// tangent-plane footprint grows without bound, and the coarsest level is the
// right answer long before this.
constexpr double kMaxParameterStep = 0.25;

Surface surface_of(const cpu::DrawState& d) {
  if (d.vertex == &cpu::kMarkerVert) return Surface::marker;
  if (d.vertex == &cpu::kBackdropVert) return Surface::backdrop;
  return Surface::torus;
}

// Where the ray meets the plane through p with normal n, ahead of its origin.
std::optional<glm::dvec3> plane_point(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& p,
                                      const glm::dvec3& n) {
  const double denom = glm::dot(d, n);
  if (denom == 0.0) return std::nullopt;
  const double t = glm::dot(p - o, n) / denom;
  if (!(t > 0.0) || !std::isfinite(t)) return std::nullopt;
  return o + t * d;
}

// The component of dp along the tangent `axis`, in units of the parameter.
double parameter_step(const glm::dvec3& dp, const glm::dvec3& axis) {
  const double len2 = glm::dot(axis, axis);
  if (!(len2 > 0.0)) return 0.0;  // degenerate direction (u on the axis of a horn torus)
  return std::clamp(glm::dot(dp, axis) / len2, -kMaxParameterStep, kMaxParameterStep);
}

// torus.vert's frame at (u, v): normal N and the derivatives of F.
void torus_frame(double R, double r, const glm::dvec2& uv, SurfaceHit& hit) {
  const double phi = kTwoPi * uv.x, theta = kTwoPi * uv.y;
  const double cp = std::cos(phi), sp = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  hit.normal = {cp * ct, sp * ct, st};
  hit.dp_du = kTwoPi * (R + r * ct) * glm::dvec3(-sp, cp, 0.0);
  hit.dp_dv = kTwoPi * r * glm::dvec3(-st * cp, -st * sp, ct);
}

void take_hit(Surface surface, double t, const glm::dvec3& origin, const glm::dvec3& direction, SurfaceHit& best) {
  best.surface = surface;
  best.depth = t;
  best.point = origin + t * direction;
}

void bounds(const std::vector<glm::dvec3>& points, glm::dvec3& lo, glm::dvec3& hi) {
  lo = hi = points.empty() ? glm::dvec3(0.0) : points.front();
  for (const glm::dvec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

}  // namespace

ExactScene::ExactScene(const Scene& scene, AssetLibrary& assets, const cpu::TwinVariant& variant)
    : frame_(make_scene_frame(scene)), draws_(cpu::make_draws(scene, frame_, assets, variant)) {
  for (std::size_t i = 0; i < draws_.size(); ++i) {
    draw_index_[static_cast<int>(surface_of(draws_[i]))] = static_cast<int>(i);
  }
  size_ = {scene.width, scene.height};
  inverse_projection_ = glm::inverse(frame_.projection);
  inverse_model_view_ = glm::inverse(frame_.model_view);
  inverse_view_ = glm::inverse(frame_.view);
  near_ = scene.camera.near_plane;
  far_ = scene.camera.far_plane;
  R_ = frame_.torus_info.x;
  r_ = frame_.torus_info.y;
  const glm::dmat4 marker = light_marker_model(frame_);
  marker_center_ = glm::dvec3(marker[3]);
  marker_radius_ = glm::length(glm::dvec3(marker[0]));
  if (has(Surface::backdrop)) bounds(draw(Surface::backdrop).attributes, box_lo_, box_hi_);
  background_ = glm::dvec4(scene.background_color, 0.0);  // glClear (17.4.3)
  clamp_ = scene.format == OutputFormat::png;
}

// 13.6 inverted: window -> NDC -> a point on the near plane in eye space; the
// direction is scaled to z = -1 so that t along it is the eye-space depth.
glm::dvec3 ExactScene::eye_direction(double x, double y) const {
  const glm::dvec4 ndc(2.0 * x / size_.x - 1.0, 2.0 * y / size_.y - 1.0, -1.0, 1.0);
  const glm::dvec4 q = inverse_projection_ * ndc;
  const glm::dvec3 p = glm::dvec3(q) / q.w;
  return p / -p.z;
}

// Model-view and view are affine, so t keeps its meaning in both spaces.
ExactScene::Ray ExactScene::object_ray(const glm::dvec3& eye_dir) const {
  return {glm::dvec3(inverse_model_view_[3]), glm::dmat3(inverse_model_view_) * eye_dir};
}

ExactScene::Ray ExactScene::world_ray(const glm::dvec3& eye_dir) const {
  return {glm::dvec3(inverse_view_[3]), glm::dmat3(inverse_view_) * eye_dir};
}

// Draw order decides ties, as GL_LESS does (17.3.4): a later surface must be nearer.
void ExactScene::hit_torus(const glm::dvec3& eye_dir, SurfaceHit& best) const {
  const Ray ray = object_ray(eye_dir);
  const std::optional<TorusHit> hit = intersect_torus(ray.origin, ray.direction, R_, r_, near_, far_);
  if (!hit) return;
  const glm::dvec2 uv = torus_parameters(*hit, R_);
  best.surface = Surface::torus;
  best.depth = hit->t;
  best.attribute = glm::dvec3(uv, 0.0);
  best.point = hit->point;
  torus_frame(R_, r_, uv, best);
}

// A later draw replaces `best` only if strictly nearer.
double ExactScene::depth_limit(const SurfaceHit& best) const {
  return best.surface == Surface::none ? far_ : std::nextafter(best.depth, 0.0);
}

void ExactScene::hit_marker(const glm::dvec3& eye_dir, SurfaceHit& best) const {
  const Ray ray = world_ray(eye_dir);
  const std::optional<double> t =
      intersect_sphere(ray.origin, ray.direction, marker_center_, marker_radius_, near_, depth_limit(best));
  if (!t) return;
  take_hit(Surface::marker, *t, ray.origin, ray.direction, best);
  best.attribute = (best.point - marker_center_) / marker_radius_;
}

void ExactScene::hit_backdrop(const glm::dvec3& eye_dir, SurfaceHit& best) const {
  const Ray ray = world_ray(eye_dir);
  const std::optional<BoxHit> hit =
      intersect_box_surface(ray.origin, ray.direction, box_lo_, box_hi_, near_, depth_limit(best));
  if (!hit) return;
  take_hit(Surface::backdrop, hit->t, ray.origin, ray.direction, best);
  best.point[hit->axis] = hit->plane;  // exactly on the face
  best.normal = glm::dvec3(0.0);
  best.normal[hit->axis] = 1.0;
  best.attribute = best.point;
}

SurfaceHit ExactScene::trace(double x, double y) const {
  const glm::dvec3 eye_dir = eye_direction(x, y);
  SurfaceHit best;
  if (has(Surface::torus)) hit_torus(eye_dir, best);
  if (has(Surface::marker)) hit_marker(eye_dir, best);
  if (has(Surface::backdrop)) hit_backdrop(eye_dir, best);
  return best;
}

glm::dvec3 ExactScene::torus_helper(const SurfaceHit& hit, const glm::dvec3& eye_dir) const {
  const Ray ray = object_ray(eye_dir);
  const std::optional<glm::dvec3> p = plane_point(ray.origin, ray.direction, hit.point, hit.normal);
  if (!p) return glm::dvec3(hit.attribute.x + kMaxParameterStep, hit.attribute.y + kMaxParameterStep, 0.0);
  const glm::dvec3 dp = *p - hit.point;
  // dF/du and dF/dv are orthogonal, so each step is a projection.
  return {hit.attribute.x + parameter_step(dp, hit.dp_du), hit.attribute.y + parameter_step(dp, hit.dp_dv), 0.0};
}

glm::dvec3 ExactScene::helper_attribute(const SurfaceHit& hit, double x, double y) const {
  const glm::dvec3 eye_dir = eye_direction(x, y);
  if (hit.surface == Surface::torus) return torus_helper(hit, eye_dir);
  if (hit.surface == Surface::backdrop) {
    const Ray ray = world_ray(eye_dir);
    return plane_point(ray.origin, ray.direction, hit.point, hit.normal).value_or(hit.attribute);
  }
  return hit.attribute;
}

}  // namespace sheen::exact
