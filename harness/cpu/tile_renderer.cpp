#include "cpu/tile_renderer.h"

#include <atomic>

#include "cpu/quad_shading.h"
#include "util/parallel.h"

namespace sheen::cpu {
namespace {

// The line's fragments in rect, one block of quads at a time (line_fragments
// sorts them by quad; a block's quads that come apart are shaded apart,
// each fragment once).
void render_line(const RasterLine& line, const PixelRect& rect, const DrawState& draw, TileTarget& target,
                 QuadTextures& textures, VaryingScratch& varyings, std::vector<glm::ivec2>& fragments) {
  line_fragments(line, rect, fragments);
  for (std::size_t i = 0; i < fragments.size();) {
    const int qx = fragments[i].x & ~(kBlockPixels - 1), qy = fragments[i].y & ~1;
    unsigned mask = 0;
    for (; i < fragments.size() && (fragments[i].x & ~(kBlockPixels - 1)) == qx && (fragments[i].y & ~1) == qy; ++i) {
      mask |= 1u << lane_of(fragments[i].x - qx, fragments[i].y - qy);
    }
    shade_line_quad(qx, qy, mask, line, draw, target, textures, varyings);
  }
}

void render_tile(int tile, const TileBins& bins, const PrimitiveList& primitives,
                 const std::vector<DrawState>& draws, Framebuffer& frame, TileTarget& target, QuadTextures& textures,
                 VaryingScratch& varyings, QuadPairs& pairs, std::vector<glm::ivec2>& fragments) {
  const PixelRect rect = bins.rect(tile);
  target.begin(frame.format(), rect.x0, rect.y0, rect.x1, rect.y1, frame.clear_pixel());  // glClear of the tile
  for (std::uint32_t index : bins.primitives[tile]) {
    const PrimitiveList::Ref& ref = primitives.order[index];
    const DrawState& draw = draws[primitives.draw(ref)];
    if (ref.line) {
      pairs.flush(target, textures, varyings);
      render_line(primitives.lines[ref.index], rect, draw, target, textures, varyings, fragments);
      continue;
    }
    const RasterTriangle& t = primitives.triangles[ref.index];
    for_each_quad(t, rect, [&](const Quad& q) { pairs.shade(q, t, draw, target, textures, varyings); });
  }
  pairs.flush(target, textures, varyings);
  frame.store(target);  // tiles own their pixels: no two threads store the same
}

}  // namespace

void render_tiles(const TileBins& bins, const PrimitiveList& primitives, const std::vector<DrawState>& draws,
                  Framebuffer& frame, int threads, TextureModel model, WorkerPool* pool) {
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};  // a worker threw: the others stop at their next tile
  run_on_threads(
      threads,  // at least the calling thread
      [&](int) {
        QuadTextures textures(model);
        TileTarget target;
        VaryingScratch varyings;
        QuadPairs pairs;
        std::vector<glm::ivec2> fragments;  // reused: no allocation per line
        for (int tile = next++; tile < bins.count() && !stop; tile = next++) {
          render_tile(tile, bins, primitives, draws, frame, target, textures, varyings, pairs, fragments);
        }
      },
      &stop, pool);
}

}  // namespace sheen::cpu
