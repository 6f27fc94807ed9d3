// The GPU path on llvmpipe: resource skipping, the GL error path, and real
// properties of every task scene's picture.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "gl/gl_renderer.h"
#include "image/image_io.h"
#include "scene/scene_file.h"
#include "scene/scene_frame.h"
#include "test_paths.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = SHEEN_SOURCE_DIR;
const fs::path kGlsl = kSource / "glsl";

fs::path test_dir(const std::string& name) {
  fs::path dir = fs::path(SHEEN_TEST_TMP) / ("gl_render_" + name);
  fs::create_directories(dir);
  return dir;
}

Scene task_scene(const std::string& name, std::vector<SceneOverride> overrides = {}) {
  return load_scene(kSource / "scenes/tasks" / (name + ".json"), overrides);
}

// Plain torus pictures: no marker, no backdrop, a black clear colour.
std::vector<SceneOverride> bare() {
  return {{"light.marker", "false"}, {"background", "[0,0,0]"}};
}

glm::vec3 rgb(const ImageF& image, int x, int y) {
  return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

bool is_black(const ImageF& image, int x, int y) { return rgb(image, x, y) == glm::vec3(0.0f); }

// Window position (x right, y down from the top row) of an object-space point.
glm::dvec2 project(const SceneFrame& f, const Scene& s, const glm::dvec3& p) {
  glm::dvec4 c = f.model_view_projection * glm::dvec4(p, 1.0);
  glm::dvec3 ndc = glm::dvec3(c) / c.w;
  return {(ndc.x + 1.0) * 0.5 * s.width, (1.0 - ndc.y) * 0.5 * s.height};
}

glm::dvec3 torus_point(const Scene& s, double u, double v) {
  const double phi = 2 * std::numbers::pi * u, theta = 2 * std::numbers::pi * v;
  return {(s.major_radius + s.minor_radius * std::cos(theta)) * std::cos(phi),
          (s.major_radius + s.minor_radius * std::cos(theta)) * std::sin(phi), s.minor_radius * std::sin(theta)};
}

class GlRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    assets_ = new AssetLibrary();
    renderer_ = new GlRenderer(GpuSelection{}, *assets_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete assets_;
  }
  static GlRenderOutput render(const Scene& scene) { return renderer_->render(scene, load_shader_pair(scene, kGlsl)); }
  static AssetLibrary* assets_;
  static GlRenderer* renderer_;
};
AssetLibrary* GlRender::assets_ = nullptr;
GlRenderer* GlRender::renderer_ = nullptr;

TEST_F(GlRender, RecordsDriverStrings) {
  const DriverInfo& d = renderer_->driver();
  EXPECT_FALSE(d.vendor.empty());
  EXPECT_FALSE(d.renderer.empty());
  EXPECT_NE(d.version.find("Compatibility"), std::string::npos) << d.version;
  EXPECT_EQ(d.egl_platform, "surfaceless");
}

// Task 0 covers the projected torus and is pure red wherever it does.
TEST_F(GlRender, RedTorusCoversTheProjectedTorusAndIsPureRed) {
  Scene scene = task_scene("00_red", bare());
  ImageF image = render(scene).image;
  int red = 0;
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      if (is_black(image, x, y)) continue;
      ASSERT_EQ(rgb(image, x, y), glm::vec3(1, 0, 0)) << "pixel " << x << "," << y;
      ++red;
    }
  }
  // Every projected surface point lands on (or within a pixel of) red.
  const SceneFrame f = make_scene_frame(scene);
  int on_screen = 0;
  for (int i = 0; i < 400; ++i) {
    for (int j = 0; j < 100; ++j) {
      glm::dvec2 w = project(f, scene, torus_point(scene, i / 400.0, j / 100.0));
      const int x = static_cast<int>(w.x), y = static_cast<int>(w.y);
      if (x < 1 || y < 1 || x >= scene.width - 1 || y >= scene.height - 1) continue;
      ++on_screen;
      bool near_red = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) near_red = near_red || !is_black(image, x + dx, y + dy);
      ASSERT_TRUE(near_red) << "torus point (" << i / 400.0 << "," << j / 100.0 << ") at " << x << "," << y;
    }
  }
  EXPECT_GT(on_screen, 30000);
  EXPECT_GT(red, scene.width * scene.height / 20);
  EXPECT_LT(red, scene.width * scene.height * 9 / 10);
}

