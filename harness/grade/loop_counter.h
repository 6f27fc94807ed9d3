#pragma once
// Endless loops (docs/grading.md, "Statuses"). llvmpipe never runs a loop
// for ever: gallivm's loop limiter (lp_bld_ir_common.c,
// LP_MAX_TGSI_LOOP_ITERATIONS) counts the iterations of all loops of one
// shader invocation together and leaves the loop once they reach 65 535, so
// `for (;;)` "finishes" here where it would hang the course's GPU. To tell,
// the grader renders each scene's float picture (the one it counts NaNs in)
// with every loop of the student's shaders counted: a pixel whose shaders
// (fragment, or vertex of its triangle) ran kLoopIterationCap iterations
// gets a sentinel colour instead of the student's.
#include <string>

#include "gl/gl_renderer.h"
#include "image/image_buf.h"

namespace sheen {

constexpr int kLoopIterationCap = 65535;

// Each `for` and `while` condition (do-while's too) becomes
// `(cond) && sheen_loop_tick()`, which counts one iteration each time the
// body is about to run again, as llvmpipe counts; main() is renamed and
// wrapped by one that writes the sentinel past the cap (a vertex shader
// passes its count on in a varying). Lines keep their numbers. The pair is
// unchanged if neither source has a loop (and a main()).
ShaderPair with_loop_counters(const ShaderPair& shaders);

// Pixels of a float render holding the sentinel colour.
long long count_loop_capped_pixels(const ImageF& image);

}  // namespace sheen
