#pragma once
// The error the raster reference is predicted to have against the exact
// (ray-traced) one: the tessellation of the 80 x 40 grid, nothing else. Both
// references run the same twins in double, one sample at each pixel centre
// (GL 4.5 compatibility spec 14.6.1), so what is left is the flat triangles
// and the linear (14.9) interpolation of varyings across a grid cell.
// docs/stress.md, "Predicted error", derives every term.
#include "scene/scene.h"

namespace sheen {

struct PredictedError {
  double sagitta = 0.0;         // world: chord deviation (R + r)(1 - cos(pi/steps_u)) + r(1 - cos(pi/steps_v))
  double cell = 0.0;            // world: longest grid edge, max((R + r) 2pi/steps_u, r 2pi/steps_v)
  double frame_turn = 0.0;      // radians the surface frame turns across one cell
  double eye_distance = 0.0;    // eye to the nearest torus point (at least the near plane)
  double light_distance = 0.0;  // light to the nearest torus point
  double pixels_per_unit = 0.0;  // pixels per world unit at eye_distance
  double direction_error = 0.0;  // radians: a linearly interpolated direction vs the exact one
  double position_px = 0.0;      // silhouette + shading shift, pixels
  int deviation_px = 0;          // tier-2 search radius: ceil(position_px) + 1, at most kMaxDeviationPx
  double colour = 0.0;           // colour units a shading term may differ by after that shift
};

inline constexpr int kMaxDeviationPx = 16;

// Distance from p (object space) to the torus surface of radii R, r.
double torus_surface_distance(const glm::dvec3& p, double major_radius, double minor_radius);

PredictedError predict_raster_error(const Scene& scene);

}  // namespace sheen
