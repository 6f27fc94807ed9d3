// Endless loops (grade/loop_counter.h): the rewrite, and on Mesa that a loop
// reaching llvmpipe's cap marks its pixels while loops that end draw exactly
// the picture they drew without the counter.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "assets/asset_library.h"
#include "gl/gl_renderer.h"
#include "grade/loop_counter.h"
#include "test_paths.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;

ShaderSource reference_vertex() { return read_shader_file(fs::path(SHEEN_SOURCE_DIR) / "glsl/torus.vert"); }

const char* kHeader = "uniform vec4 LMd;\nvarying vec3 lightDirection;\n";

ShaderPair with_fragment(const std::string& body) { return {reference_vertex(), {"loop.frag", kHeader + body}}; }

ImageF render(const ShaderPair& pair, OutputFormat format = OutputFormat::exr) {
  static AssetLibrary assets;
  static GlRenderer renderer(GpuSelection{}, assets);
  Scene scene;
  scene.width = 64;
  scene.height = 48;
  scene.format = format;
  return renderer.render(scene, pair).image;
}

long long count_lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

TEST(LoopCounter, ConditionsAreCountedAndLinesKept) {
  const std::string src =
      "#version 120\n// for (;;) in a comment\nvoid main() {\n  for (int i = 0; i < 4; ++i) {}\n  for (;;) break;\n"
      "  while (f(x, (y))) {}\n  do {} while (b);\n}\n";
  const ShaderPair out = with_loop_counters({reference_vertex(), {"f", src}});
  const std::string& f = out.fragment.text;
  EXPECT_TRUE(f.starts_with("#version 120\nint sheen_loop_iterations;")) << f;
  EXPECT_NE(f.find("for (int i = 0; (i < 4) && sheen_loop_tick(); ++i)"), std::string::npos) << f;
  EXPECT_NE(f.find("for (; sheen_loop_tick();) break;"), std::string::npos) << f;
  EXPECT_NE(f.find("while ((f(x, (y))) && sheen_loop_tick())"), std::string::npos) << f;
  EXPECT_NE(f.find("while ((b) && sheen_loop_tick());"), std::string::npos) << f;
  EXPECT_NE(f.find("// for (;;) in a comment\nvoid sheen_main() {"), std::string::npos) << f;
  EXPECT_NE(f.find("if (sheen_loop_iterations >= 65535) gl_FragColor ="), std::string::npos) << f;
  // Every original line keeps its number; the wrapper comes after them.
  EXPECT_EQ(count_lines(f.substr(0, f.find("\nvoid main()"))), count_lines(src));
  EXPECT_EQ(out.vertex.text, reference_vertex().text);  // no loop there: unchanged
  const ShaderPair none = with_fragment("void main() { gl_FragColor = LMd; }");
  EXPECT_EQ(with_loop_counters(none).fragment.text, none.fragment.text);
}

TEST(LoopCounter, EndingLoopsDrawTheSamePicture) {
  const ShaderPair pair = with_fragment(
      "void main() {\n  vec3 c = vec3(0.0);\n  for (int i = 0; i < 8; ++i) c += 0.1 * normalize(lightDirection);\n"
      "  float k = 0.0;\n  while (k < 3000.0) k += 1.0;\n  do { c *= 0.9; } while (c.x > 0.5);\n"
      "  gl_FragColor = vec4(c * k / 3000.0, 1.0) * LMd;\n}\n");
  const ShaderPair counted = with_loop_counters(pair);
  ASSERT_NE(counted.fragment.text, pair.fragment.text);
  for (OutputFormat format : {OutputFormat::exr, OutputFormat::png}) {
    const ImageF plain = render(pair, format);
    const ImageF with_counter = render(counted, format);
    EXPECT_EQ(plain.pixels, with_counter.pixels);  // bit for bit
    EXPECT_EQ(count_loop_capped_pixels(with_counter), 0);
  }
}

TEST(LoopCounter, EndlessFragmentLoopsMarkTheirPixels) {
  for (const char* loop : {"for (;;) c += 0.001;", "while (c >= 0.0) c += 1.0;", "do { c += 1.0; } while (true);",
                           "for (int i = 0; i < 2; ++i) for (float j = 0.0; j < 40000.0; j += 1.0) c += 0.5;"}) {
    const ShaderPair pair = with_fragment(std::string("void main() { float c = 0.0; ") + loop +
                                          " gl_FragColor = vec4(c) * LMd; }\n");
    const ImageF image = render(with_loop_counters(pair));
    const long long capped = count_loop_capped_pixels(image);
    EXPECT_GT(capped, 100) << loop;
    EXPECT_LT(capped, 64 * 48) << loop;  // the torus's pixels only, not the background
  }
}

TEST(LoopCounter, EndlessVertexLoopMarksItsTriangles) {
  ShaderSource vertex = reference_vertex();
  const std::size_t body = vertex.text.find("void main()\n{") + 13;
  vertex.text.insert(body, " float spin = 0.0; while (spin >= 0.0) spin += 1.0;");
  const ShaderPair pair{vertex, {"f.frag", "uniform vec4 LMd;\nvoid main() { gl_FragColor = LMd; }\n"}};
  const ShaderPair counted = with_loop_counters(pair);
  EXPECT_NE(counted.fragment.text.find("sheen_vertex_loop_capped > 0.0"), std::string::npos) << counted.fragment.text;
  EXPECT_GT(count_loop_capped_pixels(render(counted)), 100);
}

}  // namespace
}  // namespace sheen
