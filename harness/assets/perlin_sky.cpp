// The two built-in environments (procedural.h), each a function of the
// normalised view direction d (y up): a sky above, a silhouette of hills or
// dunes on the horizon, ground below. Noise is stb_perlin's fixed-table fbm
// (the implementation lives in libstb), so the faces are deterministic.
#include <stb/stb_perlin.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "assets/procedural_builders.h"

namespace sheen::builtin {
namespace {

constexpr int kFaceSize = 256;

double fbm(const glm::dvec3& p, int octaves) {
  return stb_perlin_fbm_noise3(static_cast<float>(p.x), static_cast<float>(p.y),
                               static_cast<float>(p.z), 2.0f, 0.5f, octaves);
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double elevation(const glm::dvec3& d) { return std::asin(std::clamp(d.y, -1.0, 1.0)); }

// The horizontal direction as a point on the unit circle (z = 0 plane of the
// noise), so silhouettes are continuous all the way round.
glm::dvec3 horizon_point(const glm::dvec3& d, double scale, double seed) {
  const double rho = std::max(std::hypot(d.x, d.z), 1e-9);
  return {scale * d.x / rho, scale * d.z / rho, seed};
}

// Where a downward ray meets the ground plane y = -1.
glm::dvec2 ground_point(const glm::dvec3& d) {
  const double depth = std::max(-d.y, 0.02);
  return {d.x / depth, d.z / depth};
}

glm::dvec3 sky_gradient(const glm::dvec3& horizon, const glm::dvec3& zenith, double elev, double power) {
  return glm::mix(horizon, zenith, std::pow(std::clamp(elev / (std::numbers::pi / 2), 0.0, 1.0), power));
}

// --- cloudy_hills ---------------------------------------------------------
const glm::dvec3 kBlueHorizon{0.75, 0.85, 0.95};
const glm::dvec3 kNearHill{0.25, 0.50, 0.20};

glm::dvec3 cloudy_sky(const glm::dvec3& d, double elev) {
  const glm::dvec3 sky = sky_gradient(kBlueHorizon, {0.22, 0.45, 0.82}, elev, 0.5);
  const double n = fbm(d * 3.0 + glm::dvec3(0.3, 0.0, 0.7), 5);
  const double cover = smoothstep(0.0, 0.5, n) * smoothstep(0.02, 0.25, d.y);
  return glm::mix(sky, glm::dvec3(0.97, 0.97, 0.99) * (0.88 + 0.12 * cover), cover);
}

glm::dvec3 cloudy_hills_colour(const glm::dvec3& d) {
  const double elev = elevation(d);
  if (d.y < 0.0) {  // fields, fading into the near hills' colour toward the horizon
    const glm::dvec2 p = ground_point(d);
    const double n = fbm({0.8 * p.x, 0.8 * p.y, 3.3}, 3);
    const glm::dvec3 field = glm::mix(glm::dvec3(0.30, 0.50, 0.18), glm::dvec3(0.45, 0.58, 0.22),
                                      smoothstep(-0.3, 0.3, n));
    return glm::mix(kNearHill, field, std::exp(-0.08 * glm::length(p)));
  }
  if (elev > 0.2) return cloudy_sky(d, elev);
  const double near_ridge = std::max(0.01, 0.025 + 0.035 * fbm(horizon_point(d, 3.5, 9.1), 3));
  if (elev < near_ridge) return kNearHill * (0.9 + 0.1 * elev / near_ridge);
  const double far_ridge = 0.07 + 0.05 * fbm(horizon_point(d, 2.0, 1.7), 3);
  if (elev < far_ridge) return glm::mix(glm::dvec3(0.30, 0.52, 0.35), kBlueHorizon, 0.35);
  return cloudy_sky(d, elev);
}

// --- foggy_desert ---------------------------------------------------------
const glm::dvec3 kHaze{0.87, 0.85, 0.80};
const glm::dvec3 kSand{0.86, 0.72, 0.50};
const glm::dvec3 kFarDune = glm::mix(kHaze, kSand, 0.45);

glm::dvec3 foggy_desert_colour(const glm::dvec3& d) {
  const double elev = elevation(d);
  if (d.y < 0.0) {  // rippled sand, lost in the haze toward the horizon
    const glm::dvec2 p = ground_point(d);
    const double ripple = std::sin(3.0 * p.x + 2.0 * fbm({0.3 * p.x, 0.3 * p.y, 5.5}, 2));
    const double tone = 0.9 + 0.06 * ripple + 0.08 * fbm({0.15 * p.x, 0.15 * p.y, 2.5}, 2);
    return glm::mix(kFarDune, kSand * tone, std::exp(-0.12 * glm::length(p)));
  }
  if (elev < 0.1) {
    const double crest = 1.0 - std::abs(fbm(horizon_point(d, 2.2, 4.2), 3));
    const double ridge = 0.02 + 0.06 * crest * crest;
    if (elev < ridge) return glm::mix(kFarDune, kSand, 0.25 * elev / ridge);  // lit crests
  }
  const glm::dvec3 sky = sky_gradient(kHaze, {0.62, 0.70, 0.80}, elev, 0.6);
  return sky + glm::dvec3(0.03 * fbm(d * 2.0, 3));
}

}  // namespace

CubeFaces cloudy_hills() { return render_cube_faces(kFaceSize, cloudy_hills_colour); }

CubeFaces foggy_desert() { return render_cube_faces(kFaceSize, foggy_desert_colour); }

}  // namespace sheen::builtin
