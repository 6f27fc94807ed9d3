#pragma once
// The exact reference (docs/reference.md, "The exact renderer"): the torus
// ray-traced analytically instead of tessellated, the same shading twins
// evaluated per sample at the exact surface point and frame, the same texture
// sampling with derivatives of the exact mapping, supersampled N x N per
// pixel. Tessellated renders (GPU and CPU raster reference) are measured
// against it (`sheen bench`, `sheen stress`).
#include "assets/asset_library.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

struct ExactRenderOptions {
  int samples_per_axis = 4;  // N: N x N samples per pixel, box-filtered
  int threads = 0;           // 0: std::thread::hardware_concurrency()
};

// Renders scene (torus, backdrop, light marker) exactly; RGBA, row 0 = top,
// float values (not quantised) for both PNG and EXR scenes, so that error
// metrics see the true value. Error(ExitCode::input) for a shader without a
// twin. Bit-identical for the same inputs whatever the thread count.
ImageF render_exact(const Scene& scene, AssetLibrary& assets, const ExactRenderOptions& options = {});

}  // namespace sheen
