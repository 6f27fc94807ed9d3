#pragma once
// Ray intersections with the two other surfaces a scene draws (cpu/draw_list.h):
// the light marker (a sphere; the raster path tessellates it 20 x 20) and the
// backdrop (an axis-aligned cube around the world origin).
#include <optional>

#include <glm/glm.hpp>

namespace sheen::exact {

// The first t in (t_min, t_max] where origin + t * direction meets the sphere.
std::optional<double> intersect_sphere(const glm::dvec3& origin, const glm::dvec3& direction,
                                       const glm::dvec3& center, double radius, double t_min, double t_max);

struct BoxHit {
  double t = 0.0;
  int axis = 0;        // the face's normal axis
  double plane = 0.0;  // the face lies at coordinate `axis` = plane
};

// The first t in (t_min, t_max] where the ray meets the surface of the box
// [lo, hi] (entering it, or leaving it from inside).
std::optional<BoxHit> intersect_box_surface(const glm::dvec3& origin, const glm::dvec3& direction,
                                            const glm::dvec3& lo, const glm::dvec3& hi, double t_min,
                                            double t_max);

}  // namespace sheen::exact
