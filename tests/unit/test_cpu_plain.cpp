// The plain reference (harness/cpu/plain/) against the fast path
// (render_cpu, the goldens' renderer): the same bits on every golden scene,
// at the golden's size. One test per task (the scenes whose fragment shader
// is NN_*.frag), so ctest runs them side by side; together they cover every
// golden (PlainPath.CoversEveryGolden).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "cpu/cpu_renderer.h"
#include "cpu/plain/cube_map.h"
#include "cpu/plain/plain_renderer.h"
#include "cpu/plain/triangle_fragments.h"
#include "cpu/rasterizer.h"
#include "cpu/plain/texture_filter.h"
#include "cpu/texture_sampler.h"
#include "scene/scene_file.h"
#include "test_paths.h"

namespace sheen {
namespace {
namespace fs = std::filesystem;

// scenes/<name>.json of every golden/<name>.json (the sidecars; not the
// envelopes' images), grouped by the task of the scene's fragment shader.
std::map<std::string, std::vector<fs::path>> golden_scenes_by_task() {
  std::map<std::string, std::vector<fs::path>> tasks;
  const fs::path golden = fs::path(SHEEN_SOURCE_DIR) / "golden", scenes = fs::path(SHEEN_SOURCE_DIR) / "scenes";
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(golden)) {
    if (e.path().extension() != ".json") continue;
    fs::path scene = scenes / fs::relative(e.path(), golden);
    const Scene s = load_scene(scene);
    tasks[fs::path(s.fragment_shader).filename().string().substr(0, 2)].push_back(scene);
  }
  return tasks;
}

// The tasks, fixed here so that listing the tests reads no file
// (PlainPath.CoversEveryGolden checks that the goldens' tasks are these).
const std::vector<std::string> kTasks = {"00", "01", "02", "03", "04", "05", "06", "07", "08", "09"};

// Every pixel's float bits (the 8-bit values k / 255 of PNG scenes, the
// floats of EXR scenes).
void expect_same_bits(const ImageF& fast, const ImageF& plain, const fs::path& scene) {
  ASSERT_EQ(fast.width, plain.width) << scene;
  ASSERT_EQ(fast.height, plain.height) << scene;
  ASSERT_EQ(fast.pixels.size(), plain.pixels.size()) << scene;
  std::size_t differ = 0, first = 0;
  for (std::size_t i = 0; i < fast.pixels.size(); ++i) {
    if (std::memcmp(&fast.pixels[i], &plain.pixels[i], sizeof(float)) != 0 && differ++ == 0) first = i;
  }
  EXPECT_EQ(differ, 0u) << scene << ": " << differ << " channels differ, the first at pixel " << first / 4 << " ("
                        << fast.pixels[first] << " fast, " << plain.pixels[first] << " plain)";
}

class PlainPathTask : public ::testing::TestWithParam<std::string> {};

TEST_P(PlainPathTask, BitIdenticalToTheFastPathOnEveryGoldenScene) {
  const std::vector<fs::path> scenes = golden_scenes_by_task()[GetParam()];
  ASSERT_FALSE(scenes.empty());
  AssetLibrary assets;
  for (const fs::path& file : scenes) {
    const Scene scene = load_scene(file);
    expect_same_bits(render_cpu(scene, assets), render_plain(scene, assets), file);
  }
}

INSTANTIATE_TEST_SUITE_P(Goldens, PlainPathTask, ::testing::ValuesIn(kTasks),
                         [](const ::testing::TestParamInfo<std::string>& task) { return "task" + task.param; });

TEST(PlainPath, CoversEveryGolden) {
  std::size_t scenes = 0;
  for (const auto& [task, files] : golden_scenes_by_task()) scenes += files.size();
  EXPECT_EQ(scenes, 93u);  // scenes/tasks 10, suite 43, grading 40
  std::vector<std::string> tasks;
  for (const auto& [task, files] : golden_scenes_by_task()) tasks.push_back(task);
  EXPECT_EQ(tasks, kTasks);
}

// The envelope's texture models and a grading variant, on small pictures
// of the tasks that sample textures (a 2D map, the cube map, both).
TEST(PlainPath, BitIdenticalInEveryTextureModelAndAVariant) {
  AssetLibrary assets;
  for (const char* fragment : {"06_bump_lit.frag", "07_reflection.frag", "09_combo.frag"}) {
    Scene scene;
    scene.width = 96, scene.height = 64, scene.fragment_shader = fragment;
    for (TextureModel model : {TextureModel::filter_unorm8, TextureModel::lod_lower_bound,
                               TextureModel::lod_upper_bound}) {
      CpuRenderOptions options;
      options.texture_model = model;
      expect_same_bits(render_cpu(scene, assets, options), render_plain(scene, assets, options), fragment);
    }
    CpuRenderOptions variant;
    variant.variant.swap_uv = true;
    variant.variant.half_angle = cpu::HalfAngleMode::per_fragment;
    expect_same_bits(render_cpu(scene, assets, variant), render_plain(scene, assets, variant), fragment);
  }
}

// --- The plain rasteriser's coverage against the fast one's (rasterizer.h),
// on triangles whose corners sit on pixel centres and half-pixel edges
// (every tie case) and anywhere, in both windings.

constexpr int kSize = 24;

cpu::WindowVertex window_vertex(double x, double y) {
  cpu::WindowVertex v;
  v.x = std::llround(x * cpu::kSubpixel);
  v.y = std::llround(y * cpu::kSubpixel);
  v.inv_w = 1.0;
  return v;
}

std::vector<int> plain_hits(const cpu::RasterTriangle& t) {
  std::vector<int> hits(kSize * kSize, 0);
  cpu::plain::rasterize_triangle(t, kSize, kSize, [&](const cpu::plain::QuadFragments& q) {
    for (int f = 0; f < 4; ++f) {
      if (q.covered & (1u << f)) ++hits[(q.y + (f >> 1)) * kSize + q.x + (f & 1)];
    }
  });
  return hits;
}

std::vector<int> fast_hits(const cpu::RasterTriangle& t) {
  std::vector<int> hits(kSize * kSize, 0);
  cpu::for_each_quad(t, cpu::PixelRect{0, 0, kSize, kSize}, [&](const cpu::Quad& q) {
    for (int k = 0; k < cpu::kLanes; ++k) {
      if (q.mask & (1u << k)) ++hits[(q.y + cpu::lane_dy(k)) * kSize + q.x + cpu::lane_dx(k)];
    }
  });
  return hits;
}

TEST(PlainRaster, CoverageAndTiesEqualTheFastRasteriser) {
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> half_pixel(-4, 2 * kSize + 4);
  std::uniform_real_distribution<double> anywhere(-3.0, kSize + 3.0);
  int compared = 0;
  for (int n = 0; n < 2000; ++n) {
    std::array<cpu::WindowVertex, 3> v;
    for (cpu::WindowVertex& w : v) {
      w = n % 2 == 0 ? window_vertex(half_pixel(rng) / 2.0, half_pixel(rng) / 2.0)
                     : window_vertex(anywhere(rng), anywhere(rng));
    }
    const auto t = cpu::setup_triangle(v, {0, 1, 2}, kSize, kSize);
    if (!t) continue;
    ASSERT_EQ(plain_hits(*t), fast_hits(*t)) << "triangle " << n;
    ++compared;
  }
  EXPECT_GT(compared, 1500);
}

TEST(PlainRaster, SharedDiagonalThroughCentresIsCoveredOnce) {
  const auto lower = cpu::setup_triangle({window_vertex(0, 0), window_vertex(8, 0), window_vertex(8, 8)}, {0, 1, 2}, kSize, kSize);
  const auto upper = cpu::setup_triangle({window_vertex(8, 8), window_vertex(0, 8), window_vertex(0, 0)}, {0, 1, 2}, kSize, kSize);
  ASSERT_TRUE(lower && upper);
  const std::vector<int> a = plain_hits(*lower), b = plain_hits(*upper);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) EXPECT_EQ(a[y * kSize + x] + b[y * kSize + x], 1) << x << "," << y;
  }
}

