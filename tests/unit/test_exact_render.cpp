// The exact renderer (harness/exact/): ray-torus intersection and
// render_exact end to end on small scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "cpu/cpu_renderer.h"
#include "exact/exact_renderer.h"
#include "exact/ray_shapes.h"
#include "exact/ray_torus.h"
#include "scene/scene_file.h"
#include "util/error.h"
#include "test_paths.h"

namespace sheen {
namespace {

using exact::intersect_torus;
using glm::dvec3;

constexpr double kInf = 1e300;

// (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2), relative to its scale (R + r)^4.
double implicit_relative(const dvec3& p, double R, double r) {
  const double a = glm::dot(p, p) + R * R - r * r;
  return (a * a - 4.0 * R * R * (p.x * p.x + p.y * p.y)) / std::pow(R + r, 4);
}

dvec3 torus_point(const glm::dvec2& uv, double R, double r) {
  const double phi = 2.0 * std::numbers::pi * uv.x, theta = 2.0 * std::numbers::pi * uv.y;
  return {(R + r * std::cos(theta)) * std::cos(phi), (R + r * std::cos(theta)) * std::sin(phi), r * std::sin(theta)};
}

void expect_hit(const dvec3& o, const dvec3& d, double R, double r, double t, bool inner = false) {
  const auto hit = intersect_torus(o, d, R, r, 0.0, kInf);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, t, 1e-12 * std::abs(t));
  EXPECT_EQ(hit->inner, inner);
  EXPECT_LT(std::abs(implicit_relative(hit->point, R, r)), 1e-12);
  // (u, v) maps back onto the hit point.
  const dvec3 back = torus_point(exact::torus_parameters(*hit, R), R, r);
  EXPECT_LT(glm::length(back - hit->point), 1e-12 * (R + r));
}

TEST(ExactRayTorus, AxisRaysHitTheEquators) {
  expect_hit({5, 0, 0}, {-1, 0, 0}, 1.5, 0.5, 3.0);        // outer equator x = 2
  expect_hit({0, 0, 0}, {0, 1, 0}, 1.5, 0.5, 1.0);         // from the centre: inner equator
  expect_hit({1.5, 0, 5}, {0, 0, -2}, 1.5, 0.5, 2.25);     // top of the tube; t in direction units
  expect_hit({0, -7, 0}, {0, 1, 0}, 1.5, 0.5, 5.0);
}

TEST(ExactRayTorus, RaysThroughTheHoleMiss) {
  EXPECT_FALSE(intersect_torus({0, 0, 5}, {0, 0, -1}, 1.5, 0.5, 0.0, kInf));
  EXPECT_FALSE(intersect_torus({0.9, 0.3, 5}, {0.01, 0, -1}, 1.5, 0.5, 0.0, kInf));
  EXPECT_FALSE(intersect_torus({0, 0, 5}, {0, 0, 1}, 1.5, 0.5, 0.0, kInf));  // pointing away
  EXPECT_FALSE(intersect_torus({5, 0, 0}, {-1, 0, 0}, 1.5, 0.5, 0.0, 2.9));  // hit beyond t_max
}

TEST(ExactRayTorus, TangentRaysTouchOrMiss) {
  // The plane z = r touches the tube along the circle rho = R: first at x = -1.5.
  const auto touch = intersect_torus({-5, 0, 0.5}, {1, 0, 0}, 1.5, 0.5, 0.0, kInf);
  ASSERT_TRUE(touch.has_value());
  EXPECT_NEAR(touch->t, 3.5, 1e-3);
  EXPECT_NEAR(touch->point.z, 0.5, 1e-9);
  EXPECT_FALSE(intersect_torus({-5, 0, 0.5 + 1e-5}, {1, 0, 0}, 1.5, 0.5, 0.0, kInf));
  // Tangent to the outer equator from outside, then clear of it.
  EXPECT_TRUE(intersect_torus({2.0, -5, 0}, {0, 1, 0}, 1.5, 0.5, 0.0, kInf));
  EXPECT_FALSE(intersect_torus({2.0 + 1e-5, -5, 0}, {0, 1, 0}, 1.5, 0.5, 0.0, kInf));
}

TEST(ExactRayTorus, HornAndSpindleTori) {
  expect_hit({-5, 0, 0}, {1, 0, 0}, 1.0, 1.0, 3.0);              // horn: outer equator
  expect_hit({0.05, 0, 5}, {0, 0, -1}, 1.0, 1.0, 5.0 - std::sqrt(0.05 * (2.0 - 0.05)));  // next to the cusp
  // Exactly through the cusp the ray converges like a double root (docs/reference.md).
  const auto cusp = intersect_torus({0, 0, 5}, {0, 0, -1}, 1.0, 1.0, 0.0, kInf);
  ASSERT_TRUE(cusp.has_value());
  EXPECT_NEAR(cusp->t, 5.0, 1e-3);
  expect_hit({5, 0, 0}, {-1, 0, 0}, 0.5, 1.0, 3.5);             // spindle from outside
  expect_hit({0, 0, 5}, {0, 0, -1}, 0.5, 1.0, 5.0 - std::sqrt(0.75));  // spindle: top of the apple
  // From the centre, inside the lemon: its wall at rho = r - R = 0.5.
  expect_hit({0, 0, 0}, {1, 0, 0}, 0.5, 1.0, 0.5, true);
  expect_hit({0, 0, 0}, {0.6, 0, 0.8}, 0.5, 1.0, (std::sqrt(3.36) - 0.6) / 2.0, true);
  // Up the axis both sheets meet the ray at once (the apple and lemon share
  // their poles): the hit is there, whichever sheet reports it.
  const auto pole = intersect_torus({0, 0, 0}, {0, 0, 1}, 0.5, 1.0, 0.0, kInf);
  ASSERT_TRUE(pole.has_value());
  EXPECT_NEAR(pole->t, std::sqrt(0.75), 1e-12);
}

TEST(ExactRayTorus, ScaledAndFarAwayProblemsGiveScaledAnswers) {
  for (double k : {1e-4, 1e4}) {
    expect_hit({5 * k, 0, 0}, {-1, 0, 0}, 1.5 * k, 0.5 * k, 3.0 * k);
    expect_hit({1.5 * k, 0, 5 * k}, {0, 0, -1}, 1.5 * k, 0.5 * k, 4.5 * k);
    EXPECT_FALSE(intersect_torus({0, 0, 5 * k}, {0, 0, -1}, 1.5 * k, 0.5 * k, 0.0, kInf));
  }
  expect_hit({1e4, 0, 0}, {-1, 0, 0}, 1.5, 0.5, 1e4 - 2.0);
  const auto tiny_tube = intersect_torus({1.5, 0, 5}, {0, 0, -1}, 1.5, 1e-6, 0.0, kInf);
  ASSERT_TRUE(tiny_tube.has_value());
  EXPECT_NEAR(tiny_tube->t, 5.0 - 1e-6, 1e-15);
}

// Deterministic pseudo-random rays: every hit lies on the surface, and no
// sign change of the implicit function comes before it (a dense scan).
TEST(ExactRayTorus, HitsAreOnTheSurfaceAndFirst) {
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0 * 2.0 - 1.0;
  };
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const double R = 1.0, r = 0.2 + 1.2 * (0.5 + 0.5 * next());  // thin, horn and spindle
    const dvec3 o = dvec3(next(), next(), next()) * 4.0;
    const dvec3 d = dvec3(next(), next(), next()) * 0.7 - o * 0.25;
    const auto hit = intersect_torus(o, d, R, r, 0.0, kInf);
    const double end = hit ? hit->t : 20.0;
    const double f0 = implicit_relative(o, R, r);
    for (int k = 1; k < 2000; ++k) {
      const double t = end * k / 2000.0;
      ASSERT_EQ(std::signbit(implicit_relative(o + t * d, R, r)), std::signbit(f0)) << i << " at " << t;
    }
    if (!hit) continue;
    ++hits;
    EXPECT_LT(std::abs(implicit_relative(hit->point, R, r)), 1e-12) << i;
  }
  EXPECT_GT(hits, 50);
}

