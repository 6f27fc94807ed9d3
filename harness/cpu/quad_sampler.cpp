#include "cpu/quad_sampler.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sheen::cpu {
namespace {

// The level each lane reads (cube faces and mip levels may differ per lane).
using LaneLevels = std::array<const Image8*, kLanes>;

// Every lane on one level: a 2D call at one level of detail, a cube quad
// inside one face.
bool one_level(const LaneLevels& level) {
  bool one = true;
  for (int k = 1; k < kLanes; ++k) one = one && level[k] == level[0];
  return one;
}

Lanes lane_widths(const LaneLevels& level, bool one) {
  if (one) return broadcast(level[0]->width);
  Lanes r;
  for (int k = 0; k < kLanes; ++k) r[k] = double(level[k]->width);
  return r;
}
Lanes lane_heights(const LaneLevels& level, bool one) {
  if (one) return broadcast(level[0]->height);
  Lanes r;
  for (int k = 0; k < kLanes; ++k) r[k] = double(level[k]->height);
  return r;
}

// weight8 per lane.
Lanes weight8(const Lanes& x) { return floor(x * 256.0 + 0.5) / 256.0; }
using cpu::weight8;  // and the scalar one (texture_sampler.h)

// Texel index of integral x for REPEAT: x - size floor(x / size), which is x
// itself for 0 <= x < size (texture_sampler.cpp's repeat_index), and 0 where
// that rounds to size.
Lanes repeat_index(const Lanes& x, const Lanes& size) {
  const Lanes m = x - size * floor(x / size);
  return select(m >= size, broadcast(0.0), m);
}

// CLAMP_TO_EDGE of integral x: clamped to [0, size - 1] (exact in double).
Lanes clamp_index(const Lanes& x, const Lanes& size) {
  const Lanes last = size - 1.0;
  return select(x < 0.0, broadcast(0.0), select(x > last, last, x));
}

// Each lane's bilinear footprint: texel rows/columns and the four weights.
struct Footprint {
  Lanes i0, i1, j0, j1;
  std::array<Lanes, 4> weight;  // 00, 10, 01, 11
  LaneMask valid;               // |u|, |v| < 2^52 (the others read 0)
};

template <Wrap W, bool Weights8>
Footprint footprint(const Lanes& width, const Lanes& height, const Lanes& s, const Lanes& t) {
  Lanes u = s * width - 0.5, v = t * height - 0.5;
  Footprint f;
  f.valid = (abs(u) < kMaxTexelCoordinate) & (abs(v) < kMaxTexelCoordinate);
  u = select(f.valid, u, broadcast(0.0));  // keeps the invalid lanes' indices in range
  v = select(f.valid, v, broadcast(0.0));
  const Lanes fu = floor(u), fv = floor(v);
  const Lanes alpha = Weights8 ? weight8(u - fu) : u - fu, beta = Weights8 ? weight8(v - fv) : v - fv;
  if constexpr (W == Wrap::repeat) {  // wrap(x + 1) = (wrap(x) + 1) mod size
    f.i0 = repeat_index(fu, width);
    f.j0 = repeat_index(fv, height);
    f.i1 = select(f.i0 + 1.0 == width, broadcast(0.0), f.i0 + 1.0);
    f.j1 = select(f.j0 + 1.0 == height, broadcast(0.0), f.j0 + 1.0);
  } else {
    f.i0 = clamp_index(fu, width);
    f.j0 = clamp_index(fv, height);
    f.i1 = clamp_index(fu + 1.0, width);
    f.j1 = clamp_index(fv + 1.0, height);
  }
  f.weight = {(1.0 - alpha) * (1.0 - beta), alpha * (1.0 - beta), (1.0 - alpha) * beta, alpha * beta};
  return f;
}

// The four bytes from texel (i, j) of each lane's level (0 for a lane not
// sampled): its channels in the low bytes, little-endian. At a level's end
// only the bytes it has are read.
LaneInts texel_words(const LaneLevels& level, const Lanes& i, const Lanes& j, unsigned lanes) {
  static_assert(std::endian::native == std::endian::little);
  const LaneInts ii = __builtin_convertvector(i, LaneInts), jj = __builtin_convertvector(j, LaneInts);
  LaneInts words{};
  for (int k = 0; k < kLanes; ++k) {
    if ((lanes & (1u << k)) == 0) continue;
    const Image8& l = *level[k];
    const std::size_t offset = l.index(ii[k], jj[k]);
    std::uint32_t w = 0;
    if (offset + 4 <= l.pixels.size()) {
      std::memcpy(&w, &l.pixels[offset], 4);  // one load
    } else {
      for (std::size_t b = offset; b < l.pixels.size(); ++b) w |= std::uint32_t{l.pixels[b]} << (8 * (b - offset));
    }
    words[k] = static_cast<std::int32_t>(w);
  }
  return words;
}

// The four corners' words (00, 10, 01, 11), each lane from its own level,
// as texel_words reads them: the offsets computed in lanes, then 16 plain
// 32-bit loads (on this project's AMD machine they measured 3 to 5% faster
// per frame than four AVX2 gathers). A texel in a level's last 3 bytes (an
// RGB level's last texel) is loaded from up to 3 bytes earlier and shifted
// down, so the bytes past the level's end read 0. Every lane is loaded,
// sampled or not (their indices are in range of their levels as well):
// filter_chosen gives the lanes not sampled 0 in the end. False for a level
// under 4 bytes or of 2^30 bytes or more: texel_words reads those.
bool lane_words(const LaneLevels& level, bool one, const Footprint& f, std::array<LaneInts, 4>& words) {
  using LaneUInts = std::uint32_t __attribute__((vector_size(kLanes * sizeof(std::uint32_t))));
  const std::int32_t channels = level[0]->channels;  // the same in every lane (one texture)
  LaneInts row{}, last{};
  for (int k = 0; k < (one ? 1 : kLanes); ++k) {
    const std::size_t size = level[k]->pixels.size();
    if (size < 4 || size >= (std::size_t{1} << 30)) return false;
    row[k] = level[k]->width * channels;
    last[k] = static_cast<std::int32_t>(size) - 4;  // the last offset a 32-bit load can start at
  }
  if (one) {
    row = LaneInts{} + row[0];
    last = LaneInts{} + last[0];
  }
  const LaneInts row0 = __builtin_convertvector(f.j0, LaneInts) * row, row1 = __builtin_convertvector(f.j1, LaneInts) * row;
  const LaneInts col0 = __builtin_convertvector(f.i0, LaneInts) * channels;
  const LaneInts col1 = __builtin_convertvector(f.i1, LaneInts) * channels;
  const std::array<LaneInts, 4> offset = {row0 + col0, row0 + col1, row1 + col0, row1 + col1};
  const LaneInts end = (offset[0] > last) | (offset[1] > last) | (offset[2] > last) | (offset[3] > last);
  bool at_end = false;  // in any lane
  for (int k = 0; k < kLanes; ++k) at_end = at_end || end[k] != 0;
  std::array<const std::uint8_t*, kLanes> base;
  for (int k = 0; k < kLanes; ++k) base[k] = level[one ? 0 : k]->pixels.data();
  for (int n = 0; n < 4; ++n) {
    const LaneInts past = at_end ? (offset[n] > last ? offset[n] - last : LaneInts{}) : LaneInts{};  // bytes
    const LaneInts start = offset[n] - past;
    std::array<std::uint32_t, kLanes> w;
    for (int k = 0; k < kLanes; ++k) std::memcpy(&w[k], base[k] + start[k], 4);
    LaneUInts loaded;
    std::memcpy(&loaded, w.data(), sizeof(loaded));
    words[n] = (LaneInts)(at_end ? loaded >> (LaneUInts)(8 * past) : loaded);
  }
  return true;
}

// Byte c of each lane's word, exactly converted (as k -> double).
Lanes channel(const LaneInts& words, int c) { return to_lanes((words >> (8 * c)) & 0xFF); }

// The lanes' weighted sums, channel by channel, as texture_sampler.cpp's
// blend; table 15.1: missing G, B read 0, A reads 1; invalid lanes read 0.
template <int Channels>
QuadColor blend(const LaneLevels& level, bool one, const Footprint& f, unsigned lanes) {
  std::array<LaneInts, 4> words;
  if (!lane_words(level, one, f, words)) {
    words = {texel_words(level, f.i0, f.j0, lanes), texel_words(level, f.i1, f.j0, lanes),
             texel_words(level, f.i0, f.j1, lanes), texel_words(level, f.i1, f.j1, lanes)};
  }
  const auto& [t00, t10, t01, t11] = words;
  QuadColor r = {broadcast(0.0), broadcast(0.0), broadcast(0.0), broadcast(1.0)};
  for (int c = 0; c < Channels; ++c) {
    r[c] = (f.weight[0] * channel(t00, c) + f.weight[1] * channel(t10, c) + f.weight[2] * channel(t01, c) +
            f.weight[3] * channel(t11, c)) *
           kByte;
  }
  for (Lanes& v : r) v = select(f.valid, v, broadcast(0.0));
  return r;
}

template <Wrap W, bool Weights8>
QuadColor bilinear(const LaneLevels& level, const QuadCoord2& st, unsigned lanes, int channels) {
  const bool one = one_level(level);
  const Footprint f = footprint<W, Weights8>(lane_widths(level, one), lane_heights(level, one), st[0], st[1]);
  // The level's channel count is the same in every lane (one texture's
  // levels or faces); channels the caller does not read are not filtered.
  switch (std::min(level[0]->channels, channels)) {
    case 0: return {broadcast(0.0), broadcast(0.0), broadcast(0.0), broadcast(1.0)};
    case 1: return blend<1>(level, one, f, lanes);
    case 2: return blend<2>(level, one, f, lanes);
    case 3: return blend<3>(level, one, f, lanes);
    default: return blend<4>(level, one, f, lanes);
  }
}

// texture_sampler.cpp's sample_bilinear, per lane.
QuadColor sample_bilinear_quad(const LaneLevels& level, Wrap wrap, const QuadCoord2& st, unsigned lanes,
                               TextureModel model, int channels) {
  const bool weights8 = model == TextureModel::filter_unorm8;
  if (wrap == Wrap::repeat) {
    return weights8 ? bilinear<Wrap::repeat, true>(level, st, lanes, channels)
                    : bilinear<Wrap::repeat, false>(level, st, lanes, channels);
  }
  return weights8 ? bilinear<Wrap::clamp_to_edge, true>(level, st, lanes, channels)
                  : bilinear<Wrap::clamp_to_edge, false>(level, st, lanes, channels);
}

// Each lane's choice among a chain's levels for its lambda (filter_levels):
// magnify or past the last level: one level (`fine`); else levels d1 and
// d1 + 1 blended by `frac`.
struct LevelChoice {
  LaneLevels fine{}, coarse{};
  Lanes frac{};
  LaneMask blended{};
};

void choose_level(const MipChain& mips, double lambda, int k, TextureModel model, LevelChoice& c) {
  const int q = static_cast<int>(mips.levels.size()) - 1;
  c.fine[k] = c.coarse[k] = &mips.levels[0];
  if (!(lambda > 0.0)) return;  // also NaN
  if (lambda >= q) {
    c.fine[k] = c.coarse[k] = &mips.levels[static_cast<std::size_t>(q)];
    return;
  }
  const double d1 = std::floor(lambda);
  const double f = lambda - d1;
  c.frac[k] = model == TextureModel::filter_unorm8 ? weight8(f) : f;
  c.blended[k] = -1;
  c.fine[k] = &mips.levels[static_cast<std::size_t>(d1)];
  c.coarse[k] = &mips.levels[static_cast<std::size_t>(d1) + 1];
}

// filter_levels then sample_mipmapped's rounding, per lane.
QuadColor filter_chosen(const LevelChoice& c, Wrap wrap, const QuadCoord2& st, unsigned lanes, TextureModel model,
                        int channels) {
  QuadColor r = sample_bilinear_quad(c.fine, wrap, st, lanes, model, channels);
  if (any(c.blended)) {
    const QuadColor t2 = sample_bilinear_quad(c.coarse, wrap, st, lanes, model, channels);
    for (int i = 0; i < 4; ++i) r[i] = select(c.blended, (1.0 - c.frac) * r[i] + c.frac * t2[i], r[i]);
  }
  if (model == TextureModel::filter_unorm8) {  // round_unorm8: std::clamp(v, 0, 1), then k / 255
    for (Lanes& v : r) {
      const Lanes clamped = select(v < 0.0, broadcast(0.0), select(1.0 < v, broadcast(1.0), v));
      v = floor(clamped * 255.0 + 0.5) * kByte;
    }
  }
  const LaneMask asked = lane_mask(lanes);  // the others read 0
  for (Lanes& v : r) v = select(asked, v, broadcast(0.0));
  return r;
}

// Table 8.19's (sc, tc, ma) of (x, y, z) on each lane's face (masks m[f]).
struct LaneFaceAxes {
  Lanes sc, tc, ma;
};

struct LaneFaces {
  std::array<LaneMask, 6> is;  // is[f]: the lanes on face f
  std::array<int, kLanes> face;
  int single = -1;  // the face of every lane (most quads), or -1
};

// major_axis_face per lane: the same comparisons, so ties and the zero
// vector go where the scalar sends them.
LaneFaces select_faces(const QuadCoord3& r) {
  const Lanes ax = abs(r[0]), ay = abs(r[1]), az = abs(r[2]);
  const LaneMask x_major = (ax >= ay) & (ax >= az);
  const LaneMask y_major = ~x_major & (ay >= az);
  const LaneMask z_major = ~x_major & ~y_major;
  LaneFaces f;
  f.is = {x_major & (r[0] >= 0.0), x_major & ~(r[0] >= 0.0), y_major & (r[1] >= 0.0),
          y_major & ~(r[1] >= 0.0), z_major & (r[2] >= 0.0), z_major & ~(r[2] >= 0.0)};
  // face = 2 * axis + (negative), from the masks (-1 where set).
  const LaneMask face = -(f.is[1] | f.is[3] | f.is[5]) - 2 * y_major - 4 * z_major;
  const LaneInts faces = __builtin_convertvector(face, LaneInts);
  std::memcpy(f.face.data(), &faces, sizeof faces);
  for (int i = 0; i < 6; ++i) {
    if (lane_bits(f.is[static_cast<std::size_t>(i)]) == kAllLanes) f.single = i;
  }
  return f;
}

LaneFaceAxes face_axes(const LaneFaces& f, const Lanes& x, const Lanes& y, const Lanes& z) {
  // +x: (-z, -y, x)  -x: (z, -y, -x)  +y: (x, z, y)  -y: (x, -z, -y)  +z: (x, -y, z)  -z: (-x, -y, -z)
  switch (f.single) {  // one face: its axes without the selects (the same values)
    case 0: return {-z, -y, x};
    case 1: return {z, -y, -x};
    case 2: return {x, z, y};
    case 3: return {x, -z, -y};
    case 4: return {x, -y, z};
    case 5: return {-x, -y, -z};
    default: break;
  }
  const Lanes sc = select(f.is[0], -z, select(f.is[1], z, select(f.is[5], -x, x)));
  const Lanes tc = select(f.is[2], z, select(f.is[3], -z, -y));
  const Lanes ma = select(f.is[0], x, select(f.is[1], -x, select(f.is[2], y, select(f.is[3], -y, select(f.is[4], z, -z)))));
  return {sc, tc, ma};
}

LaneFaceAxes face_axes(const LaneFaces& f, const glm::dvec3& d) {
  return face_axes(f, broadcast(d.x), broadcast(d.y), broadcast(d.z));
}

// face_coord_derivative, per lane: ds = (dsc - sc dma / ma) / (2 ma).
QuadCoord2 face_coord_derivative(const LaneFaceAxes& a, const LaneFaceAxes& d) {
  return {(d.sc - a.sc * d.ma / a.ma) / (2.0 * a.ma), (d.tc - a.tc * d.ma / a.ma) / (2.0 * a.ma)};
}

// Level 0 of each lane's face.
LaneLevels face_levels0(const CubeMips& mips, const LaneFaces& faces) {
  LaneLevels level0;
  if (faces.single >= 0) {
    level0.fill(&mips[static_cast<std::size_t>(faces.single)].levels[0]);
    return level0;
  }
  for (int k = 0; k < kLanes; ++k) level0[k] = &mips[static_cast<std::size_t>(faces.face[k])].levels[0];
  return level0;
}

// True only if every lane's lambda is 0. With r = sc / ma (|r| <= 1),
// |ds| = |dsc - r dma| / (2 |ma|) <= (|dsc| + |dma|) / (2 |ma|), likewise
// |dt|: so S = w (|dsc| + |dma|) and T = h (|dtc| + |dma|) bound 2 |ma| |ds| w
// and 2 |ma| |dt| h, and lod_argument's value is at most max(S^2 + T^2) /
// (4 ma^2) over x and y (rho^2: exact, filter_unorm8), or (max S + max T) /
// (2 |ma|) (the bound models, whose value is at most m_u + m_v). The factor
// 0.999 covers the rounding of the sampler's arithmetic and of the bound
// (relative errors below 1e-14); ma^2 far from underflow keeps that true.
// NaN and infinity fail the test.
bool magnified_by_bound(const LaneFaceAxes& a, const LaneFaceAxes& dx, const LaneFaceAxes& dy, const Lanes& width,
                        const Lanes& height, TextureModel model) {
  const Lanes sx = width * (abs(dx.sc) + abs(dx.ma)), tx = height * (abs(dx.tc) + abs(dx.ma));
  const Lanes sy = width * (abs(dy.sc) + abs(dy.ma)), ty = height * (abs(dy.tc) + abs(dy.ma));
  auto max = [](const Lanes& p, const Lanes& q) { return select(p < q, q, p); };
  Lanes bound;  // of 4 ma^2 value (of its square for the bound models)
  if (model == TextureModel::lod_lower_bound || model == TextureModel::lod_upper_bound) {
    const Lanes sum = max(sx, sy) + max(tx, ty);
    bound = sum * sum;
  } else {
    bound = max(sx * sx + tx * tx, sy * sy + ty * ty);
  }
  const Lanes ma2 = a.ma * a.ma;
  return lane_bits((bound < 0.999 * (4.0 * ma2)) & (ma2 > 0x1p-900)) == kAllLanes;
}

// texture_sampler.cpp's filter_lambda per lane (lod_argument, then the
// logarithm only where the argument exceeds 1), in the lanes sampled (the
// others read 0).
Lanes filter_lambda(const Lanes& width, const Lanes& height, const QuadCoord2& dst_dx, const QuadCoord2& dst_dy,
                    unsigned lanes, TextureModel model) {
  const Lanes dxx = dst_dx[0] * width, dxy = dst_dx[1] * height;
  const Lanes dyx = dst_dy[0] * width, dyy = dst_dy[1] * height;
  auto max = [](const Lanes& a, const Lanes& b) { return select(a < b, b, a); };  // std::max
  Lanes value, scale;
  if (model == TextureModel::lod_lower_bound || model == TextureModel::lod_upper_bound) {
    const Lanes mu = max(abs(dxx), abs(dyx)), mv = max(abs(dxy), abs(dyy));
    value = model == TextureModel::lod_lower_bound ? max(mu, mv) : mu + mv;
    scale = broadcast(1.0);
  } else {
    value = max(dxx * dxx + dxy * dxy, dyx * dyx + dyy * dyy);
    scale = broadcast(0.5);
  }
  Lanes lambda = broadcast(0.0);
  const unsigned minified = lane_bits(value > 1.0) & lanes;  // none, mostly: the backdrop is magnified
  for (int k = 0; k < kLanes; ++k) {
    if (minified & (1u << k)) lambda[k] = scale[k] * std::log2(value[k]);
  }
  return lambda;
}

}  // namespace

