// The CPU reference's rasteriser, clipper and interpolation (harness/cpu/).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "cpu/clip.h"
#include "cpu/framebuffer.h"
#include "cpu/geometry.h"
#include "cpu/line_rasterizer.h"
#include "cpu/quad_shading.h"
#include "cpu/rasterizer.h"
#include "cpu/tile_renderer.h"
#include "cpu/tiles.h"
#include "util/parallel.h"

namespace sheen::cpu {
namespace {

constexpr int kSize = 48;

WindowVertex at(double x, double y) {
  WindowVertex v;
  v.x = std::llround(x * kSubpixel);
  v.y = std::llround(y * kSubpixel);
  v.inv_w = 1.0;
  return v;
}

// Adds 1 to hits[y * kSize + x] for every fragment of the triangle.
void count(const std::array<WindowVertex, 3>& v, std::vector<int>& hits) {
  const auto t = setup_triangle(v, {0, 1, 2}, kSize, kSize);
  if (!t) return;
  for_each_quad(*t, PixelRect{0, 0, kSize, kSize}, [&](const Quad& q) {
    for (int k = 0; k < kLanes; ++k) {
      if (q.mask & (1u << k)) ++hits[(q.y + lane_dy(k)) * kSize + q.x + lane_dx(k)];
    }
  });
}

std::int64_t cross(const WindowVertex& a, const WindowVertex& b, std::int64_t cx, std::int64_t cy) {
  return (b.x - a.x) * (cy - a.y) - (b.y - a.y) * (cx - a.x);
}

TEST(CpuRaster, FanOfEightTrianglesHitsEveryInsidePixelOnce) {
  const WindowVertex centre = at(20.3, 17.7);
  std::vector<WindowVertex> rim;
  for (int i = 0; i < 8; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 8.0 + 0.1;
    rim.push_back(at(20.3 + 14.0 * std::cos(a), 17.7 + 14.0 * std::sin(a)));
  }
  std::vector<int> hits(kSize * kSize, 0);
  for (int i = 0; i < 8; ++i) {
    const WindowVertex& a = rim[i];
    const WindowVertex& b = rim[(i + 1) % 8];
    // Alternate windings: the rasteriser must not cull either.
    if (i % 2 == 0) count({centre, a, b}, hits);
    else count({centre, b, a}, hits);
  }
  int inside = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const std::int64_t cx = x * kSubpixel + kSubpixel / 2, cy = y * kSubpixel + kSubpixel / 2;
      bool in = true, on_boundary = false;
      for (int i = 0; i < 8; ++i) {
        const std::int64_t e = cross(rim[i], rim[(i + 1) % 8], cx, cy);  // counter-clockwise rim
        in = in && e >= 0;
        on_boundary = on_boundary || e == 0;
      }
      const int h = hits[y * kSize + x];
      if (on_boundary) EXPECT_LE(h, 1) << x << "," << y;
      else EXPECT_EQ(h, in ? 1 : 0) << x << "," << y;
      inside += in ? 1 : 0;
    }
  }
  EXPECT_GT(inside, 500);  // the octagon has area ~554 px^2
}

TEST(CpuRaster, SamplesPixelCentresWithLeftEdgeOwningTies) {
  // Rectangle x in [0.5, 2.5], y in [0, 4]: centres x = 0.5 (left edge) and
  // 2.5 (right edge) lie on edges; only the left one is owned.
  std::vector<int> hits(kSize * kSize, 0);
  count({at(0.5, 0), at(2.5, 0), at(2.5, 4)}, hits);
  count({at(0.5, 0), at(2.5, 4), at(0.5, 4)}, hits);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_EQ(hits[y * kSize + x], (x <= 1 && y <= 3) ? 1 : 0) << x << "," << y;
  }
}

