#pragma once
// One stress scene through the GPU and both references, and its checks
// (docs/stress.md, "Checks"): every value finite, GPU vs raster reference
// within the scene's tolerances and the raster's tolerance envelope, raster
// vs exact within the predicted tessellation error.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compare/compare.h"
#include "gl/gl_renderer.h"
#include "stress/predicted_error.h"

namespace sheen {

struct StressCheck {
  std::string name;                 // "finite", "gpu~raster", "raster~exact"
  Verdict verdict = Verdict::fail;
  double max = 0.0;                 // max_error of a comparison, 0 otherwise
  std::string detail;               // first non-finite value, comparator summary or why not compared
  std::optional<CompareResult> metrics;
  Tolerances tolerances;            // those the comparison used
};

struct StressImages {
  std::optional<ImageF> gpu, raster, exact, envelope;
};

struct SceneStress {
  std::string scene_file;
  std::string name;
  std::string status;  // why the scene could not be checked (load, compile, size); "" otherwise
  PredictedError predicted;
  std::vector<StressCheck> checks;
  StressImages images;  // kept for the artefacts of a failing scene
  double ms = 0.0;      // all three renders and the checks
  bool passed() const;  // no FAIL, no status
};

// What renders a stress scene: one GL context for all scenes, the shared
// asset library, and how each scene's shaders are found.
struct StressRenderers {
  GlRenderer& gpu;
  AssetLibrary& assets;
  std::filesystem::path glsl_dir;
};

// Never throws for a problem of this scene (it goes into status or a check);
// rethrows Error(no_context).
SceneStress stress_scene(const std::filesystem::path& file, StressRenderers& renderers);

// The check on given renders (exact may be null: "exact renderer
// unavailable", a FAIL). Exposed for tests.
StressCheck finite_check(const StressImages& images, const std::string& exact_error);
StressCheck compare_check(const std::string& name, const ImageF* reference, const std::string& reference_name,
                          const ImageF* result, const Tolerances& tol, const ImageF* envelope);
Tolerances exact_tolerances(const Tolerances& scene, const PredictedError& predicted);

}  // namespace sheen
