// The CPU reference's fast paths (docs/reference.md, "Performance") against
// the general formulas they replace, bit for bit: the goldens depend on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "assets/cube_map_faces.h"
#include "cpu/lanes.h"
#include "cpu/quad_sampler.h"
#include "cpu/rasterizer.h"
#include "cpu/texture_model.h"
#include "cpu/texture_sampler.h"

namespace sheen::cpu {
namespace {

// --- sample_bilinear against 8.14.2 written out with the general wrap.

double general_floor(double x) { return std::floor(x); }

int general_wrap(double x, int size, Wrap wrap) {
  if (wrap == Wrap::repeat) {
    const int i = static_cast<int>(x - size * general_floor(x / size));
    return i >= size ? 0 : i;
  }
  return x < 0.0 ? 0 : x > size - 1 ? size - 1 : static_cast<int>(x);
}

double general_weight(double x, bool weights8) {
  return weights8 ? general_floor(x * 256.0 + 0.5) / 256.0 : x;
}

glm::dvec4 general_bilinear(const Image8& level, Wrap wrap, const glm::dvec2& st, bool weights8) {
  const double u = st.s * level.width - 0.5, v = st.t * level.height - 0.5;
  const double fu = general_floor(u), fv = general_floor(v);
  const double a = general_weight(u - fu, weights8), b = general_weight(v - fv, weights8);
  const int i0 = general_wrap(fu, level.width, wrap), i1 = general_wrap(fu + 1.0, level.width, wrap);
  const int j0 = general_wrap(fv, level.height, wrap), j1 = general_wrap(fv + 1.0, level.height, wrap);
  const double w[4] = {(1.0 - a) * (1.0 - b), a * (1.0 - b), (1.0 - a) * b, a * b};
  glm::dvec4 r(0.0, 0.0, 0.0, 1.0);
  for (int c = 0; c < level.channels; ++c) {
    r[c] = (w[0] * level.at(i0, j0, c) + w[1] * level.at(i1, j0, c) + w[2] * level.at(i0, j1, c) +
            w[3] * level.at(i1, j1, c)) *
           (1.0 / 255.0);
  }
  return r;
}

Image8 noise_image(int width, int height, int channels, std::mt19937& rng) {
  Image8 image(width, height, channels);
  for (std::uint8_t& p : image.pixels) p = static_cast<std::uint8_t>(rng() & 0xFF);
  return image;
}

TEST(CpuFastPaths, BilinearEqualsTheGeneralFormulaBitForBit) {
  std::mt19937 rng(354);
  std::uniform_real_distribution<double> coord(-7.0, 7.0);
  int compared = 0;
  for (int channels = 1; channels <= 4; ++channels) {
    const Image8 image = noise_image(13, 6, channels, rng);  // odd sizes: no power-of-two luck
    for (int n = 0; n < 400; ++n) {
      // Plain coordinates, texel centres and edges, far tiles (REPEAT's division path).
      glm::dvec2 st{coord(rng), coord(rng)};
      if (n % 4 == 1) st = {(std::floor(st.s * 13) + 0.5) / 13, (std::floor(st.t * 6) + 0.5) / 6};
      if (n % 4 == 2) st = {std::floor(st.s * 13) / 13, std::floor(st.t * 6) / 6};
      if (n % 4 == 3) st *= 1000.0;
      for (Wrap wrap : {Wrap::repeat, Wrap::clamp_to_edge}) {
        for (bool weights8 : {false, true}) {
          const TextureModel model = weights8 ? TextureModel::filter_unorm8 : TextureModel::exact;
          ASSERT_EQ(sample_bilinear(image, wrap, st, model), general_bilinear(image, wrap, st, weights8))
              << "channels " << channels << " st " << st.s << ", " << st.t;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 4 * 400 * 4);
}

// --- sample_cube against select_cube_face followed by the 2D lookup.

CubeMips noise_cube(std::mt19937& rng) {
  CubeMips cube;
  for (MipChain& face : cube) {
    for (int size = 8; size >= 1; size /= 2) face.levels.push_back(noise_image(size, size, 4, rng));
  }
  return cube;
}

glm::dvec4 general_cube(const CubeMips& mips, const glm::dvec3& r, const glm::dvec3& ddx, const glm::dvec3& ddy) {
  const CubeFaceCoord c = select_cube_face(r);
  return sample_2d(mips[c.face], Wrap::clamp_to_edge, {c.s, c.t}, face_coord_derivative(c.face, r, ddx),
                   face_coord_derivative(c.face, r, ddy));
}

TEST(CpuFastPaths, CubeLookupEqualsSelectCubeFaceBitForBit) {
  std::mt19937 rng(5);
  const CubeMips cube = noise_cube(rng);
  std::uniform_real_distribution<double> component(-2.0, 2.0), step(-0.3, 0.3);
  std::vector<glm::dvec3> directions = {
      {1, 1, 0.5}, {-1, 1, 1}, {0.5, -1, -1}, {1, -1, 1}, {-0.0, 0.0, 0.0}, {0.0, -0.0, 3.0}, {-0.0, 2.0, 2.0}};
  for (int n = 0; n < 500; ++n) directions.push_back({component(rng), component(rng), component(rng)});
  for (const glm::dvec3& d : directions) {
    const glm::dvec3 ddx{step(rng), step(rng), step(rng)}, ddy{step(rng), step(rng), step(rng)};
    const glm::dvec4 fast = sample_cube(cube, d, ddx, ddy), general = general_cube(cube, d, ddx, ddy);
    ASSERT_EQ(fast, general) << d.x << ", " << d.y << ", " << d.z;
    EXPECT_EQ(major_axis_face(d), select_cube_face(d).face);
  }
}

// --- the quad sampler (cpu/quad_sampler.h) against the scalar sampler, lane
// by lane, bit for bit (-0 against +0 and NaN payloads included).

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::array<TextureModel, 4> kModels = {TextureModel::exact, TextureModel::filter_unorm8,
                                                 TextureModel::lod_lower_bound, TextureModel::lod_upper_bound};

// With two quads per lane vector (lanes.h): quad 0's lanes copied into the
// others, the lambdas and derivatives the same for every quad, and quad 0's
// mask m given to it while the others get its complement, so that every mask
// is tested in every quad. With one quad these change nothing.
template <std::size_t N>
void replicate_quad(std::array<Lanes, N>& c) {
  for (Lanes& l : c) {
    for (int k = kQuadLanes; k < kLanes; ++k) l[k] = l[k % kQuadLanes];
  }
}
std::array<double, kQuads> each_quad(double lambda) {
  std::array<double, kQuads> r;
  r.fill(lambda);
  return r;
}
QuadCoord3 each_lane(const glm::dvec3& d) { return {broadcast(d.x), broadcast(d.y), broadcast(d.z)}; }
unsigned all_quads_mask(unsigned m) {
  unsigned r = m;
  for (int q = 1; q < kQuads; ++q) r |= (m ^ 0xFu) << (kQuadLanes * q);
  return r;
}

// Channel c of lane k.
glm::dvec4 lane_color(const QuadColor& color, int k) {
  return {color[0][k], color[1][k], color[2][k], color[3][k]};
}

bool same_bits(const glm::dvec4& a, const glm::dvec4& b) {
  for (int c = 0; c < 4; ++c) {
    if (std::bit_cast<std::uint64_t>(a[c]) != std::bit_cast<std::uint64_t>(b[c])) return false;
  }
  return true;
}

bool has_nan(const glm::dvec4& v) { return std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z) || std::isnan(v.w); }


std::string show(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v << " [0x" << std::hex << std::bit_cast<std::uint64_t>(v) << "]";
  return out.str();
}
std::string show(const glm::dvec4& v) {
  return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ", " + show(v.w) + ")";
}

// A lane of a quad lookup: in the mask, the scalar result bit for bit (and
// ==, where it has no NaN); outside it, +0 in every channel. Counts which.
template <class Where>
::testing::AssertionResult lane_matches(const glm::dvec4& got, const glm::dvec4& scalar, bool in_mask,
                                        Where&& where, long& compared, long& zeros) {
  if (!in_mask) {
    ++zeros;
    if (same_bits(got, glm::dvec4(0.0))) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << where() << " (outside the mask: want +0)";
  }
  ++compared;
  if (!same_bits(got, scalar)) return ::testing::AssertionFailure() << where() << " scalar " << show(scalar);
  if (!has_nan(scalar) && got != scalar) return ::testing::AssertionFailure() << where() << " (==)";
  return ::testing::AssertionSuccess();
}
std::string show(const glm::dvec3& v) { return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ")"; }
int model_index(TextureModel model) { return static_cast<int>(model); }
std::string mask_name(unsigned lanes) {
  std::ostringstream out;
  out << "0x" << std::hex << lanes;
  return out.str();
}

// Level 0 of width x height, each next level halved with floor (min 1), down to 1 x 1.
MipChain noise_chain(int width, int height, int channels, std::mt19937& rng) {
  MipChain chain;
  for (;;) {
    chain.levels.push_back(noise_image(width, height, channels, rng));
    if (width == 1 && height == 1) break;
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
  }
  return chain;
}

// One coordinate pair of a lane: kinds 0..8 (random, texel centre, texel
// edge, far tile, huge, NaN, infinity, a few exact values, either side of
// the 2^52-texel limit).
glm::dvec2 lane_coordinate(int kind, const MipChain& mips, std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(-7.0, 7.0);
  std::uniform_int_distribution<int> pick(0, 1023);
  const Image8& level = mips.levels[pick(rng) % mips.levels.size()];
  const double w = level.width, h = level.height;
  glm::dvec2 st{coord(rng), coord(rng)};
  const int which = pick(rng) % 3;  // s, t or both
  const auto apply = [&](double v, double sign) {
    const double x = sign < 0 ? -v : v;
    if (which != 1) st.s = x;
    if (which != 0) st.t = x;
  };
  const double sign = pick(rng) % 2 ? 1.0 : -1.0;
  switch (kind) {
    case 0: break;
    case 1: st = {(std::floor(st.s * w) + 0.5) / w, (std::floor(st.t * h) + 0.5) / h}; break;
    case 2: st = {std::floor(st.s * w) / w, std::floor(st.t * h) / h}; break;
    case 3: st *= 1000.0; break;
    case 4: apply(1e17, sign); break;
    case 5: apply(kNaN, sign); break;
    case 6: apply(kInf, sign); break;
    case 7: {
      constexpr std::array<double, 6> exact = {0.0, -0.0, 1.0, 0.5, -1e-300, 1.0 - 0x1p-53};
      st = {exact[pick(rng) % exact.size()], exact[pick(rng) % exact.size()]};
      break;
    }
    default: {
      // 13 * 3.4e14 < 2^52 < 13 * 3.5e14: inside for every level, or outside
      // for the widest ones only.
      apply(pick(rng) % 2 ? 3.4e14 : 3.5e14, sign);
      break;
    }
  }
  return st;
}

TEST(CpuFastPaths, MipmappedQuadEqualsScalarSampleBitForBit) {
  std::mt19937 rng(2718);
  std::uniform_real_distribution<double> fraction(0.0, 3.0);
  constexpr int kQuads = 40, kKinds = 9;
  const std::array<std::array<int, 2>, 2> sizes = {{{13, 6}, {7, 13}}};  // 4 levels each, q = 3
  long compared = 0, zeros = 0, quads_tested = 0;
  for (int channels = 1; channels <= 4; ++channels) {
    for (const auto& size : sizes) {
      const MipChain mips = noise_chain(size[0], size[1], channels, rng);
      ASSERT_EQ(mips.levels.size(), 4u);
      ASSERT_EQ(mips.levels.back().width, 1);
      ASSERT_EQ(mips.levels.back().height, 1);
      const double q = static_cast<double>(mips.levels.size() - 1);
      for (Wrap wrap : {Wrap::repeat, Wrap::clamp_to_edge}) {
        for (int n = 0; n < kQuads; ++n) {
          // The first quads have one kind in all four lanes; later ones mix them.
          std::array<int, 4> kinds;
          for (int k = 0; k < 4; ++k) kinds[k] = n < kKinds ? n : static_cast<int>(rng() % kKinds);
          QuadCoord2 st{};
          for (int k = 0; k < 4; ++k) {
            const glm::dvec2 c = lane_coordinate(kinds[k], mips, rng);
            st[0][k] = c.s;
            st[1][k] = c.t;
          }
          replicate_quad(st);
          const std::vector<double> lambdas = {-2.5, -kInf, -0.0, 0.0, kNaN, 1e-300, 0.25, 1.5, 2.875,
                                               std::nextafter(q, 0.0), 1.0, 2.0, q, q + 0.25, 100.0, kInf,
                                               fraction(rng), fraction(rng)};
          for (const double lambda : lambdas) {
            for (const TextureModel model : kModels) {
              std::array<glm::dvec4, 4> scalar;
              for (int k = 0; k < 4; ++k) scalar[k] = sample_mipmapped(mips, wrap, {st[0][k], st[1][k]}, lambda, model);
              for (unsigned quad0 = 0; quad0 < 16; ++quad0) {
                const unsigned lanes = all_quads_mask(quad0);
                const QuadColor quad = sample_mipmapped_quad(mips, wrap, st, each_quad(lambda), lanes, model);
                ++quads_tested;
                for (int k = 0; k < kLanes; ++k) {
                  const glm::dvec4 got = lane_color(quad, k);
                  const auto where = [&] {  // streamed only when an assertion fails
                    return "channels " + std::to_string(channels) + " level0 " +
                                            std::to_string(size[0]) + "x" + std::to_string(size[1]) +
                                            (wrap == Wrap::repeat ? " repeat" : " clamp_to_edge") + " model " +
                                            std::to_string(model_index(model)) + " lanes " +
                                            mask_name(lanes) + " lane " + std::to_string(k) + " st (" +
                                            show(st[0][k]) + ", " + show(st[1][k]) + ") lambda " + show(lambda) +
                                            " got " + show(got);
                  };
                  ASSERT_TRUE(lane_matches(got, scalar[k % kQuadLanes], (lanes & (1u << k)) != 0, where, compared,
                                           zeros));
                }
              }
            }
          }
        }
      }
    }
  }
  // 4 channel counts x 2 chains x 2 wraps x 40 quads x 18 lambdas x 4 models,
  // each over the 16 masks: 32 lanes in them, 32 outside.
  constexpr long kCases = 4L * 2 * 2 * kQuads * 18 * 4;
  EXPECT_EQ(quads_tested, kCases * 16);
  EXPECT_EQ(compared, kCases * 32 * cpu::kQuads);  // 32 lanes in the 16 masks per quad of the vectors
  EXPECT_EQ(zeros, kCases * 32 * cpu::kQuads);
}

CubeMips noise_cube_chain(int size, std::mt19937& rng) {
  CubeMips cube;
  for (MipChain& face : cube) face = noise_chain(size, size, 4, rng);
  return cube;
}

// A direction whose major axis selects `face` (strictly: no tie).
glm::dvec3 direction_on_face(int face, std::mt19937& rng) {
  std::uniform_real_distribution<double> minor(-0.95, 0.95), major(1.0, 2.0);
  glm::dvec3 d{minor(rng), minor(rng), minor(rng)};
  const double m = major(rng);
  d[face / 2] = face % 2 ? -m : m;
  for (int i = 0; i < 3; ++i) {
    if (i != face / 2) d[i] *= m;
  }
  return d;
}

// Ties between axes, signed zeros, the zero vector, NaN and infinite components.
const std::vector<glm::dvec3>& special_directions() {
  static const std::vector<glm::dvec3> directions = {
      {1, 1, 0.5},       {-1, 1, 0.5},       {1, -1, -0.25},    {-1.5, -1.5, 1},   {0.3, 1, 1},
      {0.3, -1, 1},      {-0.3, 1, -1},      {0.5, -2, -2},     {1, 1, 1},         {-1, -1, -1},
      {-1, 1, -1},       {2, -2, 2},         {1, 0.5, 1},       {-1, 0.5, -1},     {-0.0, 0.0, 1},
      {0.0, -0.0, -1},   {-0.0, 2, 0.0},     {-0.0, -2, -0.0},  {3, -0.0, -0.0},   {-3, 0.0, -0.0},
      {0.0, 0.0, 0.0},   {-0.0, -0.0, -0.0}, {-0.0, 0.0, -0.0}, {kNaN, 1, 0},      {1, kNaN, 0.5},
      {0.2, 0.1, kNaN},  {kNaN, kNaN, kNaN}, {kNaN, 0, 0},      {kInf, 1, 0},      {-kInf, 0.5, 0.5},
      {0.5, kInf, -1},   {0, 0, -kInf},     {kInf, kInf, 0},   {1e-300, -1e-300, 1e-300}};
  return directions;
}

// Derivatives of kind 0 zero, 1 small (magnification), 2 large (into the
// chain), 3 very large (past its end), 4 one NaN component.
glm::dvec3 derivative(int kind, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const glm::dvec3 r{unit(rng), unit(rng), unit(rng)};
  switch (kind) {
    case 0: return glm::dvec3(0.0);
    case 1: return r * 1e-3;
    case 2: return r * 0.3;
    case 3: return r * 20.0;
    default: {
      glm::dvec3 d = r * 0.3;
      d[static_cast<int>(rng() % 3)] = kNaN;
      return d;
    }
  }
}

// Lane k of `quad` against sample_cube of its direction, for every mask; the
// counts of lanes compared and of lanes outside the mask.
void expect_cube_quad(const CubeMips& cube, const QuadCoord3& dir, const glm::dvec3& ddx, const glm::dvec3& ddy,
                      TextureModel model, long& compared, long& zeros) {
  std::array<glm::dvec3, 4> d;
  std::array<glm::dvec4, 4> scalar;
  for (int k = 0; k < 4; ++k) {
    d[k] = {dir[0][k], dir[1][k], dir[2][k]};
    scalar[k] = sample_cube(cube, d[k], ddx, ddy, model);
  }
  QuadCoord3 dirs = dir;
  replicate_quad(dirs);
  for (unsigned quad0 = 0; quad0 < 16; ++quad0) {
    const unsigned lanes = all_quads_mask(quad0);
    const QuadColor quad = sample_cube_quad(cube, dirs, each_lane(ddx), each_lane(ddy), lanes, model);
    for (int k = 0; k < kLanes; ++k) {
      const glm::dvec4 got = lane_color(quad, k);
      const auto where = [&] {  // streamed only when an assertion fails
        return "model " + std::to_string(model_index(model)) + " lanes " + mask_name(lanes) + " lane " +
               std::to_string(k) + " direction " + show(d[k % kQuadLanes]) + " ddx " + show(ddx) + " ddy " +
               show(ddy) + " got " + show(got);
      };
      ASSERT_TRUE(lane_matches(got, scalar[k % kQuadLanes], (lanes & (1u << k)) != 0, where, compared, zeros));
    }
  }
}

QuadCoord3 to_quad(const std::array<glm::dvec3, 4>& d) {
  QuadCoord3 q{};
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 3; ++i) q[i][k] = d[k][i];
  }
  replicate_quad(q);
  return q;
}

TEST(CpuFastPaths, CubeQuadEqualsScalarSampleBitForBit) {
  std::mt19937 rng(1414);
  const CubeMips cube = noise_cube_chain(16, rng);  // 16 x 16 down to 1 x 1: q = 4
  ASSERT_EQ(cube[0].levels.size(), 5u);
  std::uniform_real_distribution<double> component(-2.0, 2.0);
  const std::vector<glm::dvec3>& specials = special_directions();
  constexpr int kQuads = 120, kDerivativeKinds = 5;
  long compared = 0, zeros = 0, four_faces = 0;
  for (int n = 0; n < kQuads; ++n) {
    std::array<glm::dvec3, 4> d;
    switch (n % 4) {
      case 0:  // random in [-2, 2]^3
        for (glm::dvec3& v : d) v = {component(rng), component(rng), component(rng)};
        break;
      case 1: {  // four lanes on four different faces
        std::array<int, 6> faces = {0, 1, 2, 3, 4, 5};
        std::shuffle(faces.begin(), faces.end(), rng);
        for (int k = 0; k < 4; ++k) d[k] = direction_on_face(faces[k], rng);
        std::array<int, 4> got;
        for (int k = 0; k < 4; ++k) got[k] = major_axis_face(d[k]);
        std::sort(got.begin(), got.end());
        if (std::adjacent_find(got.begin(), got.end()) == got.end()) ++four_faces;
        break;
      }
      case 2:  // the special directions, in turn and then at random
        for (int k = 0; k < 4; ++k) {
          const std::size_t i = n < 4 * 9 ? (4 * (n / 4) + k) % specials.size() : rng() % specials.size();
          d[k] = specials[i];
        }
        break;
      default: {  // a quad of a surface: neighbouring directions, one lane sometimes special
        const glm::dvec3 c{component(rng), component(rng), component(rng)};
        const glm::dvec3 step{component(rng) * 0.05, component(rng) * 0.05, component(rng) * 0.05};
        d = {c, c + step, c + glm::dvec3(step.y, step.z, step.x), c + step + glm::dvec3(step.y, step.z, step.x)};
        if (n % 8 == 7) d[rng() % 4] = specials[rng() % specials.size()];
        break;
      }
    }
    const QuadCoord3 dir = to_quad(d);
    for (int x = 0; x < kDerivativeKinds; ++x) {
      for (int y = 0; y < kDerivativeKinds; ++y) {
        const glm::dvec3 ddx = derivative(x, rng), ddy = derivative(y, rng);
        for (const TextureModel model : kModels) {
          expect_cube_quad(cube, dir, ddx, ddy, model, compared, zeros);
          if (HasFatalFailure()) return;
        }
      }
    }
  }
  EXPECT_EQ(four_faces, kQuads / 4);
  // 120 quads x 25 derivative pairs x 4 models, over the 16 masks: 32 lanes
  // in them, 32 outside.
  constexpr long kCases = 1L * kQuads * kDerivativeKinds * kDerivativeKinds * 4;
  EXPECT_EQ(compared, kCases * 32 * cpu::kQuads);  // 32 lanes in the 16 masks per quad of the vectors
  EXPECT_EQ(zeros, kCases * 32 * cpu::kQuads);
}

// Minification that varies with the direction: random directions with large
// derivatives give the four lanes different levels of detail (and some lanes
// past the chain's end) within one quad.
TEST(CpuFastPaths, CubeQuadWithPerLaneLevelsEqualsScalarSample) {
  std::mt19937 rng(1732);
  const CubeMips cube = noise_cube_chain(16, rng);
  const double q = static_cast<double>(cube[0].levels.size() - 1);
  std::uniform_real_distribution<double> component(-2.0, 2.0), large(-1.0, 1.0);
  constexpr int kQuads = 400;
  long compared = 0, zeros = 0, varied = 0, past_end = 0, blended = 0;
  for (int n = 0; n < kQuads; ++n) {
    std::array<glm::dvec3, 4> d;
    for (glm::dvec3& v : d) v = {component(rng), component(rng), component(rng)};
    const glm::dvec3 ddx{large(rng), large(rng), large(rng)}, ddy{large(rng) * 0.2, large(rng) * 0.2, large(rng) * 0.2};
    for (const TextureModel model : kModels) {
      // Each lane's level of detail as sample_cube finds it (texture_sampler.h).
      std::array<int, 4> level;
      for (int k = 0; k < 4; ++k) {
        const int face = major_axis_face(d[k]);
        const FaceAxes a = face_axes(face, d[k]);
        const double lambda = filter_lambda({16.0, 16.0}, face_coord_derivative(a, face_axes(face, ddx)),
                                            face_coord_derivative(a, face_axes(face, ddy)), model);
        level[k] = lambda >= q ? static_cast<int>(q) + 1 : static_cast<int>(std::floor(lambda));
        if (lambda >= q) ++past_end;
        if (lambda > 0.0 && lambda < q && lambda != std::floor(lambda)) ++blended;
      }
      if (*std::min_element(level.begin(), level.end()) != *std::max_element(level.begin(), level.end())) ++varied;
      expect_cube_quad(cube, to_quad(d), ddx, ddy, model, compared, zeros);
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GT(varied, kQuads * 4 / 2);  // most quads mix levels (1441 of 1600 with this seed)
  EXPECT_GT(past_end, 0);
  EXPECT_GT(blended, kQuads * 4);
  EXPECT_EQ(compared, 1L * kQuads * 4 * 32 * cpu::kQuads);
  EXPECT_EQ(zeros, 1L * kQuads * 4 * 32 * cpu::kQuads);
}

// The sampler's magnification bound (cube_quad_magnified_by_bound) may only
// claim quads where the scalar sampler finds lambda = 0 in every lane, and
// must claim most of the magnified quads of a plane, as the backdrop's faces
// are. Derivative lengths span the threshold (lod argument 1/4 to 4).
TEST(CpuFastPaths, CubeMagnificationBoundClaimsOnlyMagnifiedQuads) {
  std::mt19937 rng(2718);
  const CubeMips cube = noise_cube_chain(16, rng);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), log_scale(std::log(0.25), std::log(1.5));
  constexpr int kQuads = 600;
  long claimed = 0, magnified = 0, plane_magnified = 0, plane_claimed = 0, compared = 0, zeros = 0;
  for (int n = 0; n < kQuads; ++n) {
    const bool plane = n % 2 == 0;  // on the plane of a face (no change along the major axis), as the backdrop
    const int face = static_cast<int>(rng() % 6);
    const glm::dvec3 c = direction_on_face(face, rng);
    const double ma = std::abs(c[face / 2]);
    // |dst| ~ |ddx| / (2 ma) per pixel on 16 texels: argument ~ (8 |ddx| / ma)^2.
    auto step = [&] {
      glm::dvec3 v{unit(rng), unit(rng), unit(rng)};
      if (plane) v[face / 2] = 0.0;
      return v / glm::length(v) * (ma / 8.0) * std::exp(log_scale(rng));
    };
    const glm::dvec3 ddx = step(), ddy = step();
    const std::array<glm::dvec3, 4> d = {c, c + ddx, c + ddy, c + ddx + ddy};
    for (const TextureModel model : kModels) {
      bool all_magnified = true;
      for (int k = 0; k < 4; ++k) {
        const int f = major_axis_face(d[k]);
        const FaceAxes a = face_axes(f, d[k]);
        const double lambda = filter_lambda({16.0, 16.0}, face_coord_derivative(a, face_axes(f, ddx)),
                                            face_coord_derivative(a, face_axes(f, ddy)), model);
        if (lambda > 0.0) all_magnified = false;
      }
      const bool claim = cube_quad_magnified_by_bound(cube, to_quad(d), ddx, ddy, model);
      ASSERT_TRUE(!claim || all_magnified) << "quad " << n << " model " << model_index(model);
      claimed += claim;
      magnified += all_magnified;
      if (plane && model == TextureModel::exact) {
        plane_magnified += all_magnified;
        plane_claimed += claim;
      }
      expect_cube_quad(cube, to_quad(d), ddx, ddy, model, compared, zeros);
      if (HasFatalFailure()) return;
    }
  }
  // With this seed: 1353 of the 2400 magnified, 758 claimed; on planes (exact
  // model) 171 of 178.
  EXPECT_GT(magnified, kQuads);  // both outcomes are tested
  EXPECT_LT(magnified, 3L * kQuads);
  EXPECT_GT(claimed, magnified / 4);
  EXPECT_GT(plane_claimed, plane_magnified * 3 / 4);  // tight where the major axis does not change
  // Never for NaN or infinite derivatives, nor for the zero vector.
  const std::array<glm::dvec3, 4> on_z = {glm::dvec3(0.1, 0.2, 1.0), glm::dvec3(0.11, 0.2, 1.0),
                                          glm::dvec3(0.1, 0.21, 1.0), glm::dvec3(0.11, 0.21, 1.0)};
  for (const TextureModel model : kModels) {
    EXPECT_TRUE(cube_quad_magnified_by_bound(cube, to_quad(on_z), {0.01, 0, 0}, {0, 0.01, 0}, model));
    EXPECT_FALSE(cube_quad_magnified_by_bound(cube, to_quad(on_z), {kNaN, 0, 0}, {0, 0.01, 0}, model));
    EXPECT_FALSE(cube_quad_magnified_by_bound(cube, to_quad(on_z), {0.01, 0, 0}, {0, kInf, 0}, model));
    EXPECT_FALSE(cube_quad_magnified_by_bound(cube, to_quad({}), {0.01, 0, 0}, {0, 0.01, 0}, model));
  }
}

// --- fewer channels asked: the same first channels, bit for bit.

TEST(CpuFastPaths, QuadLookupsAskedForThreeChannelsFilterTheSameRgb) {
  std::mt19937 rng(33);
  const CubeMips cube = noise_cube_chain(16, rng);
  MipChain chain;
  for (int size = 16; size >= 1; size /= 2) chain.levels.push_back(noise_image(size, size, 4, rng));
  std::uniform_real_distribution<double> component(-2.0, 2.0), step(-0.4, 0.4);
  int compared = 0;
  for (int n = 0; n < 300; ++n) {
    std::array<glm::dvec3, 4> d;
    for (glm::dvec3& v : d) v = {component(rng), component(rng), component(rng)};
    const QuadCoord3 dir = to_quad(d);
    const glm::dvec3 ddx{step(rng), step(rng), step(rng)}, ddy{step(rng), step(rng), step(rng)};
    const double lambda = n % 3 == 0 ? -1.0 : 0.1 * (n % 50);
    for (TextureModel model : {TextureModel::exact, TextureModel::filter_unorm8, TextureModel::lod_lower_bound,
                               TextureModel::lod_upper_bound}) {
      const QuadColor cube4 = sample_cube_quad(cube, dir, each_lane(ddx), each_lane(ddy), kAllLanes, model, 4);
      const QuadColor cube3 = sample_cube_quad(cube, dir, each_lane(ddx), each_lane(ddy), kAllLanes, model, 3);
      const QuadColor flat4 =
          sample_mipmapped_quad(chain, Wrap::repeat, {dir[0], dir[1]}, each_quad(lambda), kAllLanes, model, 4);
      const QuadColor flat3 =
          sample_mipmapped_quad(chain, Wrap::repeat, {dir[0], dir[1]}, each_quad(lambda), kAllLanes, model, 3);
      for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 4; ++k) {
          ASSERT_EQ(std::bit_cast<std::uint64_t>(cube3[c][k]), std::bit_cast<std::uint64_t>(cube4[c][k])) << n;
          ASSERT_EQ(std::bit_cast<std::uint64_t>(flat3[c][k]), std::bit_cast<std::uint64_t>(flat4[c][k])) << n;
          compared += 2;
        }
      }
    }
  }
  EXPECT_EQ(compared, 300 * 4 * 3 * 4 * 2);
}

// --- for_each_quad against testing every quad of the rectangle.

struct Visited {
  int x, y;
  unsigned mask;
  std::array<std::array<std::int64_t, 3>, kLanes> edge;
  bool operator==(const Visited&) const = default;
};

std::vector<Visited> walk(const RasterTriangle& t, const PixelRect& rect) {
  std::vector<Visited> out;
  for_each_quad(t, rect, [&](const Quad& q) {
    Visited v{q.x, q.y, q.mask, {}};
    for (int k = 0; k < kLanes; ++k) {
      for (int i = 0; i < 3; ++i) {
        v.edge[k][i] = static_cast<std::int64_t>(q.edge[i][k]);
        EXPECT_EQ(static_cast<double>(v.edge[k][i]), q.edge[i][k]);  // integral, no fraction dropped
      }
    }
    out.push_back(v);
  });
  return out;
}

// Every block of the rectangle (kBlockPixels-aligned, lanes.h), each
// centre's edges evaluated afresh.
std::vector<Visited> every_quad(const RasterTriangle& t, const PixelRect& rect) {
  std::vector<Visited> out;
  for (int y = rect.y0 & ~1; y < rect.y1; y += 2) {
    for (int x = rect.x0 & ~(kBlockPixels - 1); x < rect.x1; x += kBlockPixels) {
      Visited v{x, y, 0, {}};
      for (int k = 0; k < kLanes; ++k) {
        const int px = x + lane_dx(k), py = y + lane_dy(k);
        for (int i = 0; i < 3; ++i) v.edge[k][i] = edge_at(t, i, px, py);
        const bool inside = px >= rect.x0 && px < rect.x1 && py >= rect.y0 && py < rect.y1;
        if (inside && px >= t.bounds.x0 && px < t.bounds.x1 && py >= t.bounds.y0 && py < t.bounds.y1 &&
            covers(t, v.edge[k]))
          v.mask |= 1u << k;
      }
      if (v.mask != 0) out.push_back(v);
    }
  }
  return out;
}

TEST(CpuFastPaths, QuadWalkVisitsExactlyTheCoveredQuads) {
  constexpr int kSize = 96;
  std::mt19937 rng(80);
  std::uniform_int_distribution<std::int64_t> far(-200 * kSubpixel, 300 * kSubpixel), near(0, kSize * kSubpixel);
  int triangles = 0, quads = 0;
  for (int n = 0; n < 300; ++n) {
    std::array<WindowVertex, 3> v;
    for (WindowVertex& w : v) {
      w.x = n % 2 ? far(rng) : near(rng);  // big backdrop-like triangles, and small ones
      w.y = n % 2 ? far(rng) : near(rng);
    }
    if (n % 5 == 0) v[2].y = v[1].y;  // a horizontal edge
    const auto t = setup_triangle(v, {0, 1, 2}, kSize, kSize);
    if (!t) continue;
    ++triangles;
    for (const PixelRect rect : {PixelRect{0, 0, kSize, kSize}, PixelRect{32, 64, 64, 96}, PixelRect{5, 7, 33, 30}}) {
      const std::vector<Visited> fast = walk(*t, rect), general = every_quad(*t, rect);
      ASSERT_EQ(fast, general) << "triangle " << n;
      quads += static_cast<int>(fast.size());
    }
  }
  EXPECT_GT(triangles, 250);
  EXPECT_GT(quads, 10000);
}

}  // namespace
}  // namespace sheen::cpu
