#pragma once
// One task graded in this process: what `sheen grade-task` (the child of
// `sheen grade`) does. Renders torus.vert + the task's fragment shader over
// the task's grading scenes, each compared with its golden under the scene's
// tolerances (a failing one then with the task's accepted variants), plus a
// float render of each for NaN/Inf; a partial or failing task is then
// blamed in the same process (docs/grading.md).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "golden/golden_paths.h"
#include "grade/grade_result.h"

namespace sheen {

struct TaskInput {
  int task = 0;
  std::filesystem::path vertex_file;
  std::filesystem::path fragment_file;
  std::vector<std::filesystem::path> scenes;  // the task's grading scenes
  GoldenRoots roots;
  bool strict = false;             // no leniency
  std::string gpu = "surfaceless";  // --gpu
  // --save: the student's render and error mask of every failing scene and
  // of the first passing one, as SCENE.render.png and SCENE.mask.png (for
  // the HTML report); "" saves nothing.
  std::filesystem::path save_dir;
  // Where variant goldens are cached (grade/variant_cache.h); "" keeps
  // them in memory only.
  std::filesystem::path variant_cache;
  // The reference's torus.vert and fragment shader for blame's two gradings
  // (grade/task_blame.h), made with this process's context and limits; ""
  // blames nothing.
  std::filesystem::path reference_vertex_file;
  std::filesystem::path reference_fragment_file;
  // Given the task's grade before blame starts, so that a child stopped
  // during blame (its CPU limit, a crash) has still said it (may be empty).
  std::function<void(const TaskGrade&)> before_blame;
};

// Where grade_task saves a scene's pictures (kind "render" or "mask").
std::filesystem::path saved_picture(const std::filesystem::path& save_dir, const std::string& scene,
                                    const std::string& kind);

// True for a file name saved_picture gives ("SCENE.render.png",
// "SCENE.mask.png") and for write_file_atomic's temporary files of those:
// the only files a new run removes from a reused --save folder.
bool is_saved_picture_name(const std::string& file_name);

// The grading scenes of task N: roots.scenes/grading/NN_*.json, sorted.
std::vector<std::filesystem::path> grading_scenes(const GoldenRoots& roots, int task);

// Never throws for what a shader does (compile/link errors, GL errors, NaN);
// throws Error(no_context) if there is no GL context, Error(output) if a
// picture (--save) or a cached variant golden could not be written.
TaskGrade grade_task(const TaskInput& input);

}  // namespace sheen
