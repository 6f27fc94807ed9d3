#pragma once
// Runs the binned primitives of every tile on `threads` threads. Tiles are
// claimed in any order, but each is rasterised by one thread in draw order
// and owns its pixels, so the output is bit-identical for any thread count.
#include <vector>

#include "cpu/draw_state.h"
#include "cpu/framebuffer.h"
#include "cpu/primitives.h"
#include "cpu/texture_model.h"
#include "cpu/tiles.h"
#include "util/worker_pool.h"

namespace sheen::cpu {

// `pool`: run_on_threads's (util/parallel.h).
void render_tiles(const TileBins& bins, const PrimitiveList& primitives, const std::vector<DrawState>& draws,
                  Framebuffer& frame, int threads, TextureModel model = TextureModel::exact,
                  WorkerPool* pool = nullptr);

}  // namespace sheen::cpu
