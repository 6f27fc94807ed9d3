#include "cpu/geometry.h"

#include "cpu/clip.h"

namespace sheen::cpu {
namespace {

// The window coordinates of draw.vertices (same index), each computed once: a
// torus vertex is shared by six triangles.
struct WindowVertices {
  int width = 0, height = 0;
  std::vector<WindowVertex> v;

  void add(const ShadedVertex& s) { v.push_back(to_window(s.clip, width, height)); }
};

void emit(const std::array<std::uint32_t, 3>& id, std::uint32_t draw_id, const WindowVertices& window,
          PrimitiveList& out) {
  const std::array<WindowVertex, 3> w = {window.v[id[0]], window.v[id[1]], window.v[id[2]]};
  std::optional<RasterTriangle> t = setup_triangle(w, id, window.width, window.height);
  if (!t) return;
  t->draw = draw_id;
  out.add(*t);
}

void emit_line(DrawState& draw, std::uint32_t a, std::uint32_t b, std::uint32_t draw_id, int width, int height,
               PrimitiveList& out) {
  ShadedVertex ca, cb;
  const ClipOutcome outcome = clip_line(draw.vertices[a], draw.vertices[b], draw.vertex->varying_count, ca, cb);
  if (outcome == ClipOutcome::outside) return;
  if (outcome == ClipOutcome::clipped) {
    a = static_cast<std::uint32_t>(draw.vertices.size());
    b = a + 1;
    draw.vertices.push_back(ca);
    draw.vertices.push_back(cb);
  }
  std::optional<RasterLine> l = setup_line(to_window(draw.vertices[a].clip, width, height),
                                           to_window(draw.vertices[b].clip, width, height), {a, b}, width, height);
  if (!l) return;
  l->draw = draw_id;
  out.add(*l);
}

void shade_vertices(DrawState& draw) {
  draw.vertices.assign(draw.attributes.size(), ShadedVertex{});
  for (std::size_t i = 0; i < draw.attributes.size(); ++i) {
    draw.vertex->run(draw.attributes[i], draw.uniforms, draw.variant, draw.vertices[i]);
  }
}

}  // namespace

void process_geometry(DrawState& draw, std::uint32_t draw_id, int width, int height, PrimitiveList& out) {
  shade_vertices(draw);
  if (draw.wireframe) {
    for (const auto& tri : draw.triangles) {
      for (int e = 0; e < 3; ++e) emit_line(draw, tri[e], tri[(e + 1) % 3], draw_id, width, height, out);
    }
    return;
  }
  // A vertex outside the clip volume gets window coordinates too; only the
  // triangles wholly inside (clip_triangle) read them.
  WindowVertices window{width, height, {}};
  window.v.reserve(draw.vertices.size());
  for (const ShadedVertex& v : draw.vertices) window.add(v);
  std::vector<ShadedVertex> polygon;
  for (const auto& tri : draw.triangles) {
    const ClipOutcome outcome = clip_triangle(draw.vertices[tri[0]], draw.vertices[tri[1]],
                                              draw.vertices[tri[2]], draw.vertex->varying_count, polygon);
    if (outcome == ClipOutcome::outside) continue;
    if (outcome == ClipOutcome::inside) {
      emit(tri, draw_id, window, out);
      continue;
    }
    const auto first = static_cast<std::uint32_t>(draw.vertices.size());
    draw.vertices.insert(draw.vertices.end(), polygon.begin(), polygon.end());
    for (const ShadedVertex& v : polygon) window.add(v);
    for (std::uint32_t i = 1; i + 1 < polygon.size(); ++i) emit({first, first + i, first + i + 1}, draw_id, window, out);
  }
}

}  // namespace sheen::cpu