TEST(CpuRaster, HorizontalTieGoesToTheTriangleAtGreaterWindowY) {
  // Rectangle y in [0.5, 2.5]: the edge at y = 0.5 (interior above) owns its
  // centres, the edge at y = 2.5 does not.
  std::vector<int> hits(kSize * kSize, 0);
  count({at(0, 0.5), at(4, 0.5), at(4, 2.5)}, hits);
  count({at(0, 0.5), at(4, 2.5), at(0, 2.5)}, hits);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) EXPECT_EQ(hits[y * kSize + x], (y <= 1 && x <= 3) ? 1 : 0) << x << "," << y;
  }
}

TEST(CpuRaster, SharedDiagonalThroughCentresIsCoveredOnce) {
  std::vector<int> hits(kSize * kSize, 0);
  count({at(0, 0), at(8, 0), at(8, 8)}, hits);
  count({at(8, 8), at(0, 8), at(0, 0)}, hits);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) EXPECT_EQ(hits[y * kSize + x], 1) << x << "," << y;
  }
}

TEST(CpuRaster, ZeroAreaTriangleProducesNothing) {
  EXPECT_FALSE(setup_triangle({at(1, 1), at(5, 5), at(9, 9)}, {0, 1, 2}, kSize, kSize).has_value());
}

std::vector<glm::ivec2> line_pixels(double ax, double ay, double bx, double by) {
  std::vector<glm::ivec2> out;
  const auto l = setup_line(at(ax, ay), at(bx, by), {0, 1}, kSize, kSize);
  if (l) line_fragments(*l, PixelRect{0, 0, kSize, kSize}, out);
  std::sort(out.begin(), out.end(), [](auto p, auto q) { return p.x != q.x ? p.x < q.x : p.y < q.y; });
  return out;
}

TEST(CpuLines, DiamondExitLeavesTheLastPixelOut) {
  // From the centre of pixel (1, 2) to the centre of pixel (5, 2).
  const std::vector<glm::ivec2> expected = {{1, 2}, {2, 2}, {3, 2}, {4, 2}};
  EXPECT_EQ(line_pixels(1.5, 2.5, 5.5, 2.5), expected);
  // Reversed: (5, 2) is produced, (1, 2) is not.
  const std::vector<glm::ivec2> reversed = {{2, 2}, {3, 2}, {4, 2}, {5, 2}};
  EXPECT_EQ(line_pixels(5.5, 2.5, 1.5, 2.5), reversed);
  // y-major.
  const std::vector<glm::ivec2> vertical = {{3, 0}, {3, 1}, {3, 2}};
  EXPECT_EQ(line_pixels(3.5, 0.5, 3.7, 3.5), vertical);
}

TEST(CpuLines, LineBetweenTwoRowsGoesWhereThePerturbationPushesIt) {
  // Exactly on y = 3 (between rows 2 and 3): perturbed by -eps^2, row 2.
  std::vector<glm::ivec2> expected;
  for (int x = 0; x < 6; ++x) expected.push_back({x, 2});
  EXPECT_EQ(line_pixels(0.2, 3.0, 6.2, 3.0), expected);
  // Exactly on x = 3, y-major: perturbed by -eps, column 2.
  const std::vector<glm::ivec2> vertical = {{2, 1}, {2, 2}, {2, 3}};
  EXPECT_EQ(line_pixels(3.0, 1.2, 3.0, 4.2), vertical);
}

TEST(CpuLines, PolylineHitsTheSharedVertexOnce) {
  std::vector<int> hits(kSize * kSize, 0);
  for (const auto& p : line_pixels(1.5, 1.5, 7.5, 3.5)) ++hits[p.y * kSize + p.x];
  for (const auto& p : line_pixels(7.5, 3.5, 13.5, 1.5)) ++hits[p.y * kSize + p.x];
  EXPECT_EQ(hits[3 * kSize + 7], 1);
  EXPECT_EQ(*std::max_element(hits.begin(), hits.end()), 1);
  EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), 12);  // 6 + 6 columns
}

ShadedVertex clip_vertex(double x, double y, double z, double w, double varying) {
  ShadedVertex v;
  v.clip = {x, y, z, w};
  v.varyings[0] = varying;
  return v;
}