[[gnu::flatten]] QuadColor sample_mipmapped_quad(const MipChain& mips, Wrap wrap, const QuadCoord2& st,
                                                  const std::array<double, kQuads>& lambda, unsigned lanes,
                                                  TextureModel model, int channels) {
  LevelChoice c;
  for (int q = 0; q < kQuads; ++q) {  // one lambda per quad: its lanes alike
    const int first = q * kQuadLanes;
    choose_level(mips, lambda[static_cast<std::size_t>(q)], first, model, c);
    for (int k = first + 1; k < first + kQuadLanes; ++k) {
      c.fine[k] = c.fine[first];
      c.coarse[k] = c.coarse[first];
      c.frac[k] = c.frac[first];
      c.blended[k] = c.blended[first];
    }
  }
  return filter_chosen(c, wrap, st, lanes, model, channels);
}

bool cube_quad_magnified_by_bound(const CubeMips& mips, const QuadCoord3& r, const glm::dvec3& ddx,
                                  const glm::dvec3& ddy, TextureModel model) {
  const LaneFaces faces = select_faces(r);
  const LaneLevels level0 = face_levels0(mips, faces);
  const bool one = faces.single >= 0;
  return magnified_by_bound(face_axes(faces, r[0], r[1], r[2]), face_axes(faces, ddx), face_axes(faces, ddy),
                            lane_widths(level0, one), lane_heights(level0, one), model);
}

