#pragma once
// Primitive clipping, GL 4.5 compatibility spec 13.5: a triangle is clipped
// against the near and far planes of the clip volume (-w <= z <= w) and a
// guard band |x|, |y| <= kGuardBand * w. The guard band is not a GL plane: it
// only keeps snapped fixed-point window coordinates small enough for int64
// edge functions (rasterizer.h); what it cuts lies far outside the viewport.
// New vertices interpolate position and varyings linearly in clip space (13.5,
// "the value of t is used to clip colour and texture coordinates").
#include <vector>

#include "cpu/shaded_vertex.h"

namespace sheen::cpu {

inline constexpr double kGuardBand = 16.0;

enum class ClipOutcome { inside, outside, clipped };

// Bit i set: `clip` lies outside plane i of the six (near, far, then the
// guard band's -x, +x, -y, +y). A triangle whose three codes are 0 is inside
// (clip_triangle returns `inside`); one whose codes share a bit is outside.
unsigned clip_outcode(const glm::dvec4& clip);

// Clips triangle (a, b, c). Only for `clipped` is `polygon` set (replaced):
// the convex remainder in the triangle's winding order, at least 3 vertices.
// `varying_count` limits the interpolated varyings.
ClipOutcome clip_triangle(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c,
                          int varying_count, std::vector<ShadedVertex>& polygon);

// Clips segment (a, b) against the same planes (13.5, line clipping). For
// `clipped`, a_out and b_out are the visible part's ends (in a -> b order).
ClipOutcome clip_line(const ShadedVertex& a, const ShadedVertex& b, int varying_count, ShadedVertex& a_out,
                      ShadedVertex& b_out);

}  // namespace sheen::cpu
