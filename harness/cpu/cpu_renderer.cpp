#include "cpu/cpu_renderer.h"

#include <algorithm>
#include <string>
#include <thread>

#include "cpu/draw_list.h"
#include "cpu/framebuffer.h"
#include "cpu/geometry.h"
#include "cpu/tile_renderer.h"
#include "cpu/tiles.h"
#include "scene/scene_frame.h"
#include "util/error.h"

namespace sheen {
namespace {

// Keeps the snapped window coordinates of the guard band (clip.h) far from
// int64 overflow in the edge functions (rasterizer.h).
constexpr int kMaxViewport = 16384;

}  // namespace

void check_cpu_viewport(const Scene& scene) {
  const std::string where = scene.file.empty() ? std::string("SCENE") : scene.file.string();
  if (scene.width < 1 || scene.height < 1 || scene.width > kMaxViewport || scene.height > kMaxViewport) {
    throw Error(ExitCode::input, where + ": width and height must be 1.." + std::to_string(kMaxViewport) +
                                     " for the CPU reference");
  }
}

namespace {

int thread_count(const CpuRenderOptions& options) {
  return options.threads > 0 ? options.threads : hardware_threads();
}

}  // namespace

ImageF render_cpu(const Scene& scene, AssetLibrary& assets, const CpuRenderOptions& options) {
  check_cpu_viewport(scene);
  const SceneFrame frame = make_scene_frame(scene);
  std::vector<cpu::DrawState> draws = cpu::make_draws(scene, frame, assets, options.variant);

  const int threads = thread_count(options);
  cpu::PrimitiveList primitives;
  std::size_t triangles = 0;
  for (const cpu::DrawState& d : draws) triangles += d.triangles.size();
  primitives.triangles.reserve(triangles);  // clipping may add a few
  primitives.order.reserve(triangles);
  for (std::size_t i = 0; i < draws.size(); ++i) {
    cpu::process_geometry(draws[i], static_cast<std::uint32_t>(i), scene.width, scene.height, primitives, threads,
                          options.pool);
  }
  const cpu::TileBins bins = cpu::bin_primitives(primitives, scene.width, scene.height);

  // glClear (17.4.3): background colour with alpha 0, depth 1 (each tile
  // cleared just before it is rasterised: framebuffer.h).
  cpu::Framebuffer fb(scene.width, scene.height, scene.format, glm::dvec4(scene.background_color, 0.0));
  cpu::render_tiles(bins, primitives, draws, fb, threads, options.texture_model, options.pool);
  return fb.take_image();
}

}  // namespace sheen
