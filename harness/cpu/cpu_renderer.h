#pragma once
// The CPU reference renderer: the oracle every GPU picture is judged against.
// It follows the GL 4.5 compatibility specification for what these scenes
// use (sections cited where they matter), runs a C++ twin of each GLSL shader
// (harness/cpu/twins/), in double precision, multithreaded over tiles, with
// bit-identical output whatever the thread count.
#include <string>

#include "assets/asset_library.h"
#include "cpu/texture_model.h"
#include "cpu/twins/twin.h"
#include "image/image_buf.h"
#include "scene/scene.h"
#include "util/worker_pool.h"

namespace sheen {

struct CpuRenderOptions {
  int threads = 0;  // 0: std::thread::hardware_concurrency()
  // The goldens are `exact`; the others feed the tolerance envelope
  // (cpu/tolerance_envelope.h).
  TextureModel texture_model = TextureModel::exact;
  // The accepted variant the twins run as (grading; docs/grading.md).
  cpu::TwinVariant variant;
  // Threads kept between renders (at least threads - 1 workers), for callers
  // that render many frames; null: each parallel phase starts its own.
  WorkerPool* pool = nullptr;
};

// Version of the reference (rasteriser + sampler + twins); goldens record it.
// Bump it whenever a change can alter any output pixel.
inline constexpr const char* kCpuReferenceVersion = "2";

// Error(ExitCode::input) unless the scene's viewport is 1..16384 pixels a
// side (the snapped guard band then keeps the int64 edge functions exact).
void check_cpu_viewport(const Scene& scene);

// Renders scene with the twins of scene.vertex_shader / scene.fragment_shader
// (by file name: "torus.vert", "06_bump_lit.frag", ...). Error(ExitCode::input)
// for a shader that has no twin. Returns RGBA, row 0 = top; PNG scenes are
// quantised exactly as an RGBA8 target would be (round to nearest, k/255).
ImageF render_cpu(const Scene& scene, AssetLibrary& assets, const CpuRenderOptions& options = {});

}  // namespace sheen
