// The CPU reference's fast paths (docs/reference.md, "Performance") against
// the general formulas they replace, bit for bit: the goldens depend on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "assets/cube_map_faces.h"
#include "cpu/rasterizer.h"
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

// --- for_each_quad against testing every quad of the rectangle.

struct Visited {
  int x, y;
  unsigned mask;
  std::array<std::array<std::int64_t, 3>, 4> edge;
  bool operator==(const Visited&) const = default;
};

std::vector<Visited> walk(const RasterTriangle& t, const PixelRect& rect) {
  std::vector<Visited> out;
  for_each_quad(t, rect, [&](const Quad& q) { out.push_back({q.x, q.y, q.mask, q.edge}); });
  return out;
}

// Every even-aligned quad of the rectangle, each centre's edges evaluated afresh.
std::vector<Visited> every_quad(const RasterTriangle& t, const PixelRect& rect) {
  std::vector<Visited> out;
  for (int y = rect.y0 & ~1; y < rect.y1; y += 2) {
    for (int x = rect.x0 & ~1; x < rect.x1; x += 2) {
      Visited v{x, y, 0, {}};
      for (int k = 0; k < 4; ++k) {
        const int px = x + (k & 1), py = y + (k >> 1);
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