TEST(ExactRayShapes, SphereAndBox) {
  EXPECT_NEAR(*exact::intersect_sphere({0, 0, 5}, {0, 0, -1}, {0, 0, 0}, 1.0, 0.0, kInf), 4.0, 1e-15);
  EXPECT_NEAR(*exact::intersect_sphere({0, 0, 0}, {0, 0, -2}, {0, 0, 0}, 1.0, 0.0, kInf), 0.5, 1e-15);
  EXPECT_FALSE(exact::intersect_sphere({0, 2, 5}, {0, 0, -1}, {0, 0, 0}, 1.0, 0.0, kInf));
  const auto inside = exact::intersect_box_surface({1, 2, 3}, {0, 0, -1}, dvec3(-10), dvec3(10), 0.1, 100.0);
  ASSERT_TRUE(inside.has_value());
  EXPECT_EQ(inside->axis, 2);
  EXPECT_EQ(inside->plane, -10.0);
  EXPECT_NEAR(inside->t, 13.0, 1e-12);
  const auto outside = exact::intersect_box_surface({0, 0, 30}, {0, 0, -1}, dvec3(-10), dvec3(10), 0.1, 100.0);
  ASSERT_TRUE(outside.has_value());
  EXPECT_NEAR(outside->t, 20.0, 1e-12);
  EXPECT_FALSE(exact::intersect_box_surface({0, 20, 30}, {0, 0, -1}, dvec3(-10), dvec3(10), 0.1, 100.0));
}

