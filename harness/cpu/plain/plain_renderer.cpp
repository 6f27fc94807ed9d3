#include "cpu/plain/plain_renderer.h"

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "cpu/draw_list.h"
#include "cpu/geometry.h"
#include "cpu/plain/fragment_quad.h"
#include "cpu/plain/triangle_fragments.h"
#include "scene/scene_frame.h"

namespace sheen {
namespace {

using cpu::plain::QuadFragments;

// A colour channel as the target stores it (17.3.x, 2.3.4.1): an RGBA8
// target (PNG scenes) clamps to [0, 1] and rounds v * 255 to the nearest k
// (NaN -> 0), read back as k / 255; an RGBA32F target (EXR) keeps the float.
float stored_channel(OutputFormat format, double v) {
  if (format != OutputFormat::png) return static_cast<float>(v);
  const double k = v >= 1.0 ? 255.0 : v > 0.0 ? std::floor(v * 255.0 + 0.5) : 0.0;
  return static_cast<float>(k * (1.0 / 255.0));
}

// The default framebuffer: colour as stored, depth in double, window
// coordinates (y = 0 at the bottom).
struct Target {
  int width = 0, height = 0;
  OutputFormat format = OutputFormat::png;
  std::vector<glm::vec4> color;
  std::vector<double> depth;

  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

// glClear (17.4.3): the background colour with alpha 0, depth 1.
Target cleared_target(const Scene& scene) {
  Target t{scene.width, scene.height, scene.format, {}, {}};
  const glm::dvec4 clear(scene.background_color, 0.0);
  glm::vec4 stored;
  for (int c = 0; c < 4; ++c) stored[c] = stored_channel(scene.format, clear[c]);
  t.color.assign(static_cast<std::size_t>(t.width) * t.height, stored);
  t.depth.assign(t.color.size(), 1.0);
  return t;
}

// Equation 14.9: varying i = sum over the vertices of weight_j * f_j[i].
cpu::plain::FragmentVaryings interpolate(const std::array<double, 3>& weight,
                                         const std::array<const cpu::ShadedVertex*, 3>& vertex, int count) {
  cpu::plain::FragmentVaryings out{};
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
    out[i] = weight[0] * vertex[0]->varyings[i] + weight[1] * vertex[1]->varyings[i] + weight[2] * vertex[2]->varyings[i];
  }
  return out;
}

// 17.3.4 GL_LESS on the covered fragments, the twin on the quad (helpers
// included), colour and depth written for those that passed. The depth test
// runs first: the same result as GL's order, as the twins neither discard
// nor write depth. No blending, no dithering.
void shade_quad(const QuadFragments& q, const cpu::DrawState& draw, Target& target, cpu::QuadTextures& textures) {
  unsigned passed = 0;
  for (int f = 0; f < 4; ++f) {
    if ((q.covered & (1u << f)) && q.depth[f] < target.depth[target.at(q.x + (f & 1), q.y + (f >> 1))])
      passed |= 1u << f;
  }
  if (passed == 0) return;
  const std::array<const cpu::ShadedVertex*, 3> vertex = {&draw.vertices[q.id[0]], &draw.vertices[q.id[1]],
                                                          &draw.vertices[q.id[2]]};
  std::array<cpu::plain::FragmentVaryings, 4> varyings;
  for (std::size_t f = 0; f < 4; ++f) varyings[f] = interpolate(q.weight[f], vertex, draw.vertex->varying_count);
  const std::array<glm::dvec4, 4> color = cpu::plain::run_twin_on_quad(draw, varyings, passed, textures);
  for (int f = 0; f < 4; ++f) {
    if ((passed & (1u << f)) == 0) continue;
    const std::size_t at = target.at(q.x + (f & 1), q.y + (f >> 1));
    for (int c = 0; c < 4; ++c) target.color[at][c] = stored_channel(target.format, color[static_cast<std::size_t>(f)][c]);
    target.depth[at] = q.depth[static_cast<std::size_t>(f)];
  }
}

// A line's fragments (14.5.1, line_fragments), grouped by 2x2 quad. Each
// quad's four fragments take t = line_parameter at their centres; depth is
// linear in t, varyings perspective-correct: weights (1 - t) / w_a and t / w_b,
// normalised (a line interpolates two vertices: the third weight is 0).
void rasterize_line(const cpu::RasterLine& line, const cpu::DrawState& draw, Target& target,
                    cpu::QuadTextures& textures) {
  std::vector<glm::ivec2> pixels;
  cpu::line_fragments(line, {0, 0, target.width, target.height}, pixels);
  std::map<std::pair<int, int>, unsigned> quads;  // (x, y) of a quad -> its line fragments
  for (const glm::ivec2& p : pixels) quads[{p.x & ~1, p.y & ~1}] |= 1u << ((p.x & 1) + 2 * (p.y & 1));
  for (const auto& [at, covered] : quads) {
    QuadFragments q;
    q.x = at.first, q.y = at.second, q.covered = covered;
    q.id = {line.id[0], line.id[1], line.id[0]};
    for (int f = 0; f < 4; ++f) {
      const double t = cpu::line_parameter(line, q.x + (f & 1), q.y + (f >> 1));
      q.depth[f] = (1.0 - t) * line.a.z + t * line.b.z;
      const double pa = (1.0 - t) * line.a.inv_w, pb = t * line.b.inv_w;
      q.weight[f] = {pa / (pa + pb), pb / (pa + pb), 0.0};
    }
    shade_quad(q, draw, target, textures);
  }
}

// Row 0 of the picture is the top (window y = height - 1).
ImageF picture(const Target& target) {
  ImageF image(target.width, target.height, 4);
  for (int y = 0; y < target.height; ++y) {
    for (int x = 0; x < target.width; ++x) {
      const glm::vec4& c = target.color[target.at(x, y)];
      for (int ch = 0; ch < 4; ++ch) image.at(x, target.height - 1 - y, ch) = c[ch];
    }
  }
  return image;
}

}  // namespace

ImageF render_plain(const Scene& scene, AssetLibrary& assets, const CpuRenderOptions& options) {
  check_cpu_viewport(scene);
  const SceneFrame frame = make_scene_frame(scene);
  std::vector<cpu::DrawState> draws = cpu::make_draws(scene, frame, assets, options.variant);
  // Vertex twins, clipping, window coordinates and triangle set-up: the
  // shared stages (cpu/geometry.h), on one thread.
  cpu::PrimitiveList primitives;
  for (std::size_t i = 0; i < draws.size(); ++i) {
    cpu::process_geometry(draws[i], static_cast<std::uint32_t>(i), scene.width, scene.height, primitives);
  }
  Target target = cleared_target(scene);
  cpu::QuadTextures textures(options.texture_model, cpu::QuadTextures::Sampler::plain);
  for (const cpu::PrimitiveList::Ref& ref : primitives.order) {  // draw order
    const cpu::DrawState& draw = draws[primitives.draw(ref)];
    if (ref.line) {
      rasterize_line(primitives.lines[ref.index], draw, target, textures);
      continue;
    }
    cpu::plain::rasterize_triangle(primitives.triangles[ref.index], scene.width, scene.height,
                                   [&](const QuadFragments& q) { shade_quad(q, draw, target, textures); });
  }
  return picture(target);
}

}  // namespace sheen
