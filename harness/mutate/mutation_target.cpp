#include "mutate/mutation_target.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>

#include "gl/gl_renderer.h"
#include "grade/glsl_tokens.h"
#include "scene/scene_file.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;

namespace {

struct SceneShaders {
  fs::path file;
  std::string vertex, fragment;
};

std::vector<SceneShaders> judged_scenes(const fs::path& scenes_root) {
  std::vector<SceneShaders> scenes;
  for (const char* folder : kMutationSceneFolders) {
    const fs::path dir = scenes_root / folder;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      const Scene scene = load_scene(entry.path());
      scenes.push_back({entry.path(), scene.vertex_shader, scene.fragment_shader});
    }
  }
  std::sort(scenes.begin(), scenes.end(), [](const auto& a, const auto& b) { return a.file < b.file; });
  return scenes;
}

// The varyings a vertex shader declares (`varying vec3 a, b;`).
std::vector<std::string> declared_varyings(const std::string& source) {
  const CodeTokens t(source);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!t.is(i, "varying")) continue;
    for (std::size_t j = i + 2; j < t.size() && !t.is(j, ";"); ++j)
      if (t.is_identifier(j)) names.emplace_back(t.spelling(j));
  }
  return names;
}

std::size_t varyings_read(const std::vector<std::string>& varyings, const fs::path& fragment) {
  const std::string text = read_shader_file(fragment).text;
  return static_cast<std::size_t>(std::count_if(varyings.begin(), varyings.end(),
                                                [&](const std::string& v) { return mentions_identifier(text, v); }));
}

// The vertex shader's target: judged with the task reading most of its
// varyings (the last of equals), so that every output it writes is seen.
MutationTarget vertex_target(const fs::path& glsl_dir, const std::string& vertex,
                             const std::vector<MutationTarget>& tasks, const std::vector<SceneShaders>& scenes) {
  const auto varyings = declared_varyings(read_shader_file(glsl_dir / vertex).text);
  const MutationTarget* best = &tasks.front();
  std::size_t most = 0;
  for (const MutationTarget& task : tasks) {
    const std::size_t read = varyings_read(varyings, task.shader);
    if (read >= most) best = &task, most = read;
  }
  MutationTarget target{fs::path(vertex).stem().string(), best->task, glsl_dir / vertex, ShaderStage::vertex, {}};
  for (const fs::path& scene : best->scenes)
    for (const SceneShaders& s : scenes)
      if (s.file == scene && s.vertex == vertex) target.scenes.push_back(scene);
  return target;
}

}  // namespace

std::vector<MutationTarget> mutation_targets(const fs::path& glsl_dir, const fs::path& scenes_root) {
  const std::vector<SceneShaders> scenes = judged_scenes(scenes_root);
  std::map<std::string, MutationTarget> by_fragment;
  std::map<std::string, int> vertex_uses;
  for (const SceneShaders& s : scenes) {
    const std::string stem = fs::path(s.fragment).stem().string();
    if (stem.size() < 3 || !std::isdigit(static_cast<unsigned char>(stem[0])) ||
        !std::isdigit(static_cast<unsigned char>(stem[1])) || stem[2] != '_')
      continue;
    MutationTarget& t = by_fragment[stem];
    if (t.name.empty()) t = {stem, stem, glsl_dir / s.fragment, ShaderStage::fragment, {}};
    t.scenes.push_back(s.file);
    ++vertex_uses[s.vertex];
  }
  if (by_fragment.empty())
    throw Error(ExitCode::input, fmt::format("{}: no task scenes (NN_*.frag) under tasks/, suite/ or grading/",
                                             scenes_root.string()));
  std::vector<MutationTarget> targets;
  for (auto& [stem, target] : by_fragment) targets.push_back(std::move(target));
  const auto vertex = std::max_element(vertex_uses.begin(), vertex_uses.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
  targets.push_back(vertex_target(glsl_dir, vertex->first, targets, scenes));
  return targets;
}

bool names_target(const std::string& entry, const MutationTarget& target) {
  return entry == target.name || entry == target.shader.filename().string() ||
         (target.stage == ShaderStage::fragment && entry == target.name.substr(0, 2));
}

}  // namespace sheen
