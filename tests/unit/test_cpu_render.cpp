// render_cpu end to end on small scenes (harness/cpu/cpu_renderer.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "cpu/cpu_renderer.h"
#include "cpu/tolerance_envelope.h"
#include "util/error.h"

namespace sheen {
namespace {

CpuRenderOptions with_threads(int threads) {
  CpuRenderOptions options;
  options.threads = threads;
  return options;
}


Scene small_scene(const std::string& fragment_shader) {
  Scene scene;
  scene.width = 160;
  scene.height = 120;
  scene.fragment_shader = fragment_shader;
  return scene;
}

bool is_red(const ImageF& image, int x, int y) {
  return image.at(x, y, 0) == 1.0f && image.at(x, y, 1) == 0.0f && image.at(x, y, 2) == 0.0f &&
         image.at(x, y, 3) == 1.0f;
}

TEST(CpuRender, DefaultSceneIsARedTorusOnTheBackdrop) {
  AssetLibrary assets;
  const ImageF image = render_cpu(small_scene("00_red.frag"), assets);
  ASSERT_EQ(image.width, 160);
  ASSERT_EQ(image.height, 120);
  ASSERT_EQ(image.channels, 4);
  // The ring (R = 1.5 at distance 5, 80 degree field of view) is ~21 px above
  // the centre; the centre is the hole, where the backdrop shows.
  EXPECT_TRUE(is_red(image, 80, 39));
  EXPECT_TRUE(is_red(image, 80, 120 - 1 - 39));
  EXPECT_FALSE(is_red(image, 80, 60));
  int red = 0;
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) {
      red += is_red(image, x, y) ? 1 : 0;
      EXPECT_EQ(image.at(x, y, 3), 1.0f) << x << "," << y;  // the backdrop covers the clear colour
    }
  }
  EXPECT_GT(red, 2000);
  EXPECT_LT(red, 8000);
}

TEST(CpuRender, WithoutBackdropTheClearColourShowsAndNoTextureIsBuilt) {
  AssetLibrary assets;
  Scene scene = small_scene("00_red.frag");
  scene.backdrop = false;
  scene.light.marker = false;
  scene.background_color = {0.2, 0.4, 0.6};
  const ImageF image = render_cpu(scene, assets);
  EXPECT_EQ(assets.builds(), 0);
  EXPECT_TRUE(is_red(image, 80, 39));
  // PNG scenes are quantised like RGBA8: 0.4 * 255 = 102 exactly, alpha 0.
  EXPECT_EQ(image.at(0, 0, 0), 51.0f / 255.0f);
  EXPECT_EQ(image.at(0, 0, 1), 102.0f / 255.0f);
  EXPECT_EQ(image.at(0, 0, 2), 153.0f / 255.0f);
  EXPECT_EQ(image.at(0, 0, 3), 0.0f);
}

TEST(CpuRender, SolidDecalCoversTheTorusExactly) {
  AssetLibrary assets;
  Scene scene = small_scene("01_decal.frag");
  scene.decal = "solid_green";
  scene.backdrop = false;
  const ImageF image = render_cpu(scene, assets);
  EXPECT_EQ(image.at(80, 39, 0), 0.0f);
  EXPECT_EQ(image.at(80, 39, 1), 1.0f);
  EXPECT_EQ(image.at(80, 39, 2), 0.0f);
}

TEST(CpuRender, TexturedDecalVariesOverTheTorus) {
  AssetLibrary assets;
  const ImageF image = render_cpu(small_scene("01_decal.frag"), assets);
  std::set<int> colours;
  for (int x = 40; x < 120; ++x) {
    colours.insert(static_cast<int>(std::lround(image.at(x, 36, 0) * 255.0f)) * 65536 +
                   static_cast<int>(std::lround(image.at(x, 36, 1) * 255.0f)) * 256 +
                   static_cast<int>(std::lround(image.at(x, 36, 2) * 255.0f)));
  }
  EXPECT_GT(colours.size(), 5u);
  EXPECT_FALSE(is_red(image, 80, 39));
}

void expect_identical(const ImageF& a, const ImageF& b) {
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != b.pixels[i] ? 1 : 0;
  EXPECT_EQ(differing, 0u);
}

TEST(CpuRender, OutputDoesNotDependOnTheThreadCount) {
  AssetLibrary assets;
  Scene scene = small_scene("09_combo.frag");
  scene.format = OutputFormat::exr;  // unquantised: any difference shows
  const ImageF one = render_cpu(scene, assets, with_threads(1));
  expect_identical(one, render_cpu(scene, assets, with_threads(2)));
  expect_identical(one, render_cpu(scene, assets, with_threads(5)));
}

TEST(CpuRender, SameSceneTwiceGivesTheSameBits) {
  AssetLibrary assets;
  Scene scene = small_scene("06_bump_lit.frag");
  scene.format = OutputFormat::exr;
  const ImageF first = render_cpu(scene, assets);
  expect_identical(first, render_cpu(scene, assets));
  EXPECT_EQ(content_hash(first), content_hash(render_cpu(scene, assets, with_threads(3))));
}

