// sheen bench: the Pareto front, bench.csv, the gnuplot script, the summary,
// MSAA and timer queries on llvmpipe, and a tiny sweep end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "assets/asset_library.h"
#include "bench/bench_csv.h"
#include "bench/bench_report.h"
#include "bench/bench_run.h"
#include "bench/bench_summary.h"
#include "bench/gnuplot_script.h"
#include "bench/median.h"
#include "bench/pareto.h"
#include "gl/gl_renderer.h"
#include "scene/scene_file.h"
#include "test_paths.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = SHEEN_SOURCE_DIR;

fs::path test_dir(const std::string& name) {
  fs::path dir = fs::path(SHEEN_TEST_TMP) / ("bench_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  return parts;
}

BenchRow row(const std::string& task, GridSteps grid, int msaa, double ms, std::optional<double> rmse) {
  BenchRow r;
  r.task = task;
  r.size = {64, 48};
  r.grid = grid;
  r.msaa = msaa;
  r.gpu_wall_ms = ms;
  r.cpu_ms = 2 * ms;
  if (rmse) r.gpu_error = ErrorStats{4 * *rmse, *rmse, -20 * std::log10(*rmse)};
  return r;
}

TEST(BenchPareto, KeepsOnlyUndominatedPointsByCost) {
  // (cost, error): 1 beats 3 on both, 4 duplicates 0, 5 ties 2's cost with more error.
  const std::vector<CostError> points{{1, 0.5}, {0.5, 0.9}, {2, 0.1}, {1.5, 0.6}, {1, 0.5}, {2, 0.2}, {3, 0.1}};
  EXPECT_EQ(pareto_front(points), (std::vector<std::size_t>{1, 0, 2}));
  EXPECT_TRUE(pareto_front({}).empty());
}

TEST(BenchMedian, OddEvenAndMissingTimer) {
  EXPECT_EQ(median(std::vector<double>{3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median(std::vector<double>{4.0, 1.0, 2.0, 3.0}), 2.5);
  EXPECT_FALSE(median(std::vector<std::optional<double>>{1.0, std::nullopt}).has_value());
  EXPECT_EQ(median(std::vector<std::optional<double>>{1.0, 3.0}), 2.0);
}

TEST(BenchCsv, HeaderAndRowsHaveTheSameColumnsWithNa) {
  const std::vector<std::string> header = split(bench_csv_header(), ',');
  ASSERT_EQ(header.size(), 15u);
  EXPECT_EQ(header[kCsvTaskColumn - 1], "task");
  EXPECT_EQ(header[kCsvGridColumn - 1], "grid");
  EXPECT_EQ(header[kCsvMsaaColumn - 1], "msaa");
  EXPECT_EQ(header[kCsvGpuWallColumn - 1], "gpu_wall_ms");
  EXPECT_EQ(header[kCsvGpuRmseColumn - 1], "gpu_rmse");
  BenchRow r = row("06_bump_lit", {80, 40}, 4, 12.5, 0.01);
  r.gpu_timer_ms = 3.25;
  const std::vector<std::string> cells = split(bench_csv_line(r), ',');
  ASSERT_EQ(cells.size(), header.size());
  EXPECT_EQ(cells[0], "06_bump_lit");
  EXPECT_EQ(cells[3], "80x40");
  EXPECT_EQ(cells[4], "4");
  EXPECT_EQ(cells[5], "12.5");
  EXPECT_EQ(cells[6], "3.25");
  EXPECT_EQ(cells[8], "1");  // the CPU raster reference is always 1 sample
  EXPECT_EQ(cells[10], "0.01");
  EXPECT_EQ(cells[12], "n/a");  // no CPU error given
  r.gpu_timer_ms.reset();
  EXPECT_EQ(split(bench_csv_line(r), ',')[6], "n/a");
}

TEST(BenchPlot, ScriptReadsTheCsvAndDrawsTheFront) {
  const std::vector<BenchRow> rows{row("00_red", {10, 5}, 1, 1.0, 0.1), row("00_red", {80, 40}, 1, 2.0, 0.01),
                                   row("00_red", {80, 40}, 4, 3.0, 0.02), row("01_decal", {10, 5}, 1, 1.0, 0.2)};
  PlotRequest request;
  request.png = "bench_64x48.png";
  request.size = {64, 48};
  request.msaa = {1, 4};
  request.panels = plot_panels(rows, request.size);
  ASSERT_EQ(request.panels.size(), 2u);
  ASSERT_EQ(request.panels[0].front.size(), 2u);  // 3 ms at 0.02 is dominated by 2 ms at 0.01
  const std::string script = gnuplot_script(request);
  for (const char* part : {"set terminal pngcairo", "set output outfile", "set logscale xy", "set datafile separator ','",
                           "set multiplot layout 1,2", "$front0 << EOD\n1,0.1\n2,0.01\nEOD", "title 'MSAA 4'",
                           "strcol(1) eq '00_red' && $2 == 64 && $5 == 4", "'bench.csv' using", "budget(x) = "})
    EXPECT_NE(script.find(part), std::string::npos) << part;
}

TEST(BenchSummary, CheapestUnderBudgetAndTheCourseGrid) {
  const std::vector<BenchRow> rows{row("00_red", {10, 5}, 1, 1.0, 0.02), row("00_red", {80, 40}, 1, 2.0, 0.005),
                                   row("00_red", {40, 20}, 4, 1.5, 0.003), row("00_red", {160, 80}, 4, 4.0, 0.001),
                                   row("01_decal", {80, 40}, 1, 2.0, 0.05)};
  const std::vector<TaskSummary> s = summarize(rows);
  ASSERT_EQ(s.size(), 2u);
  ASSERT_TRUE(s[0].cheapest);
  EXPECT_EQ(s[0].cheapest->grid.steps_u, 40);
  EXPECT_EQ(s[0].cheapest->msaa, 4);
  ASSERT_TRUE(s[0].course);
  EXPECT_EQ(s[0].course->gpu_wall_ms, 2.0);
  EXPECT_FALSE(s[1].cheapest);
  const std::string table = summary_table(s);
  EXPECT_NE(table.find("| 00_red | 64x48 | 40x20 x4 | 1.50 | 0.00300 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 01_decal | 64x48 | none under budget"), std::string::npos) << table;
}

TEST(BenchScene, MsaaSamplesKeyAndOverride) {
  EXPECT_EQ(default_scene().msaa_samples, 1);
  EXPECT_EQ(default_scene({parse_override("image.msaa_samples=4")}).msaa_samples, 4);
  try {
    default_scene({parse_override("image.msaa_samples=0")});
    FAIL() << "msaa_samples 0 accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("image.msaa_samples"), std::string::npos) << e.what();
  }
}

// A flat red torus on black: without MSAA every pixel is black or the red;
// with 4 samples edge pixels get fractional coverage.
int fractional_pixels(const ImageF& image) {
  float red = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) red = std::max(red, image.at(x, y, 0));
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.at(x, y, 0) > 0.0f && image.at(x, y, 0) < red;
  return n;
}

TEST(BenchGl, MsaaGivesEdgePixelsFractionalValuesAndTimerQueriesWork) {
  AssetLibrary assets;
  GlRenderer renderer(GpuSelection{}, assets);
  ASSERT_GE(renderer.max_samples(), 4);
  Scene scene = load_scene(kSource / "scenes/tasks/00_red.json",
                           {{"light.marker", "false"}, {"background", "[0,0,0]"}, {"image.width", "64"},
                            {"image.height", "48"}});
  const ShaderPair shaders = load_shader_pair(scene, kSource / "glsl");
  const GlRenderOutput one = renderer.render(scene, shaders);
  scene.msaa_samples = 4;
  const GlRenderOutput four = renderer.render(scene, shaders);
  EXPECT_EQ(fractional_pixels(one.image), 0);
  EXPECT_GT(fractional_pixels(four.image), 10);
  ASSERT_TRUE(four.stats.gpu_ms.has_value());
  EXPECT_GE(*four.stats.gpu_ms, 0.0);
  scene.msaa_samples = renderer.max_samples() + 1;
  try {
    renderer.render(scene, shaders);
    FAIL() << "msaa above GL_MAX_SAMPLES accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::gl_error);
    EXPECT_NE(std::string(e.what()).find("00_red: image.msaa_samples"), std::string::npos) << e.what();
  }
}

// A draw error inside the timer query (samplers of two kinds on unit 0,
// GL 4.5 7.10) must not leave the query active for the next scene.
TEST(BenchGl, TimerQuerySurvivesADrawError) {
  AssetLibrary assets;
  GlRenderer renderer(GpuSelection{}, assets);
  Scene scene = load_scene(kSource / "scenes/tasks/00_red.json", {{"image.width", "32"}, {"image.height", "24"}});
  ShaderPair bad = load_shader_pair(scene, kSource / "glsl");
  bad.fragment = {"conflict.frag",
                  "uniform samplerCube normalMap; uniform sampler2D extra[2]; varying vec2 normalMapTexCoord;\n"
                  "void main() { gl_FragColor = textureCube(normalMap, vec3(1.0))"
                  " + texture2D(extra[0], normalMapTexCoord) + texture2D(extra[1], normalMapTexCoord); }\n"};
  EXPECT_THROW(renderer.render(scene, bad), Error);
  const GlRenderOutput good = renderer.render(scene, load_shader_pair(scene, kSource / "glsl"));
  EXPECT_TRUE(good.stats.gpu_ms.has_value());
}

TEST(BenchSweep, TinySweepOfOneTaskWritesCsvSummaryAndScripts) {
  const fs::path dir = test_dir("tiny_sweep");
  SweepSpec spec;
  spec.tasks = {kSource / "scenes/tasks/02_diffuse.json"};
  spec.sizes = {{32, 24}};
  spec.grids = {{10, 5}, {20, 10}};
  spec.msaa = {1, 4};
  spec.runs = 1;
  spec.exact_samples = 1;
  AssetLibrary assets;
  GlRenderer renderer(GpuSelection{}, assets);
  SweepContext ctx{assets, renderer, kSource / "glsl", dir / "images", nullptr};
  fs::create_directories(ctx.images_dir);
  const SweepResult result = run_sweep(spec, ctx);
  ASSERT_EQ(result.rows.size(), 4u);
  for (const BenchRow& r : result.rows) {
    EXPECT_EQ(r.task, "02_diffuse");
    EXPECT_GT(r.gpu_wall_ms, 0.0);
    EXPECT_GT(r.cpu_ms, 0.0);
    // Errors exist exactly when the exact reference rendered; never made up.
    EXPECT_EQ(r.gpu_error.has_value(), result.exact_status.empty());
    EXPECT_EQ(r.cpu_error.has_value(), result.exact_status.empty());
  }
  const BenchReport report = write_bench_report(result, spec, dir, "test header");
  const std::vector<std::string> lines = split(read_text(dir / "bench.csv"), '\n');
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], bench_csv_header());
  EXPECT_EQ(lines[1].rfind("02_diffuse,32,24,10x5,1,", 0), 0u) << lines[1];
  EXPECT_NE(read_text(dir / "summary.md").find("| 02_diffuse | 32x24 |"), std::string::npos);
  EXPECT_NE(read_text(dir / "bench_32x24.gp").find("set multiplot"), std::string::npos);
  EXPECT_FALSE(report.plot_message.empty());
  if (result.exact_status.empty()) {
    EXPECT_TRUE(fs::exists(dir / "images/02_diffuse_32x24_exact.exr"));
    if (fs::exists("/usr/bin/gnuplot")) {
      EXPECT_TRUE(fs::exists(dir / "bench_32x24.png")) << report.plot_message;
    }
  }
}

}  // namespace
}  // namespace sheen
