// The scene suite (scenes/suite/NN_<shader>_<what>.json, docs/scenes.md "The
// scene suite"): every file loads, each task has at least three scenes whose
// fragment shader matches the file's prefix, sizes stay small, tolerances stay
// at their defaults, and the suite covers what the brief asks for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "assets/asset_library.h"
#include "scene/scene_file.h"
#include "test_paths.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = SHEEN_SOURCE_DIR;
constexpr int kMaxWidth = 480;
constexpr int kMaxHeight = 360;

struct SuiteScene {
  fs::path file;
  Scene scene;
  int task = -1;  // from the two-digit prefix
};

std::vector<fs::path> suite_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kSource / "scenes" / "suite"))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// -1 unless the stem starts with two digits and '_'.
int task_of(const std::string& stem) {
  if (stem.size() < 3 || !std::isdigit(static_cast<unsigned char>(stem[0])) ||
      !std::isdigit(static_cast<unsigned char>(stem[1])) || stem[2] != '_')
    return -1;
  return (stem[0] - '0') * 10 + (stem[1] - '0');
}

// Loaded once: the files do not change while the tests run.
const std::vector<SuiteScene>& suite() {
  static const std::vector<SuiteScene> scenes = [] {
    std::vector<SuiteScene> out;
    for (const fs::path& file : suite_files())
      out.push_back({file, load_scene(file), task_of(file.stem().string())});
    return out;
  }();
  return scenes;
}

// The reference fragment shader of task n, "NN_x.frag", from glsl/.
std::string task_shader(int task) {
  const std::string prefix = (task < 10 ? "0" : "") + std::to_string(task) + "_";
  std::vector<std::string> matches;
  for (const auto& entry : fs::directory_iterator(kSource / "glsl")) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(prefix) && entry.path().extension() == ".frag") matches.push_back(name);
  }
  return matches.size() == 1 ? matches.front() : "";
}

