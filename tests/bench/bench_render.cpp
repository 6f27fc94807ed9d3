// GPU (EGL + llvmpipe or a device) against the CPU reference on the ten task
// scenes at 640 x 480, side by side in one process. Each benchmark is one
// warm render (context, programs and textures created before timing);
// report medians with --benchmark_repetitions=N
// --benchmark_report_aggregates_only=true. docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "cpu/cpu_renderer.h"
#include "gl/gl_renderer.h"
#include "scene/scene_file.h"
#include "util/malloc_policy.h"
#include "util/data_dir.h"

namespace {

namespace fs = std::filesystem;

sheen::AssetLibrary& assets() {
  static sheen::AssetLibrary library;
  return library;
}

sheen::GlRenderer& gl() {
  static sheen::GlRenderer renderer(sheen::GpuSelection{}, assets());
  return renderer;
}

sheen::Scene task_scene(const std::string& name) {
  return sheen::load_scene(sheen::data_path("scenes/tasks") / (name + ".json"),
                           {{"image.width", "640"}, {"image.height", "480"}});
}

void BM_GpuRender(benchmark::State& state, const std::string& name) {
  const sheen::Scene scene = task_scene(name);
  const sheen::ShaderPair shaders = sheen::load_shader_pair(scene, sheen::data_path("glsl"));
  gl().render(scene, shaders);  // warm: compile, JIT, upload
  for (auto _ : state) benchmark::DoNotOptimize(gl().render(scene, shaders).image.pixels.data());
}

// The CPU reference's threads, kept between frames as llvmpipe keeps its own.
sheen::WorkerPool& cpu_workers() {
  static sheen::WorkerPool pool(sheen::hardware_threads() - 1);
  return pool;
}

// threads 0: render_cpu's default (one per hardware thread).
void BM_CpuRender(benchmark::State& state, const std::string& name, int threads) {
  const sheen::Scene scene = task_scene(name);
  sheen::CpuRenderOptions options;
  options.threads = threads;
  options.pool = &cpu_workers();
  sheen::render_cpu(scene, assets(), options);  // warm: textures built
  for (auto _ : state) benchmark::DoNotOptimize(sheen::render_cpu(scene, assets(), options).pixels.data());
}

const char* const kTasks[] = {"00_red",      "01_decal",    "02_diffuse",    "03_bump_diffuse",    "04_specular",
                              "05_diffspec", "06_bump_lit", "07_reflection", "08_bump_reflection", "09_combo"};

// Registered per task so each task's GPU and CPU numbers come one after the other.
const int kRegistered = [] {
  for (const char* task : kTasks) {
    benchmark::RegisterBenchmark((std::string("gpu/") + task).c_str(), BM_GpuRender, std::string(task))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark((std::string("cpu/") + task).c_str(), BM_CpuRender, std::string(task), 0)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    // One thread: how far the default's threads scale on the machine.
    benchmark::RegisterBenchmark((std::string("cpu_1thread/") + task).c_str(), BM_CpuRender, std::string(task), 1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return 0;
}();

}  // namespace

// BENCHMARK_MAIN with sheen's heap policy, as the sheen binary has it.
int main(int argc, char** argv) {
  sheen::keep_freed_heap_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