TEST_F(GlRender, BackdropFillsEveryPixelTheTorusLeaves) {
  Scene scene = task_scene("00_red", {{"light.marker", "false"}, {"background", "[1,0,1]"}});
  ASSERT_FALSE(scene.backdrop);  // a colour turns the backdrop off
  scene.backdrop = true;
  ImageF image = render(scene).image;
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) ASSERT_NE(rgb(image, x, y), glm::vec3(1, 0, 1)) << x << "," << y;
}

// A decal of 4 x 4 flat cells: at the centre of cell (i, j) of each tile the
// picture shows that cell's colour, so the tiling is 6 around and 2 across.
TEST_F(GlRender, DecalTilesSixAroundAndTwoAcross) {
  const fs::path dir = test_dir("decal_tiles");
  Image8 cells(256, 256, 4);
  auto cell_colour = [](int i, int j) { return glm::ivec3(40 + 60 * i, 40 + 60 * j, 200 - 40 * ((i + j) % 4)); };
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      glm::ivec3 c = cell_colour(x / 64, y / 64);
      for (int k = 0; k < 3; ++k) cells.at(x, y, k) = static_cast<std::uint8_t>(c[k]);
      cells.at(x, y, 3) = 255;
    }
  write_png(dir / "cells.png", cells);

  for (double eye_z : {5.0, -5.0}) {  // from above: tile row 0 of v; from below: row 1
    std::vector<SceneOverride> o = bare();
    o.push_back({"shaders.fragment", "01_decal.frag"});
    o.push_back({"textures.decal", (dir / "cells.png").string()});
    o.push_back({"camera.eye", fmt::format("[0, 0.001, {}]", eye_z)});
    o.push_back({"image.width", "640"});
    o.push_back({"image.height", "640"});
    Scene scene = default_scene(o);
    ImageF image = render(scene).image;
    const SceneFrame f = make_scene_frame(scene);
    const int m = eye_z > 0 ? 0 : 1;
    int checked = 0;
    for (int k = 1; k <= 6; ++k)
      for (int i = 0; i < 4; ++i)
        for (int j = 1; j <= 2; ++j) {
          const double s = (i + 0.5) / 4.0, t = (j + 0.5) / 4.0;
          const double u = (k - s) / 6.0;    // s = -6u (mod 1)
          const double v = (t + m) / 2.0;    // t = 2v (mod 1)
          glm::dvec2 w = project(f, scene, torus_point(scene, u, v));
          glm::vec3 got = rgb(image, static_cast<int>(w.x), static_cast<int>(w.y)) * 255.0f;
          glm::vec3 want = glm::vec3(cell_colour(i, j));
          EXPECT_LT(glm::length(got - want), 6.0f) << "tile " << k << " cell " << i << "," << j << " eye z " << eye_z;
          ++checked;
        }
    EXPECT_EQ(checked, 48);
  }
}

// Lit tasks are brightest where the surface faces the light: over visible
// surface points, those with N.L > 0.7 are much brighter than those with
// N.L < 0.3 (N the analytic normal, L toward the light).
TEST_F(GlRender, LitTasksAreBrightestTowardTheLight) {
  for (const char* name : {"02_diffuse", "03_bump_diffuse", "05_diffspec", "06_bump_lit"}) {
    Scene scene = task_scene(name, bare());
    ImageF image = render(scene).image;
    const SceneFrame f = make_scene_frame(scene);
    double lit_sum = 0, dark_sum = 0;
    int lit = 0, dark = 0;
    for (int i = 0; i < 200; ++i)
      for (int j = 0; j < 100; ++j) {
        const double u = (i + 0.5) / 200, v = (j + 0.5) / 100;
        const glm::dvec3 p = torus_point(scene, u, v);
        const glm::dvec3 n = glm::normalize(p - glm::dvec3(scene.major_radius * std::cos(2 * std::numbers::pi * u),
                                                           scene.major_radius * std::sin(2 * std::numbers::pi * u), 0));
        if (glm::dot(n, glm::normalize(f.eye_position - p)) < 0.6) continue;  // clearly visible only
        const double n_dot_l = glm::dot(n, glm::normalize(f.light_position - p));
        const glm::dvec2 w = project(f, scene, p);
        const glm::vec3 c = rgb(image, static_cast<int>(w.x), static_cast<int>(w.y));
        const double brightness = c.r + c.g + c.b;
        if (n_dot_l > 0.7) {
          lit_sum += brightness;
          ++lit;
        } else if (n_dot_l < 0.3) {
          dark_sum += brightness;
          ++dark;
        }
      }
    ASSERT_GT(lit, 15) << name;
    ASSERT_GT(dark, 15) << name;
    EXPECT_GT(lit_sum / lit, 1.5 * (dark_sum / dark) + 0.1) << name << ": lit " << lit_sum / lit << " dark "
                                                            << dark_sum / dark;
  }
}

