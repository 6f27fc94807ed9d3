#pragma once
// The fragment twins' entry for one 2x2 quad of plain per-fragment values
// (the plain reference and the exact renderer): a GPU runs a quad's four
// fragments in lockstep (GL 4.5 compat 15.2.3), and so do the twins
// (cpu/twins/glsl_quad.h, one lane per fragment), so that every texture call
// sees the four coordinates its derivatives come from, dependent reads
// included. Fragment f is lane f; with two quads per lane vector (lanes.h)
// the second quad's lanes repeat the first and shade nothing.
#include <array>

#include <glm/glm.hpp>

#include "cpu/draw_state.h"
#include "cpu/quad_textures.h"
#include "cpu/shaded_vertex.h"

namespace sheen::cpu::plain {

using FragmentVaryings = std::array<double, kMaxVaryings>;

// Fragment f's gl_FragColor (f in rasterizer.h's order: 0 and 1 on the lower
// row, 2 and 3 above), for fragments whose varyings are varyings[f]; bit f of
// `shaded`: fragment f reaches the framebuffer (the others are helpers).
// std::logic_error if the twin makes other than its declared texture calls.
std::array<glm::dvec4, 4> run_twin_on_quad(const DrawState& draw, const std::array<FragmentVaryings, 4>& varyings,
                                           unsigned shaded, QuadTextures& textures);

}  // namespace sheen::cpu::plain