TEST(CpuClip, NearPlaneCutKeepsTheVisiblePartAndInterpolatesInClipSpace) {
  // One vertex behind the near plane (z < -w): the remainder is a quadrilateral.
  const ShadedVertex a = clip_vertex(0, 0, -3, 1, 10.0);
  const ShadedVertex b = clip_vertex(1, 0, 0, 1, 0.0);
  const ShadedVertex c = clip_vertex(0, 1, 0, 1, 0.0);
  std::vector<ShadedVertex> polygon;
  ASSERT_EQ(clip_triangle(a, b, c, 1, polygon), ClipOutcome::clipped);
  ASSERT_EQ(polygon.size(), 4u);
  for (const ShadedVertex& v : polygon) EXPECT_GE(v.clip.z + v.clip.w, -1e-12);
  // Edge a -> b meets z = -1 at t = 2/3 from a: varying 10 / 3, x = 2/3.
  bool found = false;
  for (const ShadedVertex& v : polygon) {
    if (std::abs(v.clip.x - 2.0 / 3.0) < 1e-12 && std::abs(v.clip.y) < 1e-12) {
      EXPECT_NEAR(v.varyings[0], 10.0 / 3.0, 1e-12);
      found = true;
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(clip_triangle(clip_vertex(0, 0, -3, 1, 0), clip_vertex(1, 0, -2, 1, 0), clip_vertex(0, 1, -5, 1, 0), 1,
                          polygon),
            ClipOutcome::outside);
  EXPECT_EQ(clip_triangle(b, c, clip_vertex(1, 1, 0, 1, 0), 1, polygon), ClipOutcome::inside);
}

// Test programs: the attribute is the clip position (w = 1) or an eye-space
// position projected by u.mvp; varying 0 is the attribute's x (or a given value).
void clip_attribute_vert(const glm::dvec3& a, const DrawUniforms&, const TwinVariant&, ShadedVertex& out) {
  out.clip = {a.x, a.y, a.z, 1.0};
}
void eye_attribute_vert(const glm::dvec3& a, const DrawUniforms& u, const TwinVariant&, ShadedVertex& out) {
  out.clip = u.mvp * glm::dvec4(a, 1.0);
  out.varyings[0] = a.x;  // the quad's u coordinate is its eye-space x
}
glsl_quad::vec4 varying_frag(const QuadVaryings& v, const DrawUniforms&, const TwinVariant&, QuadTextures&) {
  return {v[0], broadcast(0.0), broadcast(0.0), broadcast(1.0)};
}
const VertexTwin kClipVert = {"clip.vert", clip_attribute_vert, 0};
const VertexTwin kEyeVert = {"eye.vert", eye_attribute_vert, 1};
const FragmentTwin kVaryingFrag = {"varying.frag", varying_frag, 0, 0, 0x1u};

Framebuffer render(DrawState& draw, int width, int height) {
  PrimitiveList primitives;
  process_geometry(draw, 0, width, height, primitives);
  Framebuffer fb(width, height, OutputFormat::exr, glm::dvec4(0.0), /*keep_depth=*/true);
  std::vector<DrawState> draws;
  draws.push_back(draw);
  render_tiles(bin_primitives(primitives, width, height), primitives, draws, fb, 1);
  return fb;
}

TEST(CpuClip, TriangleCrossingTheNearPlaneRendersOnlyItsVisiblePart) {
  // Orthographic (w = 1): z goes from -3 at the left corner to +1 at the
  // right ones, so the part with z >= -1 (x_d >= -0.5 here) is visible.
  DrawState draw;
  draw.vertex = &kClipVert;
  draw.fragment = &kVaryingFrag;
  draw.attributes = {{-1.0, -1.0, -3.0}, {1.0, -1.0, 1.0}, {1.0, 1.0, 1.0}, {-1.0, 1.0, -3.0}};
  draw.triangles = {{0, 1, 2}, {0, 2, 3}};
  Framebuffer fb = render(draw, 32, 32);
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const double xd = (x + 0.5) / 16.0 - 1.0;
      const double z = -3.0 + 2.0 * (xd + 1.0);
      if (std::abs(z + 1.0) < 0.1) continue;  // at the cut
      EXPECT_EQ(fb.color(x, y).a, z > -1.0 ? 1.0 : 0.0) << x << "," << y;
      if (z > -1.0) {
        EXPECT_NEAR(fb.depth(x, y), (z + 1.0) / 2.0, 1e-9);
      }
    }
  }
}

