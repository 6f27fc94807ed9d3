#include "cpu/clip.h"

#include <algorithm>
#include <array>

namespace sheen::cpu {
namespace {

// Each plane p keeps the points with dot(p, clip) >= 0.
constexpr std::array<glm::dvec4, 6> kPlanes = {
    glm::dvec4(0.0, 0.0, 1.0, 1.0),          // near: z >= -w
    glm::dvec4(0.0, 0.0, -1.0, 1.0),         // far: z <= w
    glm::dvec4(1.0, 0.0, 0.0, kGuardBand),   // x >= -K w
    glm::dvec4(-1.0, 0.0, 0.0, kGuardBand),  // x <= K w
    glm::dvec4(0.0, 1.0, 0.0, kGuardBand),   // y >= -K w
    glm::dvec4(0.0, -1.0, 0.0, kGuardBand),  // y <= K w
};

ShadedVertex lerp(const ShadedVertex& a, const ShadedVertex& b, double t, int varying_count) {
  ShadedVertex v;
  v.clip = a.clip + t * (b.clip - a.clip);
  for (int i = 0; i < varying_count; ++i) v.varyings[i] = a.varyings[i] + t * (b.varyings[i] - a.varyings[i]);
  return v;
}

// The point where edge (inside, outside) meets the plane. Always computed
// from the inside vertex, so the two triangles that share a clipped edge get
// bit-identical new vertices (no crack, no double hit).
ShadedVertex intersect(const ShadedVertex& inside, double d_in, const ShadedVertex& outside,
                       double d_out, int varying_count) {
  return lerp(inside, outside, d_in / (d_in - d_out), varying_count);
}

// One Sutherland-Hodgman pass: `in` clipped by `plane` into `out`.
void clip_polygon(const std::vector<ShadedVertex>& in, const glm::dvec4& plane, int varying_count,
                  std::vector<ShadedVertex>& out) {
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ShadedVertex& p = in[i];
    const ShadedVertex& q = in[(i + 1) % n];
    const double dp = glm::dot(plane, p.clip);
    const double dq = glm::dot(plane, q.clip);
    if (dp >= 0.0) out.push_back(p);
    if (dp >= 0.0 && dq < 0.0) out.push_back(intersect(p, dp, q, dq, varying_count));
    if (dp < 0.0 && dq >= 0.0) out.push_back(intersect(q, dq, p, dp, varying_count));
  }
}

}  // namespace

unsigned clip_outcode(const glm::dvec4& clip) {
  unsigned code = 0;
  for (std::size_t i = 0; i < kPlanes.size(); ++i) {
    if (glm::dot(kPlanes[i], clip) < 0.0) code |= 1u << i;
  }
  return code;
}

ClipOutcome clip_triangle(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c,
                          int varying_count, std::vector<ShadedVertex>& polygon) {
  const unsigned ca = clip_outcode(a.clip), cb = clip_outcode(b.clip), cc = clip_outcode(c.clip);
  if ((ca & cb & cc) != 0) return ClipOutcome::outside;  // all three outside one plane
  if ((ca | cb | cc) == 0) return ClipOutcome::inside;   // the common case
  // Rare (near plane, guard band): vertices made by one plane may lie
  // outside a later one, so every plane is tested against the current polygon.
  std::vector<ShadedVertex> current = {a, b, c};
  std::vector<ShadedVertex> next;
  for (std::size_t i = 0; i < kPlanes.size() && !current.empty(); ++i) {
    unsigned crossed = 0;
    for (const ShadedVertex& v : current) crossed |= clip_outcode(v.clip);
    if ((crossed & (1u << i)) == 0) continue;
    clip_polygon(current, kPlanes[i], varying_count, next);
    current.swap(next);
  }
  if (current.size() < 3) return ClipOutcome::outside;
  polygon.swap(current);
  return ClipOutcome::clipped;
}

ClipOutcome clip_line(const ShadedVertex& a, const ShadedVertex& b, int varying_count, ShadedVertex& a_out,
                      ShadedVertex& b_out) {
  const unsigned ca = clip_outcode(a.clip), cb = clip_outcode(b.clip);
  if ((ca & cb) != 0) return ClipOutcome::outside;
  if ((ca | cb) == 0) return ClipOutcome::inside;
  // Liang-Barsky: the visible parameter range [t0, t1] of a + t (b - a).
  double t0 = 0.0, t1 = 1.0;
  for (const glm::dvec4& plane : kPlanes) {
    const double da = glm::dot(plane, a.clip), db = glm::dot(plane, b.clip);
    if (da < 0.0 && db < 0.0) return ClipOutcome::outside;
    if (da < 0.0) t0 = std::max(t0, da / (da - db));
    if (db < 0.0) t1 = std::min(t1, da / (da - db));
  }
  if (t0 >= t1) return ClipOutcome::outside;
  a_out = t0 > 0.0 ? lerp(a, b, t0, varying_count) : a;
  b_out = t1 < 1.0 ? lerp(a, b, t1, varying_count) : b;
  return ClipOutcome::clipped;
}

}  // namespace sheen::cpu
