#pragma once
// What the benchmark mutates and where it judges the mutants: each task's
// fragment shader (glsl/NN_*.frag) on its task's scenes, and the vertex
// shader on the scenes of the task that reads most of its varyings.
#include <filesystem>
#include <string>
#include <vector>

namespace sheen {

enum class ShaderStage { vertex, fragment };

struct MutationTarget {
  std::string name;                 // "02_diffuse", or "torus" for glsl/torus.vert
  std::string task;                 // the task whose scenes judge it: "02_diffuse"
  std::filesystem::path shader;     // the mutated file
  ShaderStage stage = ShaderStage::fragment;
  std::vector<std::filesystem::path> scenes;  // sorted
};

// The scene folders whose scenes judge mutants (they have goldens).
inline constexpr const char* kMutationSceneFolders[] = {"tasks", "suite", "grading"};

// Every task of glsl_dir (NN_*.frag with a scene under the folders above)
// in task order, then the vertex shader the scenes use. Error(input) if
// there is no task.
std::vector<MutationTarget> mutation_targets(const std::filesystem::path& glsl_dir,
                                             const std::filesystem::path& scenes_root);
// Whether a --tasks entry names the target: its name, its "NN" or the
// vertex shader's file name.
bool names_target(const std::string& entry, const MutationTarget& target);

}  // namespace sheen
