#include "exact/ray_shapes.h"

#include <cmath>
#include <limits>

namespace sheen::exact {
namespace {

bool in_range(double t, double t_min, double t_max) { return t > t_min && t <= t_max; }

}  // namespace

std::optional<double> intersect_sphere(const glm::dvec3& origin, const glm::dvec3& direction,
                                       const glm::dvec3& center, double radius, double t_min, double t_max) {
  const double len2 = glm::dot(direction, direction);
  if (!(len2 > 0.0)) return std::nullopt;
  const glm::dvec3 o = origin - center;
  const double b = glm::dot(o, direction) / len2;  // closest approach at t = -b
  const glm::dvec3 closest = o - b * direction;    // no cancellation in b^2 - c
  const double disc = (radius * radius - glm::dot(closest, closest)) / len2;
  if (disc < 0.0) return std::nullopt;
  const double half = std::sqrt(disc);
  if (in_range(-b - half, t_min, t_max)) return -b - half;
  if (in_range(-b + half, t_min, t_max)) return -b + half;
  return std::nullopt;
}

std::optional<BoxHit> intersect_box_surface(const glm::dvec3& origin, const glm::dvec3& direction,
                                            const glm::dvec3& lo, const glm::dvec3& hi, double t_min,
                                            double t_max) {
  // Slabs: the ray is inside the box for t in [enter, leave].
  constexpr double inf = std::numeric_limits<double>::infinity();
  BoxHit enter{-inf, 0, 0.0}, leave{inf, 0, 0.0};
  for (int a = 0; a < 3; ++a) {
    if (direction[a] == 0.0) {
      if (origin[a] < lo[a] || origin[a] > hi[a]) return std::nullopt;
      continue;
    }
    double t0 = (lo[a] - origin[a]) / direction[a], t1 = (hi[a] - origin[a]) / direction[a];
    double p0 = lo[a], p1 = hi[a];
    if (t0 > t1) {
      std::swap(t0, t1);
      std::swap(p0, p1);
    }
    if (t0 > enter.t) enter = {t0, a, p0};
    if (t1 < leave.t) leave = {t1, a, p1};
  }
  if (enter.t > leave.t) return std::nullopt;
  if (in_range(enter.t, t_min, t_max)) return enter;
  if (in_range(leave.t, t_min, t_max)) return leave;
  return std::nullopt;
}

}  // namespace sheen::exact