// --- The plain sampler against the fast one's scalar functions
// (texture_sampler.h, which test_cpu_fast_paths.cpp ties to the lanes), on
// random, tied, far and non-finite inputs, in every model.

Image8 noise_image(int width, int height, int channels, std::mt19937& rng) {
  Image8 image(width, height, channels);
  for (std::uint8_t& p : image.pixels) p = static_cast<std::uint8_t>(rng() & 0xFF);
  return image;
}

MipChain noise_mips(int size, int channels, std::mt19937& rng) {
  MipChain mips;
  for (int s = size; s >= 1; s /= 2) mips.levels.push_back(noise_image(s, s, channels, rng));
  return mips;
}

constexpr TextureModel kModels[] = {TextureModel::exact, TextureModel::filter_unorm8, TextureModel::lod_lower_bound,
                                    TextureModel::lod_upper_bound};

bool same_bits(const glm::dvec4& a, const glm::dvec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(PlainSampler, TwoDimensionalLookupsEqualTheFastSampler) {
  std::mt19937 rng(81);
  std::uniform_real_distribution<double> coord(-3.0, 3.0), step(-0.2, 0.2);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  int compared = 0;
  for (int channels = 1; channels <= 4; ++channels) {
    const MipChain mips = noise_mips(16, channels, rng);
    for (int n = 0; n < 300; ++n) {
      glm::dvec2 st{coord(rng), coord(rng)}, dx{step(rng), step(rng)}, dy{step(rng), step(rng)};
      if (n % 5 == 1) st = {(std::floor(st.s * 16) + 0.5) / 16, std::floor(st.t * 16) / 16};  // centres, edges
      if (n % 5 == 2) st *= 1e6;                                                             // far tiles
      if (n % 5 == 3) dx *= 1e-3, dy = {0.0, 0.0};                                           // magnified, rho 0
      if (n == 4) st.s = nan;
      if (n == 9) dx.x = inf;
      if (n == 14) dy.y = nan;
      for (cpu::Wrap wrap : {cpu::Wrap::repeat, cpu::Wrap::clamp_to_edge}) {
        for (TextureModel model : kModels) {
          ASSERT_TRUE(same_bits(cpu::sample_2d(mips, wrap, st, dx, dy, model),
                                cpu::plain::texture_2d(mips, wrap, st, dx, dy, model)))
              << "n " << n << " channels " << channels;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 4 * 300 * 2 * 4);
}

TEST(PlainSampler, CubeLookupsEqualTheFastSampler) {
  std::mt19937 rng(17);
  CubeMips cube;
  for (MipChain& face : cube) face = noise_mips(8, 4, rng);
  std::uniform_real_distribution<double> component(-2.0, 2.0), step(-0.3, 0.3);
  std::vector<glm::dvec3> directions = {{1, 1, 0.5}, {-1, 1, 1}, {0.5, -1, -1}, {1, -1, 1}, {0.0, 0.0, 0.0},
                                        {-0.0, 0.0, 0.0}, {0.0, -0.0, 3.0}, {-0.0, 2.0, 2.0}};
  for (int n = 0; n < 500; ++n) directions.push_back({component(rng), component(rng), component(rng)});
  for (const glm::dvec3& d : directions) {
    const glm::dvec3 ddx{step(rng), step(rng), step(rng)}, ddy{step(rng), step(rng), step(rng)};
    for (TextureModel model : kModels) {
      ASSERT_TRUE(same_bits(cpu::sample_cube(cube, d, ddx, ddy, model), cpu::plain::texture_cube(cube, d, ddx, ddy, model)))
          << d.x << ", " << d.y << ", " << d.z;
    }
  }
}

}  // namespace
}  // namespace sheen
