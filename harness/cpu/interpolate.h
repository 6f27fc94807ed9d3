#pragma once
// Attribute interpolation over a triangle, GL 4.5 compatibility spec 14.6.1,
// for the four fragments of a quad at once (lane k = fragment k, lanes.h).
// Barycentric coordinates (a, b, c) of the fragment's centre come from the
// exact edge functions (a = e_0 / area2, ...); they are the plane values, so
// a helper fragment outside the triangle gets the extrapolated ones.
#include <array>
#include <bit>
#include <cstdint>

#include "cpu/lanes.h"
#include "cpu/rasterizer.h"

namespace sheen::cpu {

using QuadWeights = std::array<Lanes, 3>;

inline QuadWeights barycentric(const RasterTriangle& t, const Quad& q) {
  const double area = static_cast<double>(t.area2);
  return {q.edge[0] / area, q.edge[1] / area, q.edge[2] / area};
}

// Equation 14.10: depth is interpolated linearly in window space.
inline Lanes window_depth(const RasterTriangle& t, const QuadWeights& abc) {
  return abc[0] * t.v[0].z + abc[1] * t.v[1].z + abc[2] * t.v[2].z;
}

// Equation 14.9: perspective-correct weights, f = sum(w_i f_i) with
// w_i = (abc_i / w_ci) / sum_j(abc_j / w_cj).
inline QuadWeights perspective_weights(const RasterTriangle& t, const QuadWeights& abc) {
  const Lanes p0 = abc[0] * t.v[0].inv_w, p1 = abc[1] * t.v[1].inv_w, p2 = abc[2] * t.v[2].inv_w;
  const Lanes sum = p0 + p1 + p2;
  return {p0 / sum, p1 / sum, p2 / sum};
}

// out[i] = sum of weight_k * vertex(k, i), for the i < count whose bit is set
// in `read` (the varyings the fragment twin reads); the others are left as
// they are. vertex(k, i) is varying i of vertex k: a double for every lane
// (one triangle), or lanes (each quad its own triangle's vertex).
template <class Vertex>
void interpolate(const QuadWeights& weight, Vertex&& vertex, int count, unsigned read, Lanes* out) {
  for (unsigned m = read & ((1u << count) - 1); m != 0; m &= m - 1) {
    const int i = std::countr_zero(m);
    out[i] = weight[0] * vertex(0, i) + weight[1] * vertex(1, i) + weight[2] * vertex(2, i);
  }
}

}  // namespace sheen::cpu
