#pragma once
// Ray-torus intersection for the exact renderer (docs/reference.md, "The
// exact renderer"). The torus of torus.vert, F(u, v) = ((R + r cos 2pi v)
// cos 2pi u, (R + r cos 2pi v) sin 2pi u, r sin 2pi v), is the zero set of
//   (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2) = q_outer * q_inner,
//   q_outer = (rho - R)^2 + z^2 - r^2,  q_inner = (rho + R)^2 + z^2 - r^2,
// rho = sqrt(x^2 + y^2). q_inner has zeros only for r > R (the spindle
// torus's inner "lemon", which F covers too, with R + r cos 2pi v < 0).
#include <optional>

#include <glm/glm.hpp>

namespace sheen::exact {

struct TorusHit {
  double t = 0.0;         // origin + t * direction
  glm::dvec3 point{0.0};  // object space
  bool inner = false;     // on the lemon (q_inner = 0) rather than the outer surface
};

// The first hit with t in (t_min, t_max], or nullopt. R, r >= 0; direction
// need not be unit length (t is in its units). Double precision throughout.
std::optional<TorusHit> intersect_torus(const glm::dvec3& origin, const glm::dvec3& direction, double R, double r,
                                        double t_min, double t_max);

// The surface parameters (u, v) in [0, 1)^2 of a hit: F(u, v) = hit.point.
glm::dvec2 torus_parameters(const TorusHit& hit, double R);

}  // namespace sheen::exact