// ---- render_exact ----

Scene task_scene(const std::string& name, int width, int height) {
  Scene scene = load_scene(std::filesystem::path(SHEEN_SOURCE_DIR) / "scenes/tasks" / (name + ".json"));
  scene.width = width;
  scene.height = height;
  scene.format = OutputFormat::exr;
  return scene;
}

double rmse(const ImageF& a, const ImageF& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::pow(double(a.pixels[i]) - b.pixels[i], 2);
  return std::sqrt(sum / static_cast<double>(a.pixels.size()));
}

bool all_finite(const ImageF& image) {
  for (float v : image.pixels) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

class ExactRenderTask : public ::testing::TestWithParam<const char*> {};

// The exact picture of each task is close to the tessellated raster reference:
// they differ only along silhouettes (the 80 x 40 grid's polygon, supersampling)
// and by interpolation inside.
TEST_P(ExactRenderTask, IsFiniteAndCloseToTheRasterReference) {
  AssetLibrary assets;
  const Scene scene = task_scene(GetParam(), 96, 64);
  ExactRenderOptions options;
  options.samples_per_axis = 2;
  const ImageF exact = render_exact(scene, assets, options);
  ASSERT_EQ(exact.width, 96);
  ASSERT_EQ(exact.height, 64);
  ASSERT_EQ(exact.channels, 4);
  EXPECT_TRUE(all_finite(exact));
  const ImageF raster = render_cpu(scene, assets);
  EXPECT_LT(rmse(exact, raster), 0.04) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Tasks, ExactRenderTask,
                         ::testing::Values("00_red", "01_decal", "02_diffuse", "03_bump_diffuse", "04_specular",
                                           "05_diffspec", "06_bump_lit", "07_reflection", "08_bump_reflection",
                                           "09_combo"));

TEST(ExactRender, OutputDoesNotDependOnTheThreadCount) {
  AssetLibrary assets;
  const Scene scene = task_scene("09_combo", 40, 30);
  ExactRenderOptions options;
  options.samples_per_axis = 2;
  options.threads = 1;
  const ImageF one = render_exact(scene, assets, options);
  options.threads = 2;
  const ImageF two = render_exact(scene, assets, options);
  EXPECT_EQ(content_hash(one), content_hash(two));
  options.threads = 3;
  EXPECT_EQ(content_hash(one), content_hash(render_exact(scene, assets, options)));
}

TEST(ExactRender, OnePixelImage) {
  AssetLibrary assets;
  const ImageF image = render_exact(task_scene("06_bump_lit", 1, 1), assets);
  ASSERT_EQ(image.pixels.size(), 4u);
  EXPECT_TRUE(all_finite(image));
  EXPECT_EQ(image.at(0, 0, 3), 1.0f);  // the centre ray meets the backdrop (through the hole)
}

TEST(ExactRender, RedTorusCoversItsRingAndPngScenesAreClamped) {
  AssetLibrary assets;
  Scene scene;  // the default: 00_red, 640 x 480 scaled down
  scene.width = 160;
  scene.height = 120;
  scene.backdrop = false;
  scene.light.marker = false;
  ExactRenderOptions options;
  options.samples_per_axis = 1;
  const ImageF image = render_exact(scene, assets, options);
  EXPECT_EQ(image.at(80, 39, 0), 1.0f);  // on the ring (as test_cpu_render.cpp)
  EXPECT_EQ(image.at(80, 39, 1), 0.0f);
  EXPECT_FLOAT_EQ(image.at(80, 60, 0), 0.1f);  // the hole: clear colour, alpha 0
  EXPECT_EQ(image.at(80, 60, 3), 0.0f);
}

TEST(ExactRender, RejectsBadOptions) {
  AssetLibrary assets;
  Scene scene;
  scene.width = 4;
  scene.height = 4;
  ExactRenderOptions options;
  options.samples_per_axis = 0;
  EXPECT_THROW(render_exact(scene, assets, options), Error);
  options.samples_per_axis = 1;
  scene.fragment_shader = "no_such.frag";
  EXPECT_THROW(render_exact(scene, assets, options), Error);
}

TEST(ExactRender, CommandLineWritesTheSidecar) {
  const std::filesystem::path dir = std::filesystem::path(SHEEN_TEST_TMP) / "exact_cli";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string command = std::string(SHEEN_BINARY) + " render --renderer exact --samples 1 --set image.width=24" +
                              " --set image.height=16 -o " + (dir / "e.png").string() + " >" +
                              (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "e.png"));
  std::ifstream in(dir / "e.png.json");
  const nlohmann::json meta = nlohmann::json::parse(in);
  EXPECT_EQ(meta["renderer"], "exact");
  EXPECT_EQ(meta["samples_per_axis"], 1);
  EXPECT_EQ(meta["scene"]["width"], 24);
}