// Task 6 samples two textures in one frame: each must stay on its own unit
// (uploading the decal once replaced the normal map on unit 0). With a white
// decal, bump scale 0 and 2 must give different pictures.
TEST(GlResources, TwoTexturesUploadedInOneFrameKeepTheirUnits) {
  std::vector<SceneOverride> o = bare();
  o.push_back({"textures.decal", "solid_white"});
  Scene flat = task_scene("06_bump_lit", o);
  flat.bump_scale = 0.0;
  Scene bumpy = flat;
  bumpy.bump_scale = 2.0;
  AssetLibrary assets;
  ImageF flat_image, bumpy_image;
  {
    GlRenderer renderer(GpuSelection{}, assets);
    flat_image = renderer.render(flat, load_shader_pair(flat, kGlsl)).image;
  }
  {
    GlRenderer renderer(GpuSelection{}, assets);
    bumpy_image = renderer.render(bumpy, load_shader_pair(bumpy, kGlsl)).image;
  }
  int differing = 0;
  for (std::size_t i = 0; i < flat_image.pixels.size(); ++i)
    differing += std::abs(flat_image.pixels[i] - bumpy_image.pixels[i]) > 0.02f;
  EXPECT_GT(differing, 2000);
}

TEST_F(GlRender, EveryTaskSceneRendersFiniteAndDiffersFromTheBackdrop) {
  for (const auto& entry : fs::directory_iterator(kSource / "scenes/tasks")) {
    Scene scene = load_scene(entry.path());
    GlRenderOutput out = render(scene);
    ASSERT_EQ(out.image.width, scene.width);
    Scene no_torus = scene;
    no_torus.major_radius = 1e-3;  // a torus too small to see
    no_torus.minor_radius = 1e-4;
    ImageF backdrop = render(no_torus).image;
    int differing = 0;
    for (std::size_t i = 0; i < out.image.pixels.size(); ++i) {
      ASSERT_TRUE(std::isfinite(out.image.pixels[i]));
      differing += out.image.pixels[i] != backdrop.pixels[i];
    }
    EXPECT_GT(differing, scene.width * scene.height / 20) << scene.name;
  }
}

// Only what a scene needs is built: task 0 without a backdrop builds no
// texture at all; with it, only the cube map; a normal map only for a
// program that uses normalMap.
TEST(GlResources, OnlyWhatTheProgramUsesIsBuilt) {
  AssetLibrary assets;
  GlRenderer renderer(GpuSelection{}, assets);
  Scene red = task_scene("00_red", bare());
  GlRenderOutput out = renderer.render(red, load_shader_pair(red, kGlsl));
  EXPECT_EQ(out.stats.textures_uploaded, 0);
  EXPECT_EQ(assets.builds(), 0);

  Scene red_backdrop = task_scene("00_red");
  ASSERT_TRUE(red_backdrop.backdrop);
  out = renderer.render(red_backdrop, load_shader_pair(red_backdrop, kGlsl));
  EXPECT_EQ(out.stats.textures_uploaded, 1);  // the cube map

  Scene diffuse = task_scene("02_diffuse", bare());
  const int builds = assets.builds();
  out = renderer.render(diffuse, load_shader_pair(diffuse, kGlsl));
  EXPECT_EQ(out.stats.textures_uploaded, 0);
  EXPECT_EQ(assets.builds(), builds);

  Scene bumpy = task_scene("03_bump_diffuse", bare());
  out = renderer.render(bumpy, load_shader_pair(bumpy, kGlsl));
  EXPECT_EQ(out.stats.textures_uploaded, 1);  // the normal map only
  EXPECT_GT(assets.builds(), builds);

  // Rendered again: program and texture come from the caches.
  out = renderer.render(bumpy, load_shader_pair(bumpy, kGlsl));
  EXPECT_TRUE(out.stats.program_cached);
  EXPECT_EQ(out.stats.textures_uploaded, 0);
}