// The asset library's spelling rule: case-insensitive, ' ' '-' '_' alike.
std::string canonical(std::string name) {
  for (char& c : name) {
    if (c == ' ' || c == '-') c = '_';
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return name;
}

bool uses_decal(int task) { return task == 1 || task == 6; }
bool uses_height_map(int task) { return task == 3 || task == 6 || task == 8 || task == 9; }
bool uses_environment(int task) { return task >= 7; }
bool uses_lighting(int task) { return (task >= 2 && task <= 6) || task == 9; }

// What the suite shows, gathered over every scene whose shader reads it.
struct Coverage {
  std::set<std::string> decals, height_maps, environments, light_colors, materials;
  std::set<double> bump_scales;
  bool from_above = false, from_below = false, light_behind = false, rotated = false;
  bool no_backdrop = false, no_marker = false, non_square = false, small = false;
  int other_radii = 0;
};

void add_textures(const SuiteScene& s, Coverage& c) {
  if (uses_decal(s.task)) c.decals.insert(canonical(s.scene.decal));
  if (uses_height_map(s.task)) {
    c.height_maps.insert(canonical(s.scene.height_map));
    c.bump_scales.insert(s.scene.bump_scale);
  }
  if (uses_environment(s.task)) c.environments.insert(canonical(s.scene.environment));
  if (uses_lighting(s.task)) {
    c.light_colors.insert(s.scene.light.color_name);
    c.materials.insert(s.scene.material.name);
  }
}

void add_view(const Scene& s, Coverage& c) {
  const glm::dvec3 to_eye = s.camera.eye - s.camera.at;
  const glm::dvec3 to_light = s.light.position - s.camera.at;
  c.from_above = c.from_above || to_eye.y >= 2.0;
  c.from_below = c.from_below || to_eye.y <= -2.0;
  // Behind: the light on the far side of the torus, seen from the eye.
  const double facing = glm::dot(glm::normalize(to_eye), glm::normalize(to_light));
  c.light_behind = c.light_behind || facing < -0.5;
  c.rotated = c.rotated || s.object_to_world != glm::dmat3(1.0);
  c.no_backdrop = c.no_backdrop || !s.backdrop;
  c.no_marker = c.no_marker || !s.light.marker;
  c.non_square = c.non_square || s.width * 3 != s.height * 4;
  c.small = c.small || s.width * s.height <= 64 * 48;
  const Scene defaults;
  if (s.major_radius != defaults.major_radius || s.minor_radius != defaults.minor_radius)
    ++c.other_radii;
}

Coverage coverage() {
  Coverage c;
  for (const SuiteScene& s : suite()) {
    add_textures(s, c);
    add_view(s.scene, c);
  }
  return c;
}

template <typename T>
void expect_contains(const std::set<T>& have, const std::vector<T>& wanted, const char* what) {
  for (const T& w : wanted) EXPECT_TRUE(have.count(w)) << what << " missing: " << w;
}

TEST(SceneSuite, EveryFileLoadsNamedByItsStem) {
  ASSERT_GE(suite().size(), 30u);
  for (const SuiteScene& s : suite()) {
    const std::string stem = s.file.stem().string();
    EXPECT_GE(s.task, 0) << stem << ": the name must start with 'NN_'";
    EXPECT_LE(s.task, 9) << stem;
    EXPECT_EQ(s.scene.name, stem);
    EXPECT_EQ(s.scene.vertex_shader, "torus.vert") << stem;
    EXPECT_FALSE(s.scene.wireframe) << stem;
    EXPECT_EQ(s.scene.format, OutputFormat::png) << stem;
  }
}

TEST(SceneSuite, AtLeastThreeScenesPerTask) {
  std::map<int, int> per_task;
  for (const SuiteScene& s : suite()) ++per_task[s.task];
  for (int task = 0; task <= 9; ++task) EXPECT_GE(per_task[task], 3) << "task " << task;
}

TEST(SceneSuite, FragmentShaderMatchesThePrefix) {
  for (const SuiteScene& s : suite()) {
    const std::string shader = task_shader(s.task);
    ASSERT_FALSE(shader.empty()) << "no single glsl/NN_*.frag for task " << s.task;
    EXPECT_EQ(s.scene.fragment_shader, shader) << s.file;
    // NN_<shader>_<what>: the stem spells the shader out, then what varies.
    const std::string shader_stem = fs::path(shader).stem().string();
    EXPECT_TRUE(s.file.stem().string().starts_with(shader_stem + "_")) << s.file;
  }
}

TEST(SceneSuite, SizesWithinLimits) {
  for (const SuiteScene& s : suite()) {
    EXPECT_GE(s.scene.width, 1) << s.file;
    EXPECT_GE(s.scene.height, 1) << s.file;
    EXPECT_LE(s.scene.width, kMaxWidth) << s.file;
    EXPECT_LE(s.scene.height, kMaxHeight) << s.file;
  }
}

TEST(SceneSuite, TolerancesStayAtTheirDefaults) {
  const Tolerances d;
  for (const SuiteScene& s : suite()) {
    const Tolerances& t = s.scene.tolerances;
    EXPECT_EQ(t.threshold, d.threshold) << s.file;
    EXPECT_EQ(t.position_deviation_px, d.position_deviation_px) << s.file;
    EXPECT_EQ(t.allowed_failing_percent, d.allowed_failing_percent) << s.file;
    EXPECT_EQ(t.hard_cap, d.hard_cap) << s.file;
    EXPECT_EQ(t.warn_threshold, d.warn_threshold) << s.file;
    EXPECT_EQ(t.warn_failing_percent, d.warn_failing_percent) << s.file;
  }
}

TEST(SceneSuite, CoversTexturesAndBumpScales) {
  const Coverage c = coverage();
  using Names = std::vector<std::string>;
  expect_contains(c.decals, Names{"solid_green", "brick", "green_stripes", "emblem"}, "decal");
  expect_contains(c.height_maps, Names{"inward_bumps", "brick", "stripes", "mosaic"}, "height map");
  expect_contains(c.environments, Names{"cloudy_hills", "foggy_desert", "debug_cube"}, "cube map");
  expect_contains(c.bump_scales, std::vector<double>{0.0, 0.5, 5.0, -2.0}, "bump scale");
}

TEST(SceneSuite, CoversLightsAndMaterials) {
  const Coverage c = coverage();
  using Names = std::vector<std::string>;
  expect_contains(c.light_colors, Names{"Red", "Bright white", "Blue", "custom"}, "light colour");
  expect_contains(c.materials, Names{"Gold", "Jade", "Ruby", "Chrome", "Black rubber", "custom"},
                  "material");
}

TEST(SceneSuite, CoversViewsAndFraming) {
  const Coverage c = coverage();
  EXPECT_TRUE(c.from_above);
  EXPECT_TRUE(c.from_below);
  EXPECT_TRUE(c.light_behind);
  EXPECT_TRUE(c.rotated);
  EXPECT_TRUE(c.no_backdrop);
  EXPECT_TRUE(c.no_marker);
  EXPECT_TRUE(c.non_square);
  EXPECT_TRUE(c.small);
  EXPECT_GE(c.other_radii, 2);
}

// The parser only checks that texture references are non-empty; the library
// must resolve each one the suite uses (built-in names, no --assets).
TEST(SceneSuite, TextureReferencesResolve) {
  AssetLibrary library;
  std::set<std::string> decals, height_maps, environments;
  for (const SuiteScene& s : suite()) {
    decals.insert(s.scene.decal);
    height_maps.insert(s.scene.height_map);
    environments.insert(s.scene.environment);
  }
  for (const std::string& d : decals) EXPECT_EQ(library.decal(d).channels, 4) << d;
  for (const std::string& h : height_maps) EXPECT_EQ(library.height_map(h).channels, 1) << h;
  for (const std::string& e : environments) EXPECT_GT(library.cube_map(e)[0].width, 0) << e;
}

}  // namespace
}  // namespace sheen
