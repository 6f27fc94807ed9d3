#pragma once
// The exact reference (docs/reference.md, "The exact renderer"): the torus
// ray-traced analytically instead of tessellated, the same shading twins
// evaluated per sample at the exact surface point and frame, the same texture
// sampling with derivatives of the exact mapping, supersampled N x N per
// pixel. Tessellated renders (GPU and CPU raster reference) are measured
// against it (`sheen bench`, `sheen stress`).
#include "assets/asset_library.h"
#include "cpu/twins/twin.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

struct ExactRenderOptions {
  int samples_per_axis = 4;  // N: N x N samples per pixel, box-filtered
  int threads = 0;           // 0: std::thread::hardware_concurrency()
  // Pixels between a sample and its helper fragments (exact_shading.h): the
  // level of detail is a difference quotient over this step.
  double derivative_step = 1.0 / 64.0;
  cpu::TwinVariant variant;  // the accepted variant the twins run as
};

// Most samples per axis render_exact accepts (64 x 64 per pixel).
inline constexpr int kMaxExactSamplesPerAxis = 64;

// Renders scene (torus, backdrop, light marker) exactly; RGBA, row 0 = top,
// float values (not quantised) for both PNG and EXR scenes, so that error
// metrics see the true value (PNG scenes: each sample clamped to [0, 1], as an
// RGBA8 target clamps). Error(ExitCode::input) for a shader without a twin or
// a size outside 1..16384, Error(ExitCode::usage) for samples_per_axis outside
// 1..kMaxExactSamplesPerAxis or a derivative_step outside (0, 1].
// Bit-identical for the same inputs whatever the thread count.
ImageF render_exact(const Scene& scene, AssetLibrary& assets, const ExactRenderOptions& options = {});

}  // namespace sheen