// Textures are keyed by content: a decal named by its course name and by its
// built-in name is uploaded once.
TEST(GlResources, TexturesAreSharedByContent) {
  AssetLibrary assets;
  GlRenderer renderer(GpuSelection{}, assets);
  std::vector<SceneOverride> o = bare();
  o.push_back({"textures.decal", "Texas Longhorn"});
  Scene course_name = task_scene("01_decal", o);
  Scene builtin_name = course_name;
  builtin_name.decal = "emblem";
  EXPECT_EQ(renderer.render(course_name, load_shader_pair(course_name, kGlsl)).stats.textures_uploaded, 1);
  EXPECT_EQ(renderer.render(builtin_name, load_shader_pair(builtin_name, kGlsl)).stats.textures_uploaded, 0);
  builtin_name.decal = "brick";
  EXPECT_EQ(renderer.render(builtin_name, load_shader_pair(builtin_name, kGlsl)).stats.textures_uploaded, 1);
}

TEST(GlResources, NoCacheRebuildsEverything) {
  AssetLibrary assets;
  GlRendererOptions options;
  options.reuse = false;
  options.skip_unused = false;
  GlRenderer renderer(GpuSelection{}, assets, options);
  Scene red = task_scene("00_red", bare());
  for (int i = 0; i < 2; ++i) {
    GlRenderOutput out = renderer.render(red, load_shader_pair(red, kGlsl));
    EXPECT_FALSE(out.stats.program_cached);
    EXPECT_EQ(out.stats.textures_uploaded, 4);  // normal map, decal, height field, cube map
  }
}

// A GL error during a draw is reported with the scene's name: a sampler array
// whose second element stays on unit 0, beside a samplerCube on unit 0, is
// GL_INVALID_OPERATION at draw time (GL 4.5 7.10).
TEST(GlErrors, ADrawErrorNamesTheScene) {
  AssetLibrary assets;
  GlRenderer renderer(GpuSelection{}, assets);
  Scene scene = task_scene("00_red", bare());
  scene.name = "conflicting_samplers";
  ShaderPair shaders = load_shader_pair(scene, kGlsl);
  shaders.fragment = {"conflict.frag", R"(
uniform samplerCube normalMap;
uniform sampler2D extra[2];
varying vec2 normalMapTexCoord;
void main() {
  gl_FragColor = textureCube(normalMap, vec3(1.0)) + texture2D(extra[0], normalMapTexCoord)
               + texture2D(extra[1], normalMapTexCoord);
})"};
  try {
    renderer.render(scene, shaders);
    FAIL() << "expected a GL error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::gl_error);
    EXPECT_NE(std::string(e.what()).find("conflicting_samplers"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("GL_INVALID_OPERATION"), std::string::npos) << e.what();
  }
  // The renderer goes on working after the error.
  Scene ok = task_scene("00_red", bare());
  EXPECT_NO_THROW(renderer.render(ok, load_shader_pair(ok, kGlsl)));
}

TEST(GlErrors, CompileErrorNamesTheFile) {
  AssetLibrary assets;
  GlRenderer renderer(GpuSelection{}, assets);
  Scene scene = task_scene("00_red", bare());
  ShaderPair shaders = load_shader_pair(scene, kGlsl);
  shaders.fragment = {"student/00_red.frag", "void main() { gl_FragColor = vec4(1.0, 0.0, 0.0) }"};
  try {
    renderer.render(scene, shaders);
    FAIL() << "expected a compile error";
  } catch (const ShaderError& e) {
    EXPECT_EQ(e.code(), ExitCode::shader);
    EXPECT_NE(std::string(e.what()).find("student/00_red.frag: compile error"), std::string::npos) << e.what();
    EXPECT_FALSE(e.log().empty());
  }
}

TEST(GlSelection, ParsesGpuOptions) {
  EXPECT_EQ(parse_gpu_selection("surfaceless").platform, GpuSelection::Platform::surfaceless);
  EXPECT_EQ(parse_gpu_selection("device").device_index, 0);
  EXPECT_EQ(parse_gpu_selection("device:3").device_index, 3);
  EXPECT_THROW(parse_gpu_selection("device:x"), Error);
  EXPECT_THROW(parse_gpu_selection("gpu0"), Error);
}

TEST(GlSelection, AMissingDeviceIsAClearError) {
  AssetLibrary assets;
  try {
    GlRenderer renderer(parse_gpu_selection("device:99"), assets);
    FAIL() << "expected no context";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::no_context);
    EXPECT_NE(std::string(e.what()).find("device"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sheen
