#pragma once
// Texture sampling as GL 4.5 compatibility spec 8.13 (cube maps) and 8.14
// (minification, magnification, mipmapping) define it, for the filters the
// course uses: min LINEAR_MIPMAP_LINEAR, mag LINEAR. Texels are byte / 255;
// a texture without alpha reads alpha 1, one without G, B reads 0 there
// (table 15.1, conversion to RGBA). Level sizes are each level's own.
#include <array>
#include <cmath>

#include <glm/glm.hpp>

#include "assets/texture_data.h"
#include "cpu/texture_model.h"
#include "image/image_buf.h"

namespace sheen::cpu {

enum class Wrap { repeat, clamp_to_edge };

// A texel byte k reads k * kByte (k / 255).
inline constexpr double kByte = 1.0 / 255.0;
// Beyond 2^52 texels a double has no fraction left: wrapping is meaningless,
// and a lookup that far out reads 0.
inline constexpr double kMaxTexelCoordinate = 4503599627370496.0;

// x in [0, 1] rounded to the nearest multiple of 1/256: an 8-bit filter
// weight (TextureModel::filter_unorm8).
double weight8(double x);

// Texel (i, j) of `level`, i = column, j = row (row 0 = t = 0), already wrapped.
glm::dvec4 fetch_texel(const Image8& level, int i, int j);

// 8.14.2, LINEAR on one level: u = s * w, i0 = wrap(floor(u - 1/2)),
// i1 = wrap(i0 + 1), alpha = frac(u - 1/2) (likewise t, j, beta), the four
// texels weighted (1-a)(1-b), a(1-b), (1-a)b, ab. REPEAT wraps mod size,
// CLAMP_TO_EDGE clamps to [0, size - 1]. TextureModel::filter_unorm8 rounds
// alpha and beta to the nearest multiple of 1/256 (8.14.2 leaves the filter's
// precision to the implementation; 8 bits of sub-texel precision is the
// common minimum); the sum itself is not rounded here (sample_mipmapped does).
glm::dvec4 sample_bilinear(const Image8& level, Wrap wrap, const glm::dvec2& st,
                           TextureModel model = TextureModel::exact);

// 8.14.1: lambda = log2(rho) with (ux, vx) = d(s,t)/dx * size0 and
// (uy, vy) = d(s,t)/dy * size0. exact and filter_unorm8 use equation 8.7,
// rho = max(sqrt(ux^2 + vx^2), sqrt(uy^2 + vy^2)). The spec lets f(x,y)
// replace rho if max{m_u, m_v} <= f <= m_u + m_v, m_u = max(|ux|, |uy|),
// m_v = max(|vx|, |vy|): lod_lower_bound takes f = max{m_u, m_v},
// lod_upper_bound f = m_u + m_v. rho = 0 gives -infinity (magnification).
double lod_lambda(const glm::dvec2& size0, const glm::dvec2& dst_dx, const glm::dvec2& dst_dy,
                  TextureModel model = TextureModel::exact);

// lod_lambda where it is > 0, else 0 (the same filtering: magnification),
// without the logarithm there. The logarithm was the costliest step of a
// lookup, and the backdrop's 256-texel faces are magnified at 640 x 480.
double filter_lambda(const glm::dvec2& size0, const glm::dvec2& dst_dx, const glm::dvec2& dst_dy,
                     TextureModel model = TextureModel::exact);

// 8.14 and 8.14.3: lambda <= 0 (c = 0 for mag LINEAR with a mipmapped min
// filter) magnifies: LINEAR on level 0. Otherwise LINEAR_MIPMAP_LINEAR:
// with q the last level, lambda >= q reads level q alone; else levels
// d1 = floor(lambda), d2 = d1 + 1, blended (1 - frac) * t1 + frac * t2.
// filter_unorm8 also puts frac on the 1/256 grid and rounds the result to
// k/255 per channel, as a filter unit that returns unorm8 does.
glm::dvec4 sample_mipmapped(const MipChain& mips, Wrap wrap, const glm::dvec2& st, double lambda,
                            TextureModel model = TextureModel::exact);

// A 2D texture lookup with explicit derivatives of (s, t).
glm::dvec4 sample_2d(const MipChain& mips, Wrap wrap, const glm::dvec2& st, const glm::dvec2& dst_dx,
                     const glm::dvec2& dst_dy, TextureModel model = TextureModel::exact);

// Table 8.19's (sc, tc, ma) of direction r for `face`, with ma signed so
// that it is positive for the directions that select that face; linear in r.
struct FaceAxes {
  double sc = 0.0, tc = 0.0, ma = 0.0;
};
// Inline: called four times per cube-map sample (the profiler showed the
// call overhead).
inline FaceAxes face_axes(int face, const glm::dvec3& r) {
  switch (face) {  // table 8.19
    case 0: return {-r.z, -r.y, r.x};
    case 1: return {r.z, -r.y, -r.x};
    case 2: return {r.x, r.z, r.y};
    case 3: return {r.x, -r.z, -r.y};
    case 4: return {r.x, -r.y, r.z};
    default: return {-r.x, -r.y, -r.z};
  }
}

// The derivative of the face coordinates s = (sc / ma + 1) / 2,
// t = (tc / ma + 1) / 2 at direction r (on `face`) along a change dr of the
// direction, by the quotient rule: ds = (dsc - sc dma / ma) / (2 ma).
// `a` = face_axes(face, r), `d` = face_axes(face, dr) (linear: the
// derivative of (sc, tc, ma)).
inline glm::dvec2 face_coord_derivative(const FaceAxes& a, const FaceAxes& d) {
  return {(d.sc - a.sc * d.ma / a.ma) / (2.0 * a.ma), (d.tc - a.tc * d.ma / a.ma) / (2.0 * a.ma)};
}
inline glm::dvec2 face_coord_derivative(int face, const glm::dvec3& r, const glm::dvec3& dr) {
  return face_coord_derivative(face_axes(face, r), face_axes(face, dr));
}

// select_cube_face's face: the same comparisons (ties to x, then y; the
// zero vector to +x). face_axes of that face then gives select_cube_face's
// sc, tc and ma = |major axis| (table 8.19), so s = (sc / ma + 1) / 2 is
// computed once for the lookup and its derivatives alike.
inline int major_axis_face(const glm::dvec3& r) {
  const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
  if (ax >= ay && ax >= az) return r.x >= 0 ? 0 : 1;
  if (ay >= az) return r.y >= 0 ? 2 : 3;
  return r.z >= 0 ? 4 : 5;
}

// 8.13: the face of `direction` (select_cube_face), then the 2D lookup of
// that face with CLAMP_TO_EDGE (not seamless: TEXTURE_CUBE_MAP_SEAMLESS is
// off). For the level of detail, 8.14.1's u, v are the face coordinates s, t
// of that face times its size; their derivatives are taken at the fragment's
// own direction from the coarse derivatives of the direction over the quad,
// d/dx = quad[1] - quad[0], d/dy = quad[2] - quad[0] (rasterizer.h's order),
// so each fragment has its own level of detail even where the quad spans two
// faces. (llvmpipe does the same; the finite differences of the four
// directions projected onto one face are the other common choice.) The
// model's bounds on rho apply to these face coordinates' derivatives.
glm::dvec4 sample_cube(const CubeMips& mips, const glm::dvec3& direction,
                       const std::array<glm::dvec3, 4>& quad, TextureModel model = TextureModel::exact);
// The same with the direction's screen-space derivatives given explicitly
// (the exact renderer's differentiated rays).
glm::dvec4 sample_cube(const CubeMips& mips, const glm::dvec3& direction, const glm::dvec3& ddx,
                       const glm::dvec3& ddy, TextureModel model = TextureModel::exact);

}  // namespace sheen::cpu
