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
// A rewrite that leaves both sources unchanged is skipped.
#include <string>
#include <vector>

#include "gl/gl_renderer.h"

namespace sheen {

struct ShaderVariant {
  std::string leniency;  // "none", "version 120", ...
  ShaderPair shaders;
};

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

}  // namespace sheen
