#include "cpu/texture_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>


namespace sheen::cpu {
namespace {

// floor(x) without a libm call (the baseline x86-64 target has no SSE4.1
// round instruction); exact for |x| < 2^52, which sample_bilinear ensures.
double floor_of(double x) {
  const double t = static_cast<double>(static_cast<std::int64_t>(x));
  return t > x ? t - 1.0 : t;
}

// floor(x) mod size for REPEAT; x is an integral double. For 0 <= x < size
// (most lookups) x / size < 1, so the general x - size * floor(x / size) is
// x - 0 = x exactly: the division is skipped, not the rounding changed.
int repeat_index(double x, int size) {
  if (x >= 0.0 && x < size) return static_cast<int>(x);
  const double m = x - size * floor_of(x / size);  // mod, in [0, size]
  const int i = static_cast<int>(m);
  return i >= size ? 0 : i;
}

// CLAMP_TO_EDGE of texel n (the integral floor, exactly converted).
int clamp_index(std::int64_t n, int size) { return static_cast<int>(std::clamp<std::int64_t>(n, 0, size - 1)); }

glm::dvec2 level_size(const Image8& level) {
  return {static_cast<double>(level.width), static_cast<double>(level.height)};
}

// Each channel rounded to the nearest k/255, as a unorm8 filter result.
glm::dvec4 round_unorm8(const glm::dvec4& v) {
  glm::dvec4 r;
  for (int c = 0; c < 4; ++c) r[c] = floor_of(std::clamp(v[c], 0.0, 1.0) * 255.0 + 0.5) * kByte;
  return r;
}

// 8.14.1's bounds on f(x,y): max{m_u, m_v} or m_u + m_v.
double rho_bound(const glm::dvec2& dx, const glm::dvec2& dy, TextureModel model) {
  const double mu = std::max(std::abs(dx.x), std::abs(dy.x));
  const double mv = std::max(std::abs(dx.y), std::abs(dy.y));
  return model == TextureModel::lod_lower_bound ? std::max(mu, mv) : mu + mv;
}

// The four texels of a bilinear footprint (00, 10, 01, 11) and their weights.
using Texels = std::array<const std::uint8_t*, 4>;
using Weights = std::array<double, 4>;

// Byte k as a double: the value the int -> double conversion of k gives, so
// the sums are unchanged; one load replaces a conversion per texel channel.
struct ByteValues {
  std::array<double, 256> value{};
  ByteValues() {
    for (int k = 0; k < 256; ++k) value[k] = static_cast<double>(k);
  }
};
const ByteValues kByteValues;

// Their weighted sum, channel by channel; table 15.1: missing G, B read 0,
// A reads 1.
template <int Channels>
glm::dvec4 blend(const Texels& t, const Weights& w) {
  const double* b = kByteValues.value.data();
  glm::dvec4 result(0.0, 0.0, 0.0, 1.0);
  for (int c = 0; c < Channels; ++c) {
    result[c] = (w[0] * b[t[0][c]] + w[1] * b[t[1][c]] + w[2] * b[t[2][c]] + w[3] * b[t[3][c]]) * kByte;
  }
  return result;
}

glm::dvec4 blend_channels(int channels, const Texels& t, const Weights& w) {
  switch (channels) {  // the profiler's hottest loop: a constant trip count unrolls it
    case 0: return glm::dvec4(0.0, 0.0, 0.0, 1.0);
    case 1: return blend<1>(t, w);
    case 2: return blend<2>(t, w);
    case 3: return blend<3>(t, w);
    default: return blend<4>(t, w);
  }
}

// sample_bilinear for one wrap mode and weight precision, so the hot path
// has no mode tests left in it.
template <Wrap W, bool Weights8>
glm::dvec4 bilinear(const Image8& level, const glm::dvec2& st) {
  const double u = st.s * level.width - 0.5, v = st.t * level.height - 0.5;
  if (!(std::abs(u) < kMaxTexelCoordinate && std::abs(v) < kMaxTexelCoordinate)) return glm::dvec4(0.0);
  const double fu = floor_of(u), fv = floor_of(v);
  const double alpha = Weights8 ? weight8(u - fu) : u - fu, beta = Weights8 ? weight8(v - fv) : v - fv;
  int i0, i1, j0, j1;
  if constexpr (W == Wrap::repeat) {  // wrap(x + 1) = (wrap(x) + 1) mod size
    i0 = repeat_index(fu, level.width);
    j0 = repeat_index(fv, level.height);
    i1 = i0 + 1 == level.width ? 0 : i0 + 1;
    j1 = j0 + 1 == level.height ? 0 : j0 + 1;
  } else {
    // |fu|, |fv| < 2^52: integers that int64 holds exactly, and fu + 1 too.
    const auto nu = static_cast<std::int64_t>(fu), nv = static_cast<std::int64_t>(fv);
    i0 = clamp_index(nu, level.width);
    j0 = clamp_index(nv, level.height);
    i1 = clamp_index(nu + 1, level.width);
    j1 = clamp_index(nv + 1, level.height);
  }
  const Texels t = {&level.pixels[level.index(i0, j0)], &level.pixels[level.index(i1, j0)],
                    &level.pixels[level.index(i0, j1)], &level.pixels[level.index(i1, j1)]};
  const Weights w = {(1.0 - alpha) * (1.0 - beta), alpha * (1.0 - beta), (1.0 - alpha) * beta, alpha * beta};
  return blend_channels(level.channels, t, w);
}

// lambda = scale * log2(value): 8.7 as log2(rho^2) / 2 (one logarithm, no
// square root); the bounds as log2(f).
struct LodArgument {
  double value = 0.0, scale = 1.0;
};

LodArgument lod_argument(const glm::dvec2& size0, const glm::dvec2& dst_dx, const glm::dvec2& dst_dy,
                         TextureModel model) {
  const glm::dvec2 dx = dst_dx * size0, dy = dst_dy * size0;
  if (model == TextureModel::lod_lower_bound || model == TextureModel::lod_upper_bound)
    return {rho_bound(dx, dy, model), 1.0};
  return {std::max(dx.x * dx.x + dx.y * dx.y, dy.x * dy.x + dy.y * dy.y), 0.5};
}

glm::dvec4 filter_levels(const MipChain& mips, Wrap wrap, const glm::dvec2& st, double lambda,
                         TextureModel model) {
  if (!(lambda > 0.0)) return sample_bilinear(mips.levels[0], wrap, st, model);  // also NaN
  const int q = static_cast<int>(mips.levels.size()) - 1;
  if (lambda >= q) return sample_bilinear(mips.levels[q], wrap, st, model);
  const double d1 = floor_of(lambda);
  const double f = model == TextureModel::filter_unorm8 ? weight8(lambda - d1) : lambda - d1;
  const auto level = static_cast<std::size_t>(d1);
  const glm::dvec4 t1 = sample_bilinear(mips.levels[level], wrap, st, model);
  const glm::dvec4 t2 = sample_bilinear(mips.levels[level + 1], wrap, st, model);
  return (1.0 - f) * t1 + f * t2;
}

}  // namespace

double weight8(double x) { return floor_of(x * 256.0 + 0.5) / 256.0; }

glm::dvec4 fetch_texel(const Image8& level, int i, int j) {
  const std::uint8_t* p = &level.pixels[level.index(i, j)];
  switch (level.channels) {
    case 1: return {p[0] * kByte, 0.0, 0.0, 1.0};
    case 2: return {p[0] * kByte, p[1] * kByte, 0.0, 1.0};
    case 3: return {p[0] * kByte, p[1] * kByte, p[2] * kByte, 1.0};
    default: return {p[0] * kByte, p[1] * kByte, p[2] * kByte, p[3] * kByte};
  }
}

glm::dvec4 sample_bilinear(const Image8& level, Wrap wrap, const glm::dvec2& st, TextureModel model) {
  const bool weights8 = model == TextureModel::filter_unorm8;
  if (wrap == Wrap::repeat) {
    return weights8 ? bilinear<Wrap::repeat, true>(level, st) : bilinear<Wrap::repeat, false>(level, st);
  }
  return weights8 ? bilinear<Wrap::clamp_to_edge, true>(level, st)
                  : bilinear<Wrap::clamp_to_edge, false>(level, st);
}

double lod_lambda(const glm::dvec2& size0, const glm::dvec2& dst_dx, const glm::dvec2& dst_dy,
                  TextureModel model) {
  const LodArgument a = lod_argument(size0, dst_dx, dst_dy, model);
  return a.scale * std::log2(a.value);
}

double filter_lambda(const glm::dvec2& size0, const glm::dvec2& dst_dx, const glm::dvec2& dst_dy,
                     TextureModel model) {
  const LodArgument a = lod_argument(size0, dst_dx, dst_dy, model);
  // log2 is exact at 1 and positive above it: lambda > 0 exactly when the
  // argument is > 1 (NaN fails both tests, as NaN lambda magnifies too).
  return a.value > 1.0 ? a.scale * std::log2(a.value) : 0.0;
}

glm::dvec4 sample_mipmapped(const MipChain& mips, Wrap wrap, const glm::dvec2& st, double lambda,
                            TextureModel model) {
  const glm::dvec4 filtered = filter_levels(mips, wrap, st, lambda, model);
  return model == TextureModel::filter_unorm8 ? round_unorm8(filtered) : filtered;
}

glm::dvec4 sample_2d(const MipChain& mips, Wrap wrap, const glm::dvec2& st, const glm::dvec2& dst_dx,
                     const glm::dvec2& dst_dy, TextureModel model) {
  const double lambda = filter_lambda(level_size(mips.levels[0]), dst_dx, dst_dy, model);
  return sample_mipmapped(mips, wrap, st, lambda, model);
}

glm::dvec4 sample_cube(const CubeMips& mips, const glm::dvec3& direction,
                       const std::array<glm::dvec3, 4>& quad, TextureModel model) {
  return sample_cube(mips, direction, quad[1] - quad[0], quad[2] - quad[0], model);
}

glm::dvec4 sample_cube(const CubeMips& mips, const glm::dvec3& direction, const glm::dvec3& ddx,
                       const glm::dvec3& ddy, TextureModel model) {
  // select_cube_face (assets/cube_map_faces.h) inlined: the face axes serve
  // the coordinates and both derivatives (the profiler showed the repeats).
  const int face = major_axis_face(direction);
  const FaceAxes a = face_axes(face, direction);
  const glm::dvec2 st = a.ma == 0.0 ? glm::dvec2(0.5) : glm::dvec2(0.5 * (a.sc / a.ma + 1.0), 0.5 * (a.tc / a.ma + 1.0));
  const glm::dvec2 dx = face_coord_derivative(a, face_axes(face, ddx));
  const glm::dvec2 dy = face_coord_derivative(a, face_axes(face, ddy));
  return sample_2d(mips[face], Wrap::clamp_to_edge, st, dx, dy, model);
}

}  // namespace sheen::cpu