// Looking straight at u = v = 0 (the +x point of the outer equator), where
// the 2D texture coordinates jump by (6, 2) between neighbouring samples.
Scene seam_scene() {
  Scene scene;
  scene.fragment_shader = "01_decal.frag";
  scene.decal = "brick";
  scene.width = 64;
  scene.height = 48;
  scene.format = OutputFormat::exr;
  scene.camera.eye = {2.8, 0.0, 0.0};  // the tube fills the middle rows
  scene.camera.up = {0.0, 0.0, 1.0};
  scene.light.marker = false;
  return scene;
}

double max_difference(const ImageF& a, const ImageF& b, int x0, int y0, int size) {
  double worst = 0.0;
  for (int y = y0; y < y0 + size; ++y) {
    for (int x = x0; x < x0 + size; ++x) {
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(a.at(x, y, c)) - b.at(x, y, c)));
    }
  }
  return worst;
}

TEST(ExactRender, SeamsKeepTheLevelOfDetailOfTheRasterReference) {
  AssetLibrary assets;
  const Scene scene = seam_scene();
  ExactRenderOptions options;
  options.samples_per_axis = 1;
  const ImageF exact = render_exact(scene, assets, options);
  const ImageF raster = render_cpu(scene, assets);
  EXPECT_LT(max_difference(exact, raster, 20, 16, 16), 0.05);
  // The level of detail does not depend on the derivative step (to O(h)).
  options.derivative_step = 1.0 / 8.0;
  EXPECT_LT(max_difference(exact, render_exact(scene, assets, options), 20, 16, 16), 0.02);
}

}  // namespace
}  // namespace sheen
