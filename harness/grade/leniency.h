#pragma once
// Compiler leniency (docs/grading.md, "Leniency"). The course graded on
// NVIDIA, whose compiler accepts much more than GLSL 1.10; Mesa is strict
// (original-harness.md, "GLSL dialect"). A task that does not compile as
// written is retried with these rewrites, in this order, and the first that
// compiles is used:
//   1. as written                          "none"
//   2. #version 120 prepended              "version 120"
//   3. #version 150 compatibility          "version 150 compatibility"
//   4. written varyings copied             "varying copy"
//   5. 4 + #version 120                    "varying copy + version 120"
//   6. 4 + #version 150 compatibility      "varying copy + version 150 compatibility"
//   7-12. each of 1-6 again with NVIDIA's implicit conversions made explicit,
//      driven by that variant's own error log: "implicit conversions",
//      "implicit conversions + version 120", ..., "varying copy + implicit
//      conversions + version 150 compatibility"
// A rewrite that leaves both sources unchanged is skipped.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gl/gl_renderer.h"

namespace sheen {

struct ShaderVariant {
  std::string leniency;  // "none", "version 120", ...
  ShaderPair shaders;
};

// Both texts equal (paths aside).
bool same_sources(const ShaderPair& a, const ShaderPair& b);

// strict: only the original.
std::vector<ShaderVariant> shader_variants(const ShaderPair& original, bool strict);

// True if a #version directive is present (comments ignored).
bool has_version_directive(const std::string& source);

// `#version VERSION` prepended to an unversioned source; a versioned one is
// returned unchanged.
std::string with_version(const std::string& source, const std::string& version);

// A fragment shader may not assign to a varying (GLSL 1.10 section 4.3.6);
// NVIDIA accepts it and the write takes effect for the rest of the
// invocation. Each varying the source writes gets a private global copy
// (`vec3 sheen_x;` after its declaration), initialised from the varying at
// the start of main(), and every later use of the name reads the copy.
// Comments are blanked (line numbers are kept). Unchanged if no varying is
// written, if a written one is an array, or if there is no main().
std::string copy_written_varyings(const std::string& fragment_source);

// NVIDIA converts implicitly where GLSL (every version) and Mesa refuse: a
// vec4 assigned to a vec3 drops w, a float assigned to a vector splats, a
// vector assigned to a float takes .x. Each of Mesa's "initializer|value of
// type R cannot be assigned to variable of type L" errors in `log` with such
// a pair (float/vec2/vec3/vec4, narrowing or splat) gets its right-hand side
// wrapped in the constructor L(...), which GLSL 1.10 section 5.4.1 defines as
// exactly that conversion (float(v) is v.x). A declaration on the named line
// of type L gets every initializer wrapped (L(x) of an L is x); an
// assignment is the one nearest the log's column. Comments are skipped, line
// numbers kept. Unchanged if the log names no such error.
std::string make_conversions_explicit(const std::string& source, const std::string& log);

// Compiles, links and renders one pair, or throws ShaderError.
using ShaderAttempt = std::function<void(const ShaderPair&)>;

struct LeniencyOutcome {
  std::optional<ShaderVariant> accepted;      // nullopt: no variant compiled
  std::optional<ShaderError> original_error;  // the sources as written failed
};

// The whole retry: `attempt` on each of shader_variants(original, strict) in
// order; then (not strict) each failed variant again with its conversions
// made explicit from its log, recompiled, up to kConversionRounds rounds (a
// round fixes what the log names, e.g. the vertex shader before Mesa gets to
// the fragment shader). The first variant `attempt` accepts wins.
constexpr int kConversionRounds = 4;
LeniencyOutcome first_accepted_variant(const ShaderPair& original, bool strict, const ShaderAttempt& attempt);

}  // namespace sheen
