// `sheen check`: GPU (llvmpipe under ctest) against goldens of the CPU reference.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "golden_test_util.h"
#include "image/image_io.h"
#include "test_paths.h"

namespace sheen {
namespace {
using namespace golden_test;

std::string out_arg(const Workspace& w) { return "--out " + w.out().string(); }

TEST(CheckCli, PassesOnAFreshGoldenOfTheCpuReference) {
  Workspace w;
  w.add_scene("t/tiny.json", tiny_scene());
  ASSERT_EQ(w.sheen("golden", "").code, 0);
  const RunResult r = w.sheen("check", out_arg(w));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("driver: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("PASS"), std::string::npos) << r.output;
  const nlohmann::json results = nlohmann::json::parse(read_file(w.out() / "results.json"));
  EXPECT_TRUE(results["passed"].get<bool>());
  ASSERT_EQ(results["scenes"].size(), 1u);
  EXPECT_EQ(results["scenes"][0]["verdict"], "PASS");
  EXPECT_FALSE(results["driver"]["renderer"].get<std::string>().empty());
  EXPECT_FALSE(fs::exists(w.out() / "t/tiny"));  // no artefacts for a PASS
}

// `sheen render`'s --set takes one value per occurrence: a scene after it
// stays a scene (it used to be read as one more override).
TEST(RenderCli, SetBeforeASceneLeavesTheSceneAScene) {
  Workspace w;
  const fs::path scene = w.add_scene("tiny.json", tiny_scene());
  const fs::path log = w.root() / "render.txt";
  const std::string line = std::string(SHEEN_BINARY) + " render --set image.width=32 --set image.height=24 " +
                           scene.string() + " -o " + (w.out() / "tiny.png").string() + " >" + log.string() + " 2>&1";
  const int status = std::system(line.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_file(log);
  const Image8 image = read_image8(w.out() / "tiny.png");
  EXPECT_EQ(image.width, 32);
  EXPECT_EQ(image.height, 24);
}

TEST(CheckCli, VisiblyDifferentGoldenFailsWithArtefacts) {
  Workspace w;
  const fs::path scene = w.add_scene("tiny.json", tiny_scene());
  ASSERT_EQ(w.sheen("golden", "").code, 0);
  write_png(w.golden() / "tiny.png", Image8(64, 48, 3, 255));
  const RunResult r = w.sheen("check", out_arg(w) + " " + scene.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("golden --update"), std::string::npos) << r.output;
  for (const char* name : {"gpu.png", "golden.png", "mask.png", "diff.png", "envelope.png", "result.json"})
    EXPECT_TRUE(fs::exists(w.out() / "tiny" / name)) << name;
  const nlohmann::json result = nlohmann::json::parse(read_file(w.out() / "tiny/result.json"));
  EXPECT_EQ(result["verdict"], "FAIL");
  EXPECT_GT(result["metrics"]["pixels_failing"].get<int>(), 0);
  EXPECT_TRUE(result.contains("driver"));
  EXPECT_TRUE(result.contains("tolerances"));
  EXPECT_EQ(result["envelope"], true);
  const RunResult plain = w.sheen("check", out_arg(w) + " --no-envelope " + scene.string());
  EXPECT_EQ(plain.code, 1) << plain.output;
  EXPECT_FALSE(fs::exists(w.out() / "tiny/envelope.png"));
  EXPECT_EQ(nlohmann::json::parse(read_file(w.out() / "tiny/result.json"))["envelope"], false);
}

TEST(CheckCli, MissingGoldenFailsAndSaysHowToMakeIt) {
  Workspace w;
  w.add_scene("tiny.json", tiny_scene());
  const RunResult r = w.sheen("check", out_arg(w));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("no golden"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sheen golden"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(w.out() / "tiny/gpu.png"));
}

TEST(CheckCli, CompileErrorFailsThatSceneOnly) {
  Workspace w;
  const fs::path glsl = w.root() / "glsl";
  const fs::path source = fs::path(SHEEN_SOURCE_DIR) / "glsl";
  fs::create_directories(glsl);
  fs::copy_file(source / "torus.vert", glsl / "torus.vert");
  fs::copy_file(source / "02_diffuse.frag", glsl / "02_diffuse.frag");
  write_file(glsl / "99_broken.frag", "void main() { gl_FragColor = vec4(1.0) + ; }\n");
  w.add_scene("a_good.json", tiny_scene());
  w.add_scene("b_broken.json", tiny_scene("99_broken.frag"));
  ASSERT_EQ(w.sheen("golden", (w.scenes() / "a_good.json").string()).code, 0);
  const RunResult r = w.sheen("check", out_arg(w) + " --glsl " + glsl.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("compile"), std::string::npos) << r.output;
  const nlohmann::json results = nlohmann::json::parse(read_file(w.out() / "results.json"));
  ASSERT_EQ(results["scenes"].size(), 2u);
  EXPECT_EQ(results["scenes"][0]["verdict"], "PASS");
  EXPECT_EQ(results["scenes"][1]["verdict"], "FAIL");
  EXPECT_NE(results["scenes"][1]["status"].get<std::string>().find("99_broken.frag"), std::string::npos);
}

}  // namespace
}  // namespace sheen
