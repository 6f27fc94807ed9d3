// FragmentTwin::varyings is what the raster reference interpolates: a twin
// must read nothing outside it, in any accepted variant. Each twin runs on
// random varyings twice, the second time with every varying outside its mask
// replaced, and must give the same bits.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <string>

#include "cpu/quad_textures.h"
#include "cpu/twins/twin_registry.h"
#include "cpu/twins/twins.h"
#include "cpu/twins/variant_space.h"
#include "grade/submission_files.h"
#include "scene/scene.h"
#include "scene/scene_frame.h"

namespace sheen::cpu {
namespace {

Image8 noise_level(int size, int channels, std::mt19937& rng) {
  Image8 image(size, size, channels);
  for (std::uint8_t& p : image.pixels) p = static_cast<std::uint8_t>(rng() & 0xFF);
  return image;
}

MipChain noise_chain(int channels, std::mt19937& rng) {
  MipChain chain;
  for (int size = 8; size >= 1; size /= 2) chain.levels.push_back(noise_level(size, channels, rng));
  return chain;
}

QuadVaryings random_varyings(std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-1.5, 1.5);
  QuadVaryings v{};
  for (Lanes& lanes : v) {
    for (int k = 0; k < kLanes; ++k) lanes[k] = value(rng);
  }
  return v;
}

bool same_bits(const glsl_quad::vec4& a, const glsl_quad::vec4& b) {
  for (int k = 0; k < kLanes; ++k) {
    for (const auto& [x, y] : {std::pair{a.x[k], b.x[k]}, {a.y[k], b.y[k]}, {a.z[k], b.z[k]}, {a.w[k], b.w[k]}}) {
      if (std::bit_cast<std::uint64_t>(x) != std::bit_cast<std::uint64_t>(y)) return false;
    }
  }
  return true;
}

TEST(CpuTwinVaryings, TwinsReadOnlyTheVaryingsTheyDeclare) {
  std::mt19937 rng(2024);
  const MipChain normal_map = noise_chain(3, rng), decal = noise_chain(4, rng);
  CubeMips cube;
  for (MipChain& face : cube) face = noise_chain(4, rng);
  BoundTextures textures;
  textures.unit2d[kNormalMapUnit] = &normal_map;
  textures.unit2d[kDecalUnit] = &decal;
  textures.cube = &cube;
  const SceneFrame frame = make_scene_frame(Scene{});
  DrawUniforms uniforms;
  uniforms.frame = &frame;

  const auto& files = fragment_file_names();
  int runs = 0;
  for (int task = 0; task < kTaskCount; ++task) {
    const FragmentTwin* twin = find_fragment_twin(files[task]);
    ASSERT_NE(twin, nullptr) << files[task];
    for (const TwinVariant& variant : task_variants(task)) {
      for (int n = 0; n < 8; ++n) {
        const QuadVaryings read = random_varyings(rng);
        QuadVaryings changed = random_varyings(rng);
        for (int i = 0; i < kMaxVaryings; ++i) {
          if (twin->varyings & (1u << i)) changed[i] = read[i];
        }
        QuadTextures t;
        t.bind(&textures);
        t.begin_quad(kAllLanes, twin->texture_calls);
        const glsl_quad::vec4 a = twin->run(read, uniforms, variant, t);
        t.end_quad();
        t.begin_quad(kAllLanes, twin->texture_calls);
        const glsl_quad::vec4 b = twin->run(changed, uniforms, variant, t);
        t.end_quad();
        ASSERT_TRUE(same_bits(a, b)) << files[task] << " variant " << variant_name(variant, task);
        ++runs;
      }
    }
  }
  EXPECT_GT(runs, 8 * 10 * 4);

  // The backdrop reads its direction only.
  EXPECT_EQ(kBackdropFrag.varyings, 0x7u);
  EXPECT_EQ(kBackdropVert.varying_count, 3);
}

}  // namespace
}  // namespace sheen::cpu
