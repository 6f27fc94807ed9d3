#pragma once
// Attribute interpolation over a triangle, GL 4.5 compatibility spec 14.6.1.
// Barycentric coordinates (a, b, c) of the fragment's centre come from the
// exact edge functions (a = e_0 / area2, ...); they are the plane values, so
// a helper fragment outside the triangle gets the extrapolated ones.
#include <array>
#include <cstdint>

#include "cpu/rasterizer.h"

namespace sheen::cpu {

inline std::array<double, 3> barycentric(const RasterTriangle& t, const std::array<std::int64_t, 3>& e) {
  const double area = static_cast<double>(t.area2);
  return {static_cast<double>(e[0]) / area, static_cast<double>(e[1]) / area,
          static_cast<double>(e[2]) / area};
}

// Equation 14.10: depth is interpolated linearly in window space.
inline double window_depth(const RasterTriangle& t, const std::array<double, 3>& abc) {
  return abc[0] * t.v[0].z + abc[1] * t.v[1].z + abc[2] * t.v[2].z;
}

// Equation 14.9: perspective-correct weights, f = sum(w_i f_i) with
// w_i = (abc_i / w_ci) / sum_j(abc_j / w_cj).
inline std::array<double, 3> perspective_weights(const RasterTriangle& t, const std::array<double, 3>& abc) {
  const double p0 = abc[0] * t.v[0].inv_w, p1 = abc[1] * t.v[1].inv_w, p2 = abc[2] * t.v[2].inv_w;
  const double sum = p0 + p1 + p2;
  return {p0 / sum, p1 / sum, p2 / sum};
}

// out[i] = sum of weight_k * vertex_k[i], for i < count.
inline void interpolate(const std::array<double, 3>& weight, const double* v0, const double* v1,
                        const double* v2, int count, double* out) {
  for (int i = 0; i < count; ++i) out[i] = weight[0] * v0[i] + weight[1] * v1[i] + weight[2] * v2[i];
}

}  // namespace sheen::cpu