[[gnu::flatten]] QuadColor sample_cube_quad(const CubeMips& mips, const QuadCoord3& r, const QuadCoord3& ddx,
                                             const QuadCoord3& ddy, unsigned lanes, TextureModel model, int channels) {
  const LaneFaces faces = select_faces(r);
  const LaneFaceAxes a = face_axes(faces, r[0], r[1], r[2]);
  const LaneMask on_axis = a.ma == 0.0;  // the zero vector: the face's centre
  const QuadCoord2 st = {select(on_axis, broadcast(0.5), 0.5 * (a.sc / a.ma + 1.0)),
                         select(on_axis, broadcast(0.5), 0.5 * (a.tc / a.ma + 1.0))};
  const LaneFaceAxes ax = face_axes(faces, ddx[0], ddx[1], ddx[2]), ay = face_axes(faces, ddy[0], ddy[1], ddy[2]);
  const LaneLevels level0 = face_levels0(mips, faces);
  const bool one = faces.single >= 0;  // (lanes on two faces read two levels)
  const Lanes width = lane_widths(level0, one), height = lane_heights(level0, one);
  LevelChoice c;
  c.fine = c.coarse = level0;  // magnified everywhere (the backdrop, mostly): level 0 of each face
  // The bound spares the derivatives' eight divisions where it shows that.
  if (!magnified_by_bound(a, ax, ay, width, height, model)) {
    const Lanes lambda =
        filter_lambda(width, height, face_coord_derivative(a, ax), face_coord_derivative(a, ay), lanes, model);
    if (any(lambda > 0.0)) {  // the lanes not sampled read the first sampled lane's levels (often one level for all)
      const int first = lanes != 0 ? std::countr_zero(lanes) : 0;
      for (int k = 0; k < kLanes; ++k) {
        const int from = (lanes >> k) & 1u ? k : first;
        choose_level(mips[static_cast<std::size_t>(faces.face[from])], lambda[from], k, model, c);
      }
    }
  }
  return filter_chosen(c, Wrap::clamp_to_edge, st, lanes, model, channels);
}

}  // namespace sheen::cpu