// A 64 x 64 grid of quads over the viewport whose z runs from -3 to 1 across
// x (clip space, w = 1): the left part is behind the near plane, the
// triangles across z = -1 are clipped, in every run of the geometry.
DrawState near_plane_grid(bool wireframe) {
  DrawState draw;
  draw.vertex = &kClipVert;
  draw.fragment = &kVaryingFrag;
  draw.wireframe = wireframe;
  constexpr int kCells = 64;
  for (int j = 0; j <= kCells; ++j) {
    for (int i = 0; i <= kCells; ++i) {
      const double x = -1.0 + 2.0 * i / kCells, y = -1.0 + 2.0 * j / kCells;
      draw.attributes.emplace_back(x, y, -3.0 + 2.0 * (x + 1.0) + 0.01 * y);
    }
  }
  for (std::uint32_t j = 0; j < kCells; ++j) {
    for (std::uint32_t i = 0; i < kCells; ++i) {
      const std::uint32_t v = j * (kCells + 1) + i;
      draw.triangles.push_back({v, v + 1, v + kCells + 2});
      draw.triangles.push_back({v, v + kCells + 2, v + kCells + 1});
    }
  }
  return draw;
}

void expect_same_vertex(const WindowVertex& a, const WindowVertex& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.z), std::bit_cast<std::uint64_t>(b.z));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.inv_w), std::bit_cast<std::uint64_t>(b.inv_w));
}

void expect_same_bounds(const PixelRect& a, const PixelRect& b) {
  EXPECT_EQ(a.x0, b.x0);
  EXPECT_EQ(a.y0, b.y0);
  EXPECT_EQ(a.x1, b.x1);
  EXPECT_EQ(a.y1, b.y1);
}

TEST(CpuGeometry, ThreadsGiveTheSameVerticesAndPrimitivesInTheSameOrder) {
  for (const bool wireframe : {false, true}) {
    DrawState one = near_plane_grid(wireframe);
    PrimitiveList serial;
    process_geometry(one, 3, 40, 30, serial, 1);
    ASSERT_GT(one.vertices.size(), one.attributes.size());  // clipping made vertices
    // ... in the last run too: a primitive of the last fifth uses one.
    const std::uint32_t shaded = static_cast<std::uint32_t>(one.attributes.size());
    std::uint32_t late_max = 0;
    auto largest = [](const auto& ids) { return *std::max_element(ids.begin(), ids.end()); };
    for (std::size_t i = serial.order.size() * 4 / 5; i < serial.order.size(); ++i) {
      const PrimitiveList::Ref r = serial.order[i];
      late_max = std::max(late_max, r.line ? largest(serial.lines[r.index].id) : largest(serial.triangles[r.index].id));
    }
    EXPECT_GE(late_max, shaded);
    for (const int threads : {2, 3, 5}) {
      SCOPED_TRACE("wireframe " + std::to_string(wireframe) + ", threads " + std::to_string(threads));
      DrawState many = near_plane_grid(wireframe);
      PrimitiveList parallel;
      process_geometry(many, 3, 40, 30, parallel, threads);
      ASSERT_EQ(many.vertices.size(), one.vertices.size());
      for (std::size_t i = 0; i < one.vertices.size(); ++i) {
        EXPECT_EQ(many.vertices[i].clip, one.vertices[i].clip) << i;
        EXPECT_EQ(many.vertices[i].varyings, one.vertices[i].varyings) << i;
      }
      ASSERT_EQ(parallel.order.size(), serial.order.size());
      for (std::size_t i = 0; i < serial.order.size(); ++i) {
        const PrimitiveList::Ref a = serial.order[i], b = parallel.order[i];
        ASSERT_EQ(a.line, b.line);
        ASSERT_EQ(a.index, b.index);
        if (a.line) {
          const RasterLine &p = serial.lines[a.index], &q = parallel.lines[b.index];
          EXPECT_EQ(p.id, q.id) << i;
          EXPECT_EQ(p.draw, q.draw);
          expect_same_vertex(p.a, q.a);
          expect_same_vertex(p.b, q.b);
          expect_same_bounds(p.bounds, q.bounds);
        } else {
          const RasterTriangle &p = serial.triangles[a.index], &q = parallel.triangles[b.index];
          EXPECT_EQ(p.id, q.id) << i;
          EXPECT_EQ(p.draw, q.draw);
          EXPECT_EQ(p.area2, q.area2);
          EXPECT_EQ(p.owns_ties, q.owns_ties);
          for (int k = 0; k < 3; ++k) expect_same_vertex(p.v[k], q.v[k]);
          expect_same_bounds(p.bounds, q.bounds);
        }
        if (HasFailure()) return;
      }
    }
  }
}

