// sheen stress (docs/stress.md): the predicted raster error, the non-finite
// finder, and the command on a NaN-producing shader and on the 1 x 1 scene.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "golden/golden_paths.h"
#include "scene/scene.h"
#include "stress/nonfinite.h"
#include "stress/predicted_error.h"
#include "stress/stress_scene.h"
#include "test_paths.h"

namespace sheen {
namespace {
namespace fs = std::filesystem;

fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SHEEN_TEST_TMP) / "stress" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CliRun {
  int code;
  std::string out;
};

CliRun run_stress(const fs::path& dir, const std::string& args) {
  const fs::path log = dir / "log.txt";
  const std::string command = std::string(SHEEN_BINARY) + " stress " + args + " >" + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(log)};
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

constexpr double kPi = std::numbers::pi;

TEST(StressPredictedError, SurfaceDistance) {
  EXPECT_NEAR(torus_surface_distance({0, 0, 5}, 1.5, 0.5), std::hypot(1.5, 5.0) - 0.5, 1e-12);
  EXPECT_NEAR(torus_surface_distance({1.5, 0, 0}, 1.5, 0.5), 0.5, 1e-12);  // on the core circle
  EXPECT_NEAR(torus_surface_distance({0, 2.0, 0}, 1.5, 0.5), 0.0, 1e-12);  // on the outer equator
}

TEST(StressPredictedError, DefaultSceneByHand) {
  Scene scene;  // R 1.5, r 0.5, 80 x 40, 640 x 480, fov 80, eye (0,0,5), Matte white
  const PredictedError e = predict_raster_error(scene);
  EXPECT_NEAR(e.sagitta, 2.0 * (1 - std::cos(kPi / 80)) + 0.5 * (1 - std::cos(kPi / 40)), 1e-12);
  EXPECT_NEAR(e.cell, 2.0 * 2 * kPi / 80, 1e-12);
  EXPECT_NEAR(e.frame_turn, 2 * kPi / 40, 1e-12);
  const double z = std::hypot(1.5, 5.0) - 0.5;
  EXPECT_NEAR(e.eye_distance, z, 1e-12);
  const double ppu = 240.0 / std::tan(40 * kPi / 180) / z;
  EXPECT_NEAR(e.pixels_per_unit, ppu, 1e-9);
  const double eye_turn = 2 * kPi / 40 + e.cell / z;
  EXPECT_NEAR(e.position_px, e.sagitta * ppu + e.cell * ppu * eye_turn / 8, 1e-9);
  EXPECT_EQ(e.deviation_px, static_cast<int>(std::ceil(e.position_px)) + 1);
  // Matte white: LMd = 0.9 * (1, 1, 0.8), no specular: 0.9 radians^-1 times the angle.
  EXPECT_NEAR(e.colour, 0.9 * e.direction_error, 1e-12);
  EXPECT_GT(e.direction_error, 0.0);
  EXPECT_LT(e.direction_error, 0.01);
}

TEST(StressPredictedError, CoarserGridAndCloserEyePredictMore) {
  Scene fine;
  Scene coarse;
  coarse.steps_u = 8;
  coarse.steps_v = 4;
  const PredictedError a = predict_raster_error(fine), b = predict_raster_error(coarse);
  EXPECT_GT(b.sagitta, 10 * a.sagitta);
  EXPECT_GT(b.position_px, a.position_px);
  EXPECT_GT(b.direction_error, a.direction_error);
  EXPECT_LE(b.deviation_px, kMaxDeviationPx);
  Scene inside;
  inside.camera.eye = {1.5, 0, 0};
  inside.camera.at = {1.5, 1, 0};
  inside.camera.up = {0, 0, 1};
  EXPECT_NEAR(predict_raster_error(inside).eye_distance, 0.5, 1e-12);
}

TEST(StressPredictedError, ToleranceWidening) {
  PredictedError p;
  p.colour = 0.01;
  p.deviation_px = 3;
  const Tolerances t = exact_tolerances(Tolerances{}, p);
  EXPECT_NEAR(t.threshold, 4.0 / 255 + 0.01, 1e-12);
  EXPECT_NEAR(t.warn_threshold, 12.0 / 255 + 0.01, 1e-12);
  EXPECT_EQ(t.position_deviation_px, 3);
  EXPECT_DOUBLE_EQ(t.hard_cap, Tolerances{}.hard_cap);
}

TEST(StressNonFinite, NamesFirstPixelAndCounts) {
  ImageF image(7, 5, 4, 0.5f);
  EXPECT_FALSE(find_nonfinite(image).has_value());
  image.at(5, 4, 0) = std::numeric_limits<float>::infinity();
  image.at(3, 2, 1) = std::numeric_limits<float>::quiet_NaN();
  image.at(1, 1, 3) = -std::numeric_limits<float>::infinity();  // alpha
  const auto rgb = find_nonfinite(image, 3);
  ASSERT_TRUE(rgb.has_value());
  EXPECT_EQ(rgb->x, 3);
  EXPECT_EQ(rgb->y, 2);
  EXPECT_EQ(rgb->channel, 1);
  EXPECT_EQ(rgb->count, 2);
  EXPECT_EQ(describe_nonfinite("gpu", *rgb), "gpu: NaN at (3,2) ch 1 (2 non-finite values)");
  const auto all = find_nonfinite(image);
  ASSERT_TRUE(all.has_value());
  EXPECT_EQ(describe_nonfinite("exact", *all), "exact: -inf at (1,1) ch 3 (3 non-finite values)");
}

TEST(StressNonFinite, FiniteCheckNamesRendererAndMissingExact) {
  StressImages images;
  images.gpu = ImageF(2, 2, 4, 0.0f);
  images.raster = ImageF(2, 2, 4, 0.0f);
  StressCheck ok = finite_check(images, "exact renderer unavailable: x");
  EXPECT_EQ(ok.verdict, Verdict::pass);
  EXPECT_NE(ok.detail.find("exact renderer unavailable"), std::string::npos);
  images.raster->at(1, 0, 2) = std::numeric_limits<float>::quiet_NaN();
  StressCheck bad = finite_check(images, "");
  EXPECT_EQ(bad.verdict, Verdict::fail);
  EXPECT_EQ(bad.detail, "raster: NaN at (1,0) ch 2 (1 non-finite values)");
  // A non-finite reference is not compared (the comparator would throw).
  StressCheck cmp = compare_check("gpu~raster", &*images.raster, "raster", &*images.gpu, Tolerances{}, nullptr);
  EXPECT_EQ(cmp.verdict, Verdict::fail);
  EXPECT_NE(cmp.detail.find("not compared: raster: NaN at (1,0)"), std::string::npos);
}

// `sheen check` / `sheen golden` with no scenes walk the scenes root without
// scenes/stress/ (no goldens there); naming the folder still finds it.
TEST(StressSuite, DefaultWalkLeavesOutStressScenes) {
  const fs::path root = fs::path(SHEEN_SOURCE_DIR) / "scenes";
  std::size_t all = 0, stress = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".json") continue;
    ++all;
    if (entry.path().parent_path().filename() == "stress") ++stress;
  }
  const auto files = collect_scene_files({}, root);
  EXPECT_GT(stress, 0u);
  EXPECT_EQ(files.size(), all - stress);
  for (const auto& f : files) EXPECT_NE(f.parent_path().filename(), "stress") << f;
  EXPECT_EQ(collect_scene_files({(root / "stress").string()}, root).size(), stress);
}

