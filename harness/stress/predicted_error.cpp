#include "stress/predicted_error.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scene/scene_frame.h"

namespace sheen {
namespace {

constexpr double kPi = std::numbers::pi;

double max_component(const glm::dvec4& v) { return std::max({v.r, v.g, v.b}); }

// Pixels per world unit at distance z (perspective, 13.6: the viewport maps
// NDC [-1,1] to `height` pixels; cot(fov/2) scales eye y to NDC).
double pixels_per_unit(const Scene& scene, double z) {
  const double half_fov = scene.camera.fov_y_degrees * kPi / 360.0;
  return 0.5 * scene.height / std::tan(half_fov) / z;
}

// Angle between a linearly interpolated unit-vector field and the exact one,
// for a field that turns by `turn` radians across the cell: the chord of an
// arc of angle t departs from it by at most t^2/8 (in radians, after
// normalisation), capped at pi.
double interpolation_angle(double turn) { return std::min(kPi, turn * turn / 8.0); }

// A Lambert term changes by at most |LMd| per radian; a Blinn term
// pow(cos a, s), s >= 1, by at most |LMs| sqrt(s) per radian (max of
// s sin a cos^(s-1) a is below sqrt(s)), and never by more than |LMs|. For
// s < 1 its slope is unbounded where cos a -> 0 (a step of |LMs| at s = 0),
// so only |LMs| bounds it.
double shading_colour_bound(const SceneFrame& frame, double angle) {
  const double diffuse = max_component(frame.LMd) * std::min(angle, 1.0);
  const double share = frame.shininess < 1.0 ? 1.0 : std::min(1.0, std::sqrt(frame.shininess) * angle);
  const double specular = max_component(frame.LMs) * share;
  return diffuse + specular;
}

}  // namespace

double torus_surface_distance(const glm::dvec3& p, double major_radius, double minor_radius) {
  const double ring = std::hypot(p.x, p.y) - major_radius;
  return std::abs(std::hypot(ring, p.z) - minor_radius);
}

PredictedError predict_raster_error(const Scene& scene) {
  const SceneFrame frame = make_scene_frame(scene);
  const double R = scene.major_radius, r = scene.minor_radius;
  const double du = 2.0 * kPi / scene.steps_u, dv = 2.0 * kPi / scene.steps_v;
  PredictedError e;
  e.sagitta = (R + r) * (1.0 - std::cos(du / 2.0)) + r * (1.0 - std::cos(dv / 2.0));
  e.cell = std::max((R + r) * du, r * dv);
  e.frame_turn = std::min(kPi, std::max(du, dv));
  e.eye_distance = std::max(scene.camera.near_plane, torus_surface_distance(frame.eye_position, R, r));
  e.light_distance = torus_surface_distance(frame.light_position, R, r);
  e.pixels_per_unit = pixels_per_unit(scene, e.eye_distance);
  // To-eye and to-light vectors turn by the frame's turn plus the angle one
  // cell subtends from the eye or light.
  const double eye_turn = e.frame_turn + std::min(kPi, e.cell / e.eye_distance);
  const double light_turn = e.frame_turn + std::min(kPi, e.cell / std::max(e.light_distance, 1e-300));
  e.direction_error = interpolation_angle(std::max(eye_turn, light_turn));
  // A direction that turns by eye_turn over c pixels and is off by
  // eye_turn^2/8 shows what the exact one shows c * eye_turn / 8 pixels away.
  const double cell_px = e.cell * e.pixels_per_unit;
  e.position_px = e.sagitta * e.pixels_per_unit + cell_px * std::min(eye_turn, kPi) / 8.0;
  const double deviation = std::ceil(std::min(e.position_px, double(kMaxDeviationPx))) + 1.0;
  e.deviation_px = static_cast<int>(std::min(deviation, double(kMaxDeviationPx)));
  e.colour = shading_colour_bound(frame, e.direction_error);
  return e;
}

}  // namespace sheen