// A vertex twin that fails on one vertex (a stand-in for any exception in
// a run): process_geometry rethrows it from its threads instead of leaving
// the others waiting at the barrier between vertices and triangles.
void failing_vert(const glm::dvec3& a, const DrawUniforms&, const TwinVariant&, ShadedVertex& out) {
  if (a.x == 1.0 && a.y == 1.0) throw std::runtime_error("vertex twin failed");
  out.clip = {a.x, a.y, a.z, 1.0};
}
const VertexTwin kFailingVert = {"failing.vert", failing_vert, 0};

TEST(CpuGeometry, AnExceptionInOneRunReachesTheCaller) {
  for (const int threads : {1, 2, 3}) {
    DrawState draw = near_plane_grid(false);
    draw.vertex = &kFailingVert;  // the grid's last vertex is (1, 1)
    PrimitiveList primitives;
    EXPECT_THROW(process_geometry(draw, 0, 40, 30, primitives, threads), std::runtime_error) << threads;
  }
  std::atomic<bool> stop{false};
  std::atomic<int> ran{0};
  EXPECT_THROW(run_on_threads(
                   4,
                   [&](int i) {
                     ++ran;
                     if (i == 2) throw std::runtime_error("worker 2");
                   },
                   &stop),
               std::runtime_error);
  EXPECT_EQ(ran, 4);  // every worker ran and was joined
  EXPECT_TRUE(stop);
}

TEST(CpuClip, HugeTriangleIsCutAtTheGuardBandAndStillCoversTheViewport) {
  DrawState draw;
  draw.vertex = &kClipVert;
  draw.fragment = &kVaryingFrag;
  draw.attributes = {{-1000.0, -1000.0, 0.0}, {3000.0, -1000.0, 0.0}, {-1000.0, 3000.0, 0.0}};
  draw.triangles = {{0, 1, 2}};
  Framebuffer fb = render(draw, 32, 32);
  EXPECT_GT(draw.vertices.size(), 3u);  // clipping made vertices
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) EXPECT_EQ(fb.color(x, y).a, 1.0f) << x << "," << y;
  }
}