TEST(StressCli, NanShaderFailsWithClearMessage) {
  const fs::path dir = test_dir();
  const fs::path glsl = dir / "glsl";
  fs::create_directories(glsl);
  fs::copy_file(fs::path(SHEEN_SOURCE_DIR) / "glsl" / "torus.vert", glsl / "torus.vert");
  // 0/0 from a varying, so that no compiler folds it away: NaN on every torus pixel.
  write_text(glsl / "00_red.frag",
             "varying vec3 c2;\nvoid main() { float z = c2.z * 0.0; gl_FragColor = vec4(z / z); }\n");
  write_text(dir / "nan.json",
             R"({"image": {"width": 24, "height": 16, "format": "exr"}, "shaders": {"fragment": "00_red.frag"}})");
  const CliRun run = run_stress(dir, (dir / "nan.json").string() + " --glsl " + glsl.string() + " --out " +
                                         (dir / "out").string());
  EXPECT_EQ(run.code, 1) << run.out;
  EXPECT_NE(run.out.find("nan: finite: gpu: NaN at ("), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "nan" / "gpu.exr"));
  EXPECT_TRUE(fs::exists(dir / "out" / "nan" / "result.json"));
}

TEST(StressCli, OnePixelScenePasses) {
  const fs::path dir = test_dir();
  const fs::path scene = fs::path(SHEEN_SOURCE_DIR) / "scenes" / "stress" / "size_1x1_00.json";
  const CliRun run = run_stress(dir, scene.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("1 scenes: 1 PASS, 0 FAIL"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "size_1x1_00"));  // no artefacts for a pass
}

}  // namespace
}  // namespace sheen
