#include "golden/golden_paths.h"

#include <algorithm>

#include "util/data_dir.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;

namespace {

fs::path normal_absolute(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

// `p` relative to `root`, or empty if p is not below root.
fs::path relative_below(const fs::path& p, const fs::path& root) {
  const fs::path rel = normal_absolute(p).lexically_relative(normal_absolute(root));
  return rel.empty() || *rel.begin() == ".." ? fs::path() : rel;
}

std::vector<fs::path> json_files_below(const fs::path& dir) {
  require_data_found(dir);
  if (!fs::is_directory(dir)) throw Error(ExitCode::input, dir.string() + ": no such scenes folder");
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// scenes/stress/ holds `sheen stress`'s extreme scenes, which have no goldens
// (docs/stress.md): the default walk of the scenes root leaves it out.
std::vector<fs::path> default_scene_files(const fs::path& scenes_root) {
  std::vector<fs::path> files = json_files_below(scenes_root);
  const fs::path stress = scenes_root / "stress";
  std::erase_if(files, [&stress](const fs::path& f) { return !relative_below(f, stress).empty(); });
  return files;
}

// A scene argument as found: as given, or, for a relative path that names
// nothing in the working directory, the same path in the data folder (so
// `sheen check scenes/tasks/00_red.json` works from anywhere).
fs::path resolve_scene_argument(const std::string& arg) {
  require_data_found(arg);
  if (fs::exists(arg)) return arg;
  const fs::path in_data = data_dir().dir / arg;
  if (fs::path(arg).is_relative() && !data_dir().dir.empty() && fs::exists(in_data)) return in_data;
  throw Error(ExitCode::input, arg + ": no such scene file or folder");
}

}  // namespace

GoldenPaths golden_files(const fs::path& root, const std::string& relative, OutputFormat format) {
  GoldenPaths paths;
  paths.relative = relative;
  const fs::path base = root / relative;
  paths.image = base;
  paths.image += format == OutputFormat::exr ? ".exr" : ".png";
  paths.sidecar = base;
  paths.sidecar += ".json";
  paths.envelope = base;
  paths.envelope += ".envelope.png";
  return paths;
}

GoldenPaths golden_paths(const fs::path& scene_file, OutputFormat format, const GoldenRoots& roots) {
  require_data_found(roots.scenes);
  require_data_found(roots.golden);
  const fs::path relative = relative_below(scene_file, roots.scenes);
  if (relative.empty())
    throw Error(ExitCode::input, scene_file.string() + ": not under the scenes root " + roots.scenes.string() +
                                     " (use --scenes-root)");
  fs::path stem = relative;
  stem.replace_extension();
  GoldenPaths paths = golden_files(roots.golden, stem.generic_string(), format);
  paths.scene_file = scene_file;
  return paths;
}

std::vector<fs::path> collect_scene_files(const std::vector<std::string>& args, const fs::path& scenes_root) {
  if (args.empty()) return default_scene_files(scenes_root);
  std::vector<fs::path> files;
  for (const auto& given : args) {
    const fs::path arg = resolve_scene_argument(given);
    if (fs::is_directory(arg)) {
      const auto below = json_files_below(arg);
      files.insert(files.end(), below.begin(), below.end());
    } else {
      files.push_back(arg);
    }
  }
  return files;
}

std::vector<fs::path> collect_golden_scene_files(const std::vector<std::string>& args, const GoldenRoots& roots) {
  require_data_found(roots.scenes);
  require_data_found(roots.golden);
  std::vector<fs::path> files = collect_scene_files(args, roots.scenes);
  for (const auto& file : files) {
    if (relative_below(file, roots.scenes).empty())
      throw Error(ExitCode::usage, file.string() + ": not under the scenes root " + roots.scenes.string() +
                                       " (give a scene below it, or --scenes-root)");
  }
  return files;
}

}  // namespace sheen
