#include "report/check_junit.h"

#include <string>

namespace sheen {
namespace fs = std::filesystem;
namespace {

std::string classname(const SceneCheck& c) {
  std::string folder = fs::path(c.relative).parent_path().string();
  for (char& ch : folder)
    if (ch == '/') ch = '.';
  return folder.empty() ? "check" : "check." + folder;
}

// The pictures check_scene wrote for this scene, in the order a reader
// compares them.
std::vector<fs::path> artefacts(const SceneCheck& c, const fs::path& out_dir) {
  std::vector<fs::path> found;
  for (const char* name : {"gpu.png", "gpu.exr", "golden.png", "golden.exr", "mask.png", "diff.png"}) {
    const fs::path file = out_dir / c.relative / name;
    std::error_code ignored;
    if (fs::is_regular_file(file, ignored)) found.push_back(file);
  }
  return found;
}

JunitCase scene_case(const SceneCheck& c, const fs::path& out_dir, bool warn_fails) {
  JunitCase k;
  k.classname = classname(c);
  k.name = fs::path(c.relative).filename().string();
  k.seconds = c.ms / 1000.0;
  if (c.verdict == Verdict::fail || (warn_fails && c.verdict == Verdict::warn)) {
    const char* verdict = c.verdict == Verdict::fail ? "FAIL" : "WARN";
    k.failure = JunitFailure{verdict, check_detail(c), check_detail(c) + "\nscene: " + c.scene_file};
  }
  else if (c.verdict == Verdict::warn)
    k.output = "WARN: " + check_detail(c) + "\n";
  if (c.verdict != Verdict::pass) k.attachments = artefacts(c, out_dir);
  return k;
}

}  // namespace

JunitSuite check_junit_suite(const std::vector<SceneCheck>& checks, const fs::path& out_dir, bool warn_fails) {
  JunitSuite suite{"sheen check", {}};
  for (const auto& c : checks) suite.cases.push_back(scene_case(c, out_dir, warn_fails));
  return suite;
}

}  // namespace sheen
