// Each construct of original-harness.md's compiler table, through the
// grader's leniency retries (harness/grade/leniency.h) on Mesa: which retry
// first compiles and links, or none. The three implicit vector conversions
// NVIDIA accepts are not rewritten yet (docs/grading.md): they stay compile
// errors here, and these tests pin that down until they are handled.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "gl/egl_context.h"
#include "gl/gl_program.h"
#include "grade/leniency.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;

ShaderSource reference_vertex() {
  return read_shader_file(fs::path(SHEEN_SOURCE_DIR) / "glsl/torus.vert");
}

// The leniency of the first variant that compiles and links, or nullopt.
std::optional<std::string> first_compiling(const ShaderPair& pair) {
  static EglContext context{GpuSelection{}};
  context.make_current();
  for (const ShaderVariant& v : shader_variants(pair, /*strict=*/false)) {
    try {
      GlProgram program(v.shaders, "parametric");
      return v.leniency;
    } catch (const ShaderError&) {
    }
  }
  return std::nullopt;
}

std::optional<std::string> fragment(const std::string& body) {
  return first_compiling({reference_vertex(), {"construct.frag", body}});
}

const char* kHeader = "uniform vec4 LMa;\nvarying vec3 lightDirection;\nvarying vec3 c0, c1, c2;\n";

TEST(LeniencyConstructs, TransposeNeedsVersion120) {
  EXPECT_EQ(fragment(std::string(kHeader) +
                     "void main() { mat3 M = transpose(mat3(c0, c1, c2)); gl_FragColor = vec4(M * lightDirection, 1.0); }"),
            "version 120");
}

TEST(LeniencyConstructs, InverseNeeds150Compatibility) {
  EXPECT_EQ(fragment(std::string(kHeader) +
                     "void main() { mat3 M = inverse(mat3(c0, c1, c2)); gl_FragColor = vec4(M * lightDirection, 1.0); }"),
            "version 150 compatibility");
}

TEST(LeniencyConstructs, TextureNeeds150Compatibility) {
  EXPECT_EQ(fragment("uniform sampler2D decal;\nvarying vec2 normalMapTexCoord;\n"
                     "void main() { gl_FragColor = texture(decal, normalMapTexCoord); }"),
            "version 150 compatibility");
}

TEST(LeniencyConstructs, IntWhereFloatIsNeededNeedsVersion120) {
  EXPECT_EQ(fragment(std::string(kHeader) + "void main() { float d = max(lightDirection.z, 0); gl_FragColor = LMa * d; }"),
            "version 120");
  EXPECT_EQ(fragment(std::string(kHeader) + "void main() { gl_FragColor = vec4(-1 * lightDirection, 1.0); }"),
            "version 120");
}

TEST(LeniencyConstructs, FloatSuffixCompilesAsWritten) {
  EXPECT_EQ(fragment(std::string(kHeader) + "void main() { gl_FragColor = LMa * 2.f; }"), "none");
}

TEST(LeniencyConstructs, WrittenVaryingNeedsThePrivateCopy) {
  EXPECT_EQ(fragment(std::string(kHeader) +
                     "void main() { lightDirection = normalize(lightDirection); gl_FragColor = vec4(lightDirection, 1.0); }"),
            "varying copy");
}

TEST(LeniencyConstructs, VersionedVertexWithUnversionedFragmentLinksAsWritten) {
  ShaderSource vertex = reference_vertex();
  vertex.text = "#version 130\n" + vertex.text;
  EXPECT_EQ(first_compiling({vertex, {"construct.frag", "void main() { gl_FragColor = vec4(1.0); }"}}), "none");
}

// What NVIDIA rejects stays an error.
TEST(LeniencyConstructs, NvidiaRejectsStayErrors) {
  EXPECT_EQ(fragment(std::string(kHeader) + "void main() { float d = dot(LMa, 1.0); gl_FragColor = LMa * d; }"),
            std::nullopt);
  EXPECT_EQ(fragment(std::string(kHeader) + "void main() { gl_FragColor = vec4(pow(lightDirection, 2.0), 1.0); }"),
            std::nullopt);
}

// Not handled yet (NVIDIA accepts these; Mesa rejects them in every version).
TEST(LeniencyConstructs, ImplicitVectorConversionsAreNotRewrittenYet) {
  EXPECT_EQ(fragment(std::string(kHeader) + "void main() { vec3 v = LMa * 2.0; gl_FragColor = vec4(v, 1.0); }"),
            std::nullopt);
  EXPECT_EQ(fragment(std::string(kHeader) + "void main() { vec3 v = 0.5; gl_FragColor = vec4(v, 1.0); }"),
            std::nullopt);
  EXPECT_EQ(fragment(std::string(kHeader) + "void main() { float f = lightDirection; gl_FragColor = vec4(f); }"),
            std::nullopt);
}

}  // namespace
}  // namespace sheen