TEST(CpuInterpolate, TiltedQuadIsPerspectiveCorrect) {
  // A quad in eye space from (-1, -1, -2) to (1, 1, -6): x runs along it
  // while depth changes, so the affine and the correct values differ.
  const glm::dmat4 projection = glm::perspective(glm::radians(60.0), 1.0, 0.5, 20.0);
  DrawState draw;
  draw.vertex = &kEyeVert;
  draw.fragment = &kVaryingFrag;
  draw.uniforms.mvp = projection;
  draw.attributes = {{-1.0, -1.0, -2.0}, {1.0, -1.0, -6.0}, {1.0, 1.0, -6.0}, {-1.0, 1.0, -2.0}};
  draw.triangles = {{0, 1, 2}, {0, 2, 3}};
  const int size = 64;
  const Framebuffer fb = render(draw, size, size);
  const double f = 1.0 / std::tan(glm::radians(30.0));
  int checked = 0;
  double worst_affine = 0.0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      if (fb.color(x, y).a != 1.0) continue;
      // The eye ray through the centre meets the plane z = -4 - 2 x.
      const double xd = (x + 0.5) * 2.0 / size - 1.0;
      const double dx = xd / f;  // ray (dx t, dy t, -t)
      const double t = 4.0 / (1.0 - 2.0 * dx);
      const double expected = dx * t;
      EXPECT_NEAR(fb.color(x, y).r, expected, 2e-3) << x << "," << y;
      // Where window x is linear: the affine value.
      const double x_left = (-1.0 * f / 2.0 + 1.0) * size / 2.0, x_right = (1.0 * f / 6.0 + 1.0) * size / 2.0;
      const double affine = -1.0 + 2.0 * ((x + 0.5) - x_left) / (x_right - x_left);
      worst_affine = std::max(worst_affine, std::abs(affine - expected));
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(worst_affine, 0.1);  // the test would see an affine interpolation
}

// Three layers of tiny triangles (cells of 2.7 pixels, each triangle with
// vertices of its own, so its varyings differ from its neighbours'), the
// second layer behind the first and the third in front, over one tile.
// Small triangles leave many blocks with one quad to shade: QuadPairs holds
// those and shades them two by two, and a later layer's block at a held
// quad's place must see that quad's depth first.
void colour_vert(const glm::dvec3& a, const DrawUniforms&, const TwinVariant&, ShadedVertex& out) {
  out.clip = {a.x, a.y, a.z, 1.0};
  out.varyings[0] = std::sin(97.0 * a.x + 13.0 * a.y);
  out.varyings[1] = std::cos(31.0 * a.y - 7.0 * a.x);
  out.varyings[2] = a.z;
}
glsl_quad::vec4 colour_frag(const QuadVaryings& v, const DrawUniforms&, const TwinVariant&, QuadTextures&) {
  return {v[0], v[1], v[2], broadcast(1.0)};
}
const VertexTwin kColourVert = {"colour.vert", colour_vert, 3};
const FragmentTwin kColourFrag = {"colour.frag", colour_frag, 0, 0, 0x7u};

DrawState layered_small_triangles() {
  DrawState draw;
  draw.vertex = &kColourVert;
  draw.fragment = &kColourFrag;
  std::uint32_t seed = 12345;
  auto jitter = [&] {  // in [-0.01, 0.01)
    seed = seed * 1664525u + 1013904223u;
    return (static_cast<double>(seed >> 8) / (1 << 24) - 0.5) * 0.02;
  };
  const int cells = 24;
  for (double z : {0.0, 0.4, -0.4}) {
    for (int j = 0; j < cells; ++j) {
      for (int i = 0; i < cells; ++i) {
        const double x0 = -1.0 + 2.0 * i / cells, x1 = -1.0 + 2.0 * (i + 1) / cells;
        const double y0 = -1.0 + 2.0 * j / cells, y1 = -1.0 + 2.0 * (j + 1) / cells;
        for (const auto& corners : {std::array<glm::dvec2, 3>{{{x0, y0}, {x1, y0}, {x1, y1}}},
                                    std::array<glm::dvec2, 3>{{{x0, y0}, {x1, y1}, {x0, y1}}}}) {
          const auto first = static_cast<std::uint32_t>(draw.attributes.size());
          for (const glm::dvec2& c : corners) draw.attributes.push_back({c.x + jitter(), c.y + jitter(), z + jitter()});
          draw.triangles.push_back({first, first + 1, first + 2});
        }
      }
    }
  }
  return draw;
}

