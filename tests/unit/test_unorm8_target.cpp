// unorm8_target_colours against llvmpipe itself: grading renders each PNG
// scene once, to a float target, and derives the RGBA8 picture from it
// (grade/grade_task.cpp), so the two must agree to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "assets/asset_library.h"
#include "gl/gl_renderer.h"
#include "gl/unorm8_target.h"
#include "scene/scene_file.h"
#include "test_paths.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;

TEST(Unorm8Target, RoundsClampsAndZeroesNan) {
  ImageF image(4, 1, 1);
  image.pixels = {0.5f, -0.25f, 7.0f, std::nanf("")};
  const ImageF out = unorm8_target_colours(image);
  EXPECT_EQ(out.pixels[0], 128.0f / 255.0f);  // 127.5 rounds to even
  EXPECT_EQ(out.pixels[1], 0.0f);
  EXPECT_EQ(out.pixels[2], 1.0f);
  EXPECT_EQ(out.pixels[3], 0.0f);
}

// Every PNG grading scene, with the reference shaders and with submissions
// whose colours go past 1 (unnormalised_light) and are NaN (nan_output).
TEST(Unorm8Target, EqualsTheRgba8RenderOfEveryGradingScene) {
  const fs::path source = SHEEN_SOURCE_DIR;
  AssetLibrary assets;
  GlRenderer renderer(GpuSelection{}, assets);
  int compared = 0;
  for (const char* dir : {"glsl", "tests/submissions/unnormalised_light", "tests/submissions/nan_output"}) {
    for (const auto& entry : fs::directory_iterator(source / "scenes/grading")) {
      if (entry.path().extension() != ".json") continue;
      const Scene scene = load_scene(entry.path());
      if (scene.format != OutputFormat::png || scene.msaa_samples > 1) continue;
      const ShaderPair shaders = load_shader_pair(scene, source / dir);
      Scene float_scene = scene;
      float_scene.format = OutputFormat::exr;
      const ImageF derived = unorm8_target_colours(renderer.render(float_scene, shaders).image);
      const ImageF rgba8 = renderer.render(scene, shaders).image;
      ASSERT_EQ(derived.pixels, rgba8.pixels) << dir << " " << scene.name;
      ++compared;
    }
  }
  EXPECT_GT(compared, 3 * 30);
}

}  // namespace
}  // namespace sheen
