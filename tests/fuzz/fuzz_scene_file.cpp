// libFuzzer harness: the scene parser (scene/scene_file.h), on scene files
// with comments and --set overrides. The input is the scene file's text, then
// optionally a NUL byte and NUL-separated overrides ("key.path=value").
// A finding: a crash, a sanitizer report, or any exception but sheen::Error
// (main.cpp would report it as exit 70, "internal error").
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_file.h"
#include "finding.h"
#include "scratch_dir.h"
#include "split_input.h"
#include "util/error.h"

namespace {

std::vector<sheen::SceneOverride> parse_overrides(const std::vector<std::string>& parts) {
  std::vector<sheen::SceneOverride> overrides;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    try {
      overrides.push_back(sheen::parse_override(parts[i]));
    } catch (const sheen::Error&) {  // a bad --set: usage error, skipped
    }
  }
  return overrides;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = sheen::fuzz::split_input(data, size, '\0');
  const std::string& text = parts.front();
  const auto file = sheen::fuzz::write_scratch_file(
      "scene.json", reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  try {
    const sheen::Scene scene = sheen::load_scene(file, parse_overrides(parts));
    // An accepted scene is one the renderers can draw (docs/scenes.md).
    if (scene.width < 1 || scene.height < 1 || scene.msaa_samples < 1) {
      sheen::fuzz::finding("accepted a scene of " + std::to_string(scene.width) + " x " +
                           std::to_string(scene.height) + ", " + std::to_string(scene.msaa_samples) + " samples");
    }
  } catch (const sheen::Error&) {
    // A refused scene: the documented outcome (exit 3).
  } catch (const std::exception& e) {
    sheen::fuzz::finding(std::string("the scene parser threw ") + e.what() + " (exit 70 in sheen)");
  }
  return 0;
}
