#pragma once
// The plain reference renderer: the CPU reference (cpu_renderer.h) with its
// rasteriser and sampler written as the specification reads, one 2x2 quad
// of scalar fragments at a time, on one thread, with no lanes, tiles or
// fast paths (docs/reference.md, "The plain path"). It shares with the fast
// path the draw list, the twins, clipping and triangle set-up, and gives
// the same bits (tests/unit/test_cpu_plain.cpp, every golden scene).
#include "assets/asset_library.h"
#include "cpu/cpu_renderer.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

// render_cpu's picture, computed the plain way; options.threads and
// options.pool are not used (one thread).
ImageF render_plain(const Scene& scene, AssetLibrary& assets, const CpuRenderOptions& options = {});

}  // namespace sheen
