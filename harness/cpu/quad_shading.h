#pragma once
// Fragment processing of one 2x2 quad (GL 4.5 compat 14.6.1, 15, 17.3.4):
// depth for the covered fragments and the depth test GL_LESS against the
// double depth buffer; perspective-correct varyings for all four fragments
// (helpers get the values the primitive's interpolation extrapolates to
// their centres); the fragment twin run in lockstep stages for the texture
// derivatives (quad_textures.h); colour and depth written for the covered
// fragments that passed. No blending, no dithering (17.3.5, 17.3.10 off).
//
// The depth test runs before the twin here; the result is the same as GL's
// order (15 then 17.3.4) because the twins neither discard nor write depth.
#include <array>

#include "cpu/draw_state.h"
#include "cpu/framebuffer.h"
#include "cpu/line_rasterizer.h"
#include "cpu/quad_textures.h"
#include "cpu/rasterizer.h"

namespace sheen::cpu {

// One fragment's interpolated varyings.
using FragmentVaryings = std::array<double, kMaxVaryings>;

// Fragments 0, 1, 2 give every texture call's derivatives (quad_textures.h).
inline constexpr unsigned kDerivativeFragments = 0x7;

// Runs the lockstep stages of quad_textures.h for the `needed` fragments of
// a quad (bit k: fragment k); returns the number of texture calls per
// fragment. Each call is resolved for them while a later call may need its
// result, and for `shaded` ones only at the last. The caller then runs the
// twin once more per shaded fragment (stage = the returned count) for its
// colour. The exact renderer shares it (exact/exact_shading.cpp).
int run_texture_stages(const DrawState& draw, const std::array<FragmentVaryings, 4>& varyings, unsigned needed,
                       unsigned shaded, QuadTextures& textures);

// A triangle's quad (rasterizer.h).
void shade_quad(const Quad& quad, const RasterTriangle& triangle, const DrawState& draw, Framebuffer& fb,
                QuadTextures& textures);

// A line's quad at even (x, y); mask bit k: fragment k (rasterizer.h's
// order) is one of the line's. Varyings and depth per 14.5.1 from
// line_parameter: perspective-correct, depth linear in t.
void shade_line_quad(int x, int y, unsigned mask, const RasterLine& line, const DrawState& draw,
                     Framebuffer& fb, QuadTextures& textures);

}  // namespace sheen::cpu