TEST(CpuQuadPairs, PairedQuadsGiveWhatEachBlockAloneGives) {
  if (kQuads == 1) GTEST_SKIP() << "one quad per lane vector in this build (lanes.h): nothing is paired";
  DrawState draw = layered_small_triangles();
  PrimitiveList primitives;
  process_geometry(draw, 0, kTileSize, kTileSize, primitives);
  const std::vector<DrawState> draws = {draw};
  // The tile as render_tile shades it, and with every block shaded alone.
  auto shade_tile = [&](bool alone, std::size_t& paired) {
    TileTarget target;
    target.begin(OutputFormat::exr, 0, 0, kTileSize, kTileSize, glm::vec4(0.0f));
    QuadTextures textures;
    VaryingScratch varyings;
    QuadPairs pairs;
    for (const RasterTriangle& t : primitives.triangles) {
      for_each_quad(t, PixelRect{0, 0, kTileSize, kTileSize}, [&](const Quad& q) {
        pairs.shade(q, t, draws[0], target, textures, varyings);
        if (alone) pairs.flush(target, textures, varyings);
      });
    }
    pairs.flush(target, textures, varyings);
    paired = pairs.paired();
    return target;
  };
  std::size_t paired = 0, paired_alone = 0;
  const TileTarget together = shade_tile(false, paired), alone = shade_tile(true, paired_alone);
  EXPECT_GT(paired, 500u);
  EXPECT_EQ(paired_alone, 0u);
  Framebuffer fb(kTileSize, kTileSize, OutputFormat::exr, glm::dvec4(0.0), /*keep_depth=*/true);
  render_tiles(bin_primitives(primitives, kTileSize, kTileSize), primitives, draws, fb, 1);
  int front = 0;  // pixels of the third layer
  for (int y = 0; y < kTileSize; ++y) {
    for (int x = 0; x < kTileSize; ++x) {
      for (int c = 0; c < 4; ++c) {
        ASSERT_EQ(std::bit_cast<std::uint32_t>(together.color(x, y)[c]), std::bit_cast<std::uint32_t>(alone.color(x, y)[c]))
            << x << "," << y << " channel " << c;
        ASSERT_EQ(std::bit_cast<std::uint32_t>(fb.color(x, y)[c]), std::bit_cast<std::uint32_t>(alone.color(x, y)[c]))
            << x << "," << y << " channel " << c;
      }
      ASSERT_EQ(std::bit_cast<std::uint64_t>(together.depth(x, y)), std::bit_cast<std::uint64_t>(alone.depth(x, y)));
      front += std::abs(alone.color(x, y)[2] + 0.4f) < 0.02f;
    }
  }
  EXPECT_GT(front, 3000);  // the third layer covers nearly all
}

// An RGBA8 target stores byte k as the float k / 255.0f (what to_float()
// reads back), for every k, and rounds v * 255 to nearest.
TEST(CpuFramebuffer, Rgba8TargetStoresEveryByteAsItsFloat) {
  for (int k = 0; k < 256; ++k) {
    const float expected = static_cast<float>(k) / 255.0f;
    for (double v : {k / 255.0, (k - 0.49) / 255.0, (k + 0.49) / 255.0}) {
      if (v < 0.0 || v > 1.0) continue;
      const glm::vec4 c = stored_color(OutputFormat::png, glm::dvec4(v, v, v, v));
      EXPECT_EQ(std::bit_cast<std::uint32_t>(c.r), std::bit_cast<std::uint32_t>(expected)) << k << " " << v;
      EXPECT_EQ(std::bit_cast<std::uint32_t>(c.a), std::bit_cast<std::uint32_t>(expected)) << k << " " << v;
    }
  }
  const glm::vec4 edges = stored_color(OutputFormat::png, glm::dvec4(-1.0, 2.0, std::nan(""), 0.6 / 255.0));
  EXPECT_EQ(edges, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f / 255.0f));  // clamped, NaN to 0, rounded up
}

}  // namespace
}  // namespace sheen::cpu