TEST(CpuRender, EveryTaskShaderHasATwin) {
  AssetLibrary assets;
  for (const char* frag : {"00_red.frag", "01_decal.frag", "02_diffuse.frag", "03_bump_diffuse.frag",
                           "04_specular.frag", "05_diffspec.frag", "06_bump_lit.frag", "07_reflection.frag",
                           "08_bump_reflection.frag", "09_combo.frag"}) {
    Scene scene = small_scene(std::string("glsl/") + frag);
    scene.width = 32;
    scene.height = 24;
    EXPECT_NO_THROW(render_cpu(scene, assets)) << frag;
  }
}

TEST(CpuRender, UnknownShaderIsAnInputError) {
  AssetLibrary assets;
  try {
    render_cpu(small_scene("10_mine.frag"), assets);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("10_mine.frag"), std::string::npos);
  }
}

TEST(CpuRender, WireframeDrawsTheTorusEdgesOnly) {
  AssetLibrary assets;
  Scene scene = small_scene("00_red.frag");
  scene.backdrop = false;
  scene.light.marker = false;
  scene.steps_u = 16;  // a coarse grid: the edges leave most of the surface open
  scene.steps_v = 8;
  const ImageF filled = render_cpu(scene, assets);
  scene.wireframe = true;
  const ImageF wire = render_cpu(scene, assets);
  int red_filled = 0, red_wire = 0, red_outside_fill = 0, holes = 0;
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) {
      red_filled += is_red(filled, x, y) ? 1 : 0;
      red_wire += is_red(wire, x, y) ? 1 : 0;
      red_outside_fill += is_red(wire, x, y) && !is_red(filled, x, y) ? 1 : 0;
      holes += is_red(filled, x, y) && !is_red(wire, x, y) ? 1 : 0;
    }
  }
  EXPECT_GT(red_wire, red_filled / 10);
  EXPECT_GT(holes, red_filled / 5);
  // Diamond-exit pixels of silhouette edges may lie just outside the fill.
  EXPECT_LT(red_outside_fill, red_filled / 10);
  EXPECT_FALSE(is_red(wire, 80, 60));           // the hole
}

// The tolerance envelope (harness/cpu/tolerance_envelope.h).
TEST(CpuEnvelope, IsTheDilatedMaximumOverVariantsAndColourChannels) {
  const ImageF exact(6, 5, 4, 0.5f);
  ImageF v1 = exact, v2 = exact, v3 = exact;
  v1.at(3, 2, 1) = 0.6f;  // 0.1 at (3,2)
  v2.at(0, 0, 0) = 0.45f;  // 0.05 at (0,0)
  v3.at(5, 4, 3) = 0.0f;  // alpha: not a colour channel
  const ImageF e = envelope_of(exact, {v1, v2, v3});
  ASSERT_EQ(e.channels, 1);
  ASSERT_EQ(e.width, 6);
  ASSERT_EQ(e.height, 5);
  EXPECT_FLOAT_EQ(e.at(3, 2), 0.1f);
  EXPECT_FLOAT_EQ(e.at(2, 1), 0.1f);  // 3x3 neighbourhood
  EXPECT_FLOAT_EQ(e.at(4, 3), 0.1f);
  EXPECT_FLOAT_EQ(e.at(1, 1), 0.05f);  // (0,0) is its neighbour, (3,2) is not
  EXPECT_FLOAT_EQ(e.at(5, 0), 0.0f);
  EXPECT_FLOAT_EQ(e.at(5, 4), 0.0f);
  EXPECT_THROW(envelope_of(exact, {ImageF(6, 4, 4, 0.5f)}), std::invalid_argument);
}

TEST(CpuEnvelope, UntexturedSceneHasAZeroEnvelope) {
  AssetLibrary assets;
  Scene scene = small_scene("02_diffuse.frag");
  scene.backdrop = false;
  const ImageF e = render_tolerance_envelope(scene, assets);
  ASSERT_EQ(e.width, 160);
  ASSERT_EQ(e.height, 120);
  for (float v : e.pixels) ASSERT_EQ(v, 0.0f);
}

TEST(CpuEnvelope, TexturedSceneVariesOnlyWhereTexturesAre) {
  AssetLibrary assets;
  const Scene scene = small_scene("01_decal.frag");
  const ImageF e = render_tolerance_envelope(scene, assets, with_threads(2));
  int nonzero = 0;
  float top = 0.0f;
  for (float v : e.pixels) {
    nonzero += v > 0.0f ? 1 : 0;
    top = std::max(top, v);
  }
  EXPECT_GT(nonzero, 0);
  EXPECT_LT(nonzero, 160 * 120);
  EXPECT_LE(top, 1.0f);
  // Deterministic: the same envelope again, whatever the thread count.
  EXPECT_EQ(render_tolerance_envelope(scene, assets, with_threads(1)).pixels, e.pixels);
}

}  // namespace
}  // namespace sheen
