#pragma once
// Where a scene's golden lives: golden/ mirrors scenes/, so
// scenes/tasks/02_diffuse.json -> golden/tasks/02_diffuse.png (.exr for float
// scenes) + golden/tasks/02_diffuse.json (the sidecar) +
// golden/tasks/02_diffuse.envelope.png (the tolerance envelope). docs/golden.md.
#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "util/data_dir.h"

namespace sheen {

struct GoldenRoots {
  std::filesystem::path scenes = data_path("scenes");
  std::filesystem::path golden = data_path("golden");
};

struct GoldenPaths {
  std::filesystem::path scene_file;  // as given
  std::string relative;              // "tasks/02_diffuse": scene path under the root, no extension
  std::filesystem::path image;       // golden/tasks/02_diffuse.png or .exr
  std::filesystem::path sidecar;     // golden/tasks/02_diffuse.json
  std::filesystem::path envelope;    // golden/tasks/02_diffuse.envelope.png (tolerance envelope)
};

// The files of a golden named `relative` ("tasks/02_diffuse") under `root`
// (scene_file left empty): the naming both golden/ and grade's variant cache use.
GoldenPaths golden_files(const std::filesystem::path& root, const std::string& relative, OutputFormat format);

// Error(input) if scene_file is not under roots.scenes.
GoldenPaths golden_paths(const std::filesystem::path& scene_file, OutputFormat format, const GoldenRoots& roots);

// Each argument is a scene file (kept in order) or a folder (every *.json
// below it, sorted); no arguments means the scenes root. A relative argument
// that names nothing in the working directory is looked up in the data folder
// (util/data_dir.h). Error(input) for an argument found in neither.
std::vector<std::filesystem::path> collect_scene_files(const std::vector<std::string>& args,
                                                       const std::filesystem::path& scenes_root);

// collect_scene_files, for commands that judge scenes by their goldens (check,
// golden): Error(usage) before anything runs for a scene that is not under
// roots.scenes, since it has no golden path.
std::vector<std::filesystem::path> collect_golden_scene_files(const std::vector<std::string>& args,
                                                              const GoldenRoots& roots);

}  // namespace sheen
