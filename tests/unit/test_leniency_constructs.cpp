// Each construct of original-harness.md's compiler table, through the
// grader's leniency retries (harness/grade/leniency.h) on Mesa: which retry
// first compiles and links, or none; for NVIDIA's implicit conversions also
// the value the rewritten shader computes (rendered, one torus pixel).
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <optional>

#include "assets/asset_library.h"
#include "gl/egl_context.h"
#include "gl/gl_program.h"
#include "grade/leniency.h"
#include "test_paths.h"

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
  const LeniencyOutcome outcome =
      first_accepted_variant(pair, /*strict=*/false, [](const ShaderPair& p) { GlProgram program(p, "parametric"); });
  if (!outcome.accepted) return std::nullopt;
  return outcome.accepted->leniency;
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

TEST(LeniencyConstructs, WideningStaysAnError) {
  // vec4 v = <vec3>: too few components; no rewrite applies.
  EXPECT_EQ(fragment(std::string(kHeader) + "void main() { vec4 v = lightDirection; gl_FragColor = v; }"),
            std::nullopt);
}

struct Rendered {
  std::optional<std::string> leniency;
  std::array<float, 3> rgb{};
};

// The fragment shader through the grader's retries, rendered as the grader
// does (GlRenderer); the colour of a pixel on the front of the ring.
Rendered render_fragment(const std::string& body, bool strict = false) {
  static AssetLibrary assets;
  static GlRenderer renderer(GpuSelection{}, assets);
  Scene scene;
  scene.width = 64;
  scene.height = 48;
  scene.format = OutputFormat::exr;  // float target: exact values
  Rendered r;
  std::optional<ImageF> image;
  const LeniencyOutcome outcome =
      first_accepted_variant({reference_vertex(), {"construct.frag", std::string(kHeader) + body}}, strict,
                             [&](const ShaderPair& p) { image = renderer.render(scene, p).image; });
  if (!outcome.accepted) return r;
  r.leniency = outcome.accepted->leniency;
  for (int c = 0; c < 3; ++c) r.rgb[static_cast<std::size_t>(c)] = image->at(41, 24, c);  // (1.5, 0, 0.5) on the torus
  return r;
}

void expect_rgb(const Rendered& r, float red, float green, float blue) {
  EXPECT_FLOAT_EQ(r.rgb[0], red);
  EXPECT_FLOAT_EQ(r.rgb[1], green);
  EXPECT_FLOAT_EQ(r.rgb[2], blue);
}

// NVIDIA accepts these; Mesa rejects them in every version. The rewrite
// gives NVIDIA's values: w dropped, a float splatted, a vector's x.
TEST(LeniencyConstructs, Vec4ToVec3DropsW) {
  const Rendered r = render_fragment("void main() { vec3 c = vec4(1.0, 0.5, 0.0, 0.25); gl_FragColor = vec4(c, 1.0); }");
  EXPECT_EQ(r.leniency, "implicit conversions");
  expect_rgb(r, 1.0f, 0.5f, 0.0f);
}

TEST(LeniencyConstructs, FloatToVec3Splats) {
  const Rendered r = render_fragment("void main() { vec3 c = 0.25; gl_FragColor = vec4(c, 1.0); }");
  EXPECT_EQ(r.leniency, "implicit conversions");
  expect_rgb(r, 0.25f, 0.25f, 0.25f);
}

TEST(LeniencyConstructs, Vec3ToFloatTakesX) {
  const Rendered r =
      render_fragment("void main() { float f = vec3(0.25, 0.5, 1.0); gl_FragColor = vec4(f, f, f, 1.0); }");
  EXPECT_EQ(r.leniency, "implicit conversions");
  expect_rgb(r, 0.25f, 0.25f, 0.25f);
}

TEST(LeniencyConstructs, AssignmentsAndVec2AreConvertedToo) {
  const Rendered r = render_fragment(
      "void main()\n{\n  vec3 c;\n  float f;\n  vec2 q = vec4(0.75, 0.5, 0.0, 1.0), s = vec2(0.125);\n"
      "  c = vec4(0.0, 1.0, 0.5, 0.0); f = c; // f = c.x = 0\n  gl_FragColor = vec4(q.x, q.y + f, c.z + s.y, 1.0);\n}\n");
  EXPECT_EQ(r.leniency, "implicit conversions");
  expect_rgb(r, 0.75f, 0.5f, 0.625f);
}

TEST(LeniencyConstructs, ConversionsCombineWithTheOtherRetries) {
  EXPECT_EQ(render_fragment("void main() { vec3 c = vec4(transpose(mat3(0.5))[0], 1.0); gl_FragColor = vec4(c, 1.0); }")
                .leniency,
            "implicit conversions + version 120");
  const Rendered copied = render_fragment(
      "void main() { lightDirection = vec4(0.25, 0.5, 0.75, 1.0); gl_FragColor = vec4(lightDirection, 1.0); }");
  EXPECT_EQ(copied.leniency, "varying copy + implicit conversions");
  expect_rgb(copied, 0.25f, 0.5f, 0.75f);
}

TEST(LeniencyConstructs, StrictCompilesAsWrittenOnly) {
  EXPECT_EQ(render_fragment("void main() { vec3 c = 0.25; gl_FragColor = vec4(c, 1.0); }", /*strict=*/true).leniency,
            std::nullopt);
}

// The rewrite itself, from a log in Mesa's words: each initializer of the
// named declaration, the assignment nearest the column; comments and line
// numbers untouched.
TEST(LeniencyConstructs, RewriteWrapsJustTheRightHandSides) {
  const std::string src =
      "void main() {\n  vec2 q = LMa, r = c0; /* x = y; */ v = LMa * 2.0;\n  f = c0;  w = 1.0;\n}\n";
  const std::string log =
      "0:2(2): error: initializer of type vec4 cannot be assigned to variable of type vec2\n"
      "0:2(2): error: initializer of type vec3 cannot be assigned to variable of type vec2\n"
      "0:2(24): error: value of type vec4 cannot be assigned to variable of type vec3\n"
      "0:3(10): error: value of type float cannot be assigned to variable of type vec3\n"
      "0:4(1): error: value of type vec2 cannot be assigned to variable of type vec3\n";
  EXPECT_EQ(make_conversions_explicit(src, log),
            "void main() {\n  vec2 q = vec2(LMa), r = vec2(c0); /* x = y; */ v = vec3(LMa * 2.0);\n"
            "  f = c0;  w = vec3(1.0);\n}\n");
  EXPECT_EQ(make_conversions_explicit(src, "0:2(2): error: syntax error\n"), src);
}

// A block comment ends at its "*/": the code after it is still seen.
TEST(LeniencyConstructs, CodeAfterABlockCommentIsRewritten) {
  EXPECT_EQ(make_conversions_explicit("/* a */ vec3 v = LMa;\n",
                                      "0:1(2): error: initializer of type vec4 cannot be assigned to variable of type vec3"),
            "/* a */ vec3 v = vec3(LMa);\n");
  const Rendered r = render_fragment(
      "void main() { /* copy */ lightDirection = vec3(0.5); gl_FragColor = vec4(lightDirection, 1.0); }");
  EXPECT_EQ(r.leniency, "varying copy");
  expect_rgb(r, 0.5f, 0.5f, 0.5f);
}

}  // namespace
}  // namespace sheen
