#pragma once
// The per-vertex and per-primitive stages for one draw: the vertex twin on
// every vertex (GL 4.5 compat 11.1), clipping (13.5), the perspective divide
// and viewport transform (13.6.1), triangle setup (14.6.1). Polygons left by
// clipping are split into a fan (0, i, i + 1), in order, so triangles stay
// in draw order.
#include <cstdint>
#include <vector>

#include "cpu/draw_state.h"
#include "cpu/primitives.h"
#include "util/worker_pool.h"

namespace sheen::cpu {

// Fills draw.vertices and appends the draw's rasterisable primitives,
// tagged with `draw_id`, to `out`. Large draws are split over up to
// `threads` threads (vertices, then triangles, in contiguous runs joined in
// order): the vertices and primitives are the same for any thread count.
// `pool`: run_on_threads's (util/parallel.h).
void process_geometry(DrawState& draw, std::uint32_t draw_id, int width, int height, PrimitiveList& out,
                      int threads = 1, WorkerPool* pool = nullptr);

}  // namespace sheen::cpu
