#pragma once
// Runs the mutants on their targets' scenes (docs/sensitivity.md): each
// worker thread has its own GL context; the unmodified shaders' pictures are
// rendered once and shared; each mutant is compiled once, rendered on every
// scene of its target, and judged against each golden exactly as
// `sheen check` judges (golden/check_compare.h).
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "assets/asset_library.h"
#include "compare/compare.h"
#include "gl/gl_renderer.h"
#include "golden/golden_paths.h"
#include "mutate/mutation.h"
#include "mutate/mutation_target.h"
#include "mutate/picture_effect.h"
#include "util/data_dir.h"

namespace sheen {

struct MutateOptions {
  std::vector<std::string> tasks;             // --tasks: empty for all targets
  std::vector<MutationOperator> operators;    // --operators: empty for all
  int jobs = 1;                               // worker threads, one GL context each
  int sample = 1;                             // every k-th mutant of the selection
  GpuSelection gpu;
  std::filesystem::path glsl_dir = data_path("glsl");
  GoldenRoots roots;
  AssetOptions assets;
  bool ignore_envelope = false;               // as check --no-envelope
  bool allow_warn = false;                    // as check --allow-warn: a WARN does not fail check
};

struct SceneOutcome {
  std::string scene;  // "suite/02_diffuse_red_light"
  Verdict verdict = Verdict::fail;
  bool fails_check = true;  // the verdict fails `sheen check` (golden/check_compare.h check_passes)
  std::string status;  // why there was no comparison (GL error, no golden); "" otherwise
  PictureEffect effect;
  double max_error = 0.0;           // check's tier-1 maximum against the golden
  std::int64_t pixels_failing = 0;  // check's failing pixels after tier 2
};

struct MutantOutcome {
  std::string id;      // "02_diffuse#17": target and index among all of its mutants
  std::string target;  // "02_diffuse" or "torus"
  std::string task;
  Mutation mutation;
  std::string description;
  bool compiles = true;
  std::string compile_error;  // the driver's first line
  std::vector<SceneOutcome> scenes;

  bool equivalent() const;  // compiles and no pixel changes in any scene
  bool visible() const;     // some scene's effect is_visible()
  int scenes_with(Verdict verdict) const;
  int scenes_failing_check() const;
  bool killed() const { return scenes_failing_check() > 0; }  // `sheen check` would exit 1
  double max_effect() const;
};

struct MutateRun {
  DriverInfo driver;
  std::vector<MutantOutcome> mutants;     // in generation order
  std::vector<SceneOutcome> references;   // the unmodified shaders against the goldens
  int targets = 0;
  double seconds = 0.0;
};

// Error(usage) for a --tasks entry that names no target (before anything
// is rendered or written).
void check_task_names(const MutateOptions& options);
// progress: a line now and then. Entries of options.tasks that name no
// target select nothing. Error(no_context) without a GL context.
MutateRun run_mutants(const MutateOptions& options, std::ostream& progress);

}  // namespace sheen
