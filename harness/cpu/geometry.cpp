#include "cpu/geometry.h"

#include <algorithm>
#include <barrier>

#include "cpu/clip.h"
#include "util/parallel.h"

namespace sheen::cpu {
namespace {

// Fewer triangles than this per thread are not worth a thread (the light
// marker's sphere, the backdrop).
constexpr std::size_t kTrianglesPerThread = 2048;

// [begin, end) of part `part` of `count` items cut into `parts`.
std::pair<std::size_t, std::size_t> part_range(std::size_t count, int part, int parts) {
  return {count * part / parts, count * (part + 1) / parts};
}

// One contiguous run of a draw's primitives, set up on its own thread: its
// primitives (into the frame's list for the first run) and the vertices its
// clipping made, numbered from the draw's vertex count as if they came
// first (join_runs renumbers them).
struct GeometryRun {
  PrimitiveList* primitives = nullptr;
  PrimitiveList own;
  std::vector<ShadedVertex> vertices;
  std::vector<WindowVertex> window;
};

// What the runs read: the shaded vertices and their window coordinates,
// each computed once (a torus vertex is in six triangles).
struct GeometryInput {
  const DrawState* draw = nullptr;
  std::vector<WindowVertex> window;  // of draw->vertices
  std::vector<unsigned> outcode;     // clip_outcode of draw->vertices
  std::uint32_t draw_id = 0;
  int width = 0, height = 0;
};

const ShadedVertex& vertex(const GeometryInput& in, const GeometryRun& run, std::uint32_t id) {
  return id < in.window.size() ? in.draw->vertices[id] : run.vertices[id - in.window.size()];
}
const WindowVertex& window(const GeometryInput& in, const GeometryRun& run, std::uint32_t id) {
  return id < in.window.size() ? in.window[id] : run.window[id - in.window.size()];
}

// Adds a clipped vertex to the run; its id.
std::uint32_t add_vertex(const GeometryInput& in, GeometryRun& run, const ShadedVertex& v) {
  const auto id = static_cast<std::uint32_t>(in.window.size() + run.vertices.size());
  run.vertices.push_back(v);
  run.window.push_back(to_window(v.clip, in.width, in.height));
  return id;
}

void emit(const GeometryInput& in, GeometryRun& run, const std::array<std::uint32_t, 3>& id) {
  const std::array<WindowVertex, 3> w = {window(in, run, id[0]), window(in, run, id[1]), window(in, run, id[2])};
  std::optional<RasterTriangle> t = setup_triangle(w, id, in.width, in.height);
  if (!t) return;
  t->draw = in.draw_id;
  run.primitives->add(*t);
}

void emit_line(const GeometryInput& in, GeometryRun& run, std::uint32_t a, std::uint32_t b) {
  ShadedVertex ca, cb;
  const ClipOutcome outcome =
      clip_line(vertex(in, run, a), vertex(in, run, b), in.draw->vertex->varying_count, ca, cb);
  if (outcome == ClipOutcome::outside) return;
  if (outcome == ClipOutcome::clipped) {
    a = add_vertex(in, run, ca);
    b = add_vertex(in, run, cb);
  }
  std::optional<RasterLine> l = setup_line(window(in, run, a), window(in, run, b), {a, b}, in.width, in.height);
  if (!l) return;
  l->draw = in.draw_id;
  run.primitives->add(*l);
}

// Triangles [begin, end) of the draw, in order.
void set_up_triangles(const GeometryInput& in, std::size_t begin, std::size_t end, GeometryRun& run) {
  const DrawState& draw = *in.draw;
  std::vector<ShadedVertex> polygon;
  for (std::size_t n = begin; n < end; ++n) {
    const std::array<std::uint32_t, 3>& tri = draw.triangles[n];
    if (draw.wireframe) {
      for (int e = 0; e < 3; ++e) emit_line(in, run, tri[e], tri[(e + 1) % 3]);
      continue;
    }
    const unsigned codes[3] = {in.outcode[tri[0]], in.outcode[tri[1]], in.outcode[tri[2]]};
    if ((codes[0] | codes[1] | codes[2]) == 0) {  // clip_triangle's `inside`, without its tests
      emit(in, run, tri);
      continue;
    }
    const ClipOutcome outcome = clip_triangle(draw.vertices[tri[0]], draw.vertices[tri[1]],
                                              draw.vertices[tri[2]], draw.vertex->varying_count, polygon);
    if (outcome == ClipOutcome::outside) continue;
    const std::uint32_t first = add_vertex(in, run, polygon[0]);
    for (std::size_t i = 1; i < polygon.size(); ++i) add_vertex(in, run, polygon[i]);
    for (std::uint32_t i = 1; i + 1 < polygon.size(); ++i) emit(in, run, {first, first + i, first + i + 1});
  }
}

// Vertices [begin, end): the vertex twin, then the window coordinates.
void shade_vertices(DrawState& draw, std::size_t begin, std::size_t end, GeometryInput& in) {
  for (std::size_t i = begin; i < end; ++i) {
    draw.vertex->run(draw.attributes[i], draw.uniforms, draw.variant, draw.vertices[i]);
    in.window[i] = to_window(draw.vertices[i].clip, in.width, in.height);
    in.outcode[i] = clip_outcode(draw.vertices[i].clip);
  }
}

// Appends the runs' clipped vertices to the draw's, in run order, and the
// later runs' primitives to the frame's list, their new vertices renumbered:
// the vertices and primitives a single run would have made.
void join_runs(std::vector<GeometryRun>& runs, std::size_t shaded, DrawState& draw, PrimitiveList& out) {
  for (GeometryRun& run : runs) {
    const auto shift = static_cast<std::uint32_t>(draw.vertices.size() - shaded);
    draw.vertices.insert(draw.vertices.end(), run.vertices.begin(), run.vertices.end());
    if (run.primitives == &out) continue;  // the first run, written in place (its shift is 0)
    auto renumber = [&](std::uint32_t& id) {
      if (id >= shaded) id += shift;
    };
    for (const PrimitiveList::Ref& ref : run.own.order) {
      if (ref.line) {
        RasterLine l = run.own.lines[ref.index];
        for (std::uint32_t& id : l.id) renumber(id);
        out.add(l);
      } else {
        RasterTriangle t = run.own.triangles[ref.index];
        for (std::uint32_t& id : t.id) renumber(id);
        out.add(t);
      }
    }
  }
}

}  // namespace

void process_geometry(DrawState& draw, std::uint32_t draw_id, int width, int height, PrimitiveList& out,
                      int threads, WorkerPool* pool) {
  const std::size_t count = draw.attributes.size();
  const int parts = static_cast<int>(
      std::clamp<std::size_t>(draw.triangles.size() / kTrianglesPerThread, 1, static_cast<std::size_t>(std::max(threads, 1))));
  GeometryInput in{&draw, std::vector<WindowVertex>(count), std::vector<unsigned>(count), draw_id, width, height};
  draw.vertices.assign(count, ShadedVertex{});
  std::vector<GeometryRun> runs(static_cast<std::size_t>(parts));
  for (GeometryRun& run : runs) run.primitives = &run.own;
  runs[0].primitives = &out;
  std::barrier shaded(parts);  // every vertex shaded before any triangle is set up
  run_on_threads(
      parts,
      [&](int part) {
        const auto [v0, v1] = part_range(count, part, parts);
        try {
          shade_vertices(draw, v0, v1, in);
        } catch (...) {
          shaded.arrive_and_drop();  // the others go on; run_on_threads rethrows
          throw;
        }
        shaded.arrive_and_wait();
        const auto [t0, t1] = part_range(draw.triangles.size(), part, parts);
        set_up_triangles(in, t0, t1, runs[static_cast<std::size_t>(part)]);
      },
      nullptr, pool);
  join_runs(runs, count, draw, out);
}

}  // namespace sheen::cpu
