#include "stress/stress_scene.h"

#include <chrono>

#include <fmt/format.h>

#include "cpu/cpu_renderer.h"
#include "cpu/tolerance_envelope.h"
#include "exact/exact_renderer.h"
#include "scene/scene_file.h"
#include "stress/nonfinite.h"

namespace sheen {
namespace {

// One sample at each pixel centre, as the raster reference takes (14.6.1):
// supersampling would add an antialiasing difference that is no part of
// the predicted tessellation error.
constexpr int kExactSamplesPerAxis = 1;

std::string render_exact_into(const Scene& scene, AssetLibrary& assets, StressImages& images) {
  try {
    ExactRenderOptions options;
    options.samples_per_axis = kExactSamplesPerAxis;
    images.exact = render_exact(scene, assets, options);
    return "";
  } catch (const Error& e) {
    if (e.code() == ExitCode::no_context) throw;
    return fmt::format("exact renderer unavailable: {}", e.what());
  }
}

void render_all(const Scene& scene, StressRenderers& r, SceneStress& s, std::string& exact_error) {
  s.images.gpu = r.gpu.render(scene, load_shader_pair(scene, r.glsl_dir)).image;
  s.images.raster = render_cpu(scene, r.assets);
  s.images.envelope = render_tolerance_envelope(scene, r.assets, *s.images.raster, CpuRenderOptions{});
  exact_error = render_exact_into(scene, r.assets, s.images);
}

const ImageF* ptr(const std::optional<ImageF>& image) { return image ? &*image : nullptr; }

void run_checks(const Scene& scene, SceneStress& s, const std::string& exact_error) {
  const ImageF* envelope = ptr(s.images.envelope);
  s.checks.push_back(finite_check(s.images, exact_error));
  s.checks.push_back(compare_check("gpu~raster", ptr(s.images.raster), "raster", ptr(s.images.gpu),
                                   scene.tolerances, envelope));
  if (!s.images.exact) {
    StressCheck unavailable{"raster~exact", Verdict::fail, 0.0, exact_error, std::nullopt, {}};
    s.checks.push_back(unavailable);
    return;
  }
  s.checks.push_back(compare_check("raster~exact", ptr(s.images.exact), "exact", ptr(s.images.raster),
                                   exact_tolerances(scene.tolerances, s.predicted), envelope));
}

}  // namespace

bool SceneStress::passed() const {
  if (!status.empty() || checks.empty()) return false;
  for (const auto& c : checks)
    if (c.verdict == Verdict::fail) return false;
  return true;
}

StressCheck finite_check(const StressImages& images, const std::string& exact_error) {
  StressCheck check{"finite", Verdict::pass, 0.0, "", std::nullopt, {}};
  const std::pair<const char*, const ImageF*> renders[] = {
      {"gpu", ptr(images.gpu)}, {"raster", ptr(images.raster)}, {"exact", ptr(images.exact)}};
  for (const auto& [name, image] : renders) {
    if (image == nullptr) continue;
    if (const auto bad = find_nonfinite(*image, 4)) {
      check.verdict = Verdict::fail;
      check.detail = describe_nonfinite(name, *bad);
      return check;
    }
  }
  if (!images.exact) check.detail = "gpu and raster only: " + exact_error;
  return check;
}

StressCheck compare_check(const std::string& name, const ImageF* reference, const std::string& reference_name,
                          const ImageF* result, const Tolerances& tol, const ImageF* envelope) {
  StressCheck check{name, Verdict::fail, 0.0, "", std::nullopt, tol};
  if (reference == nullptr || result == nullptr) {
    check.detail = "not compared: a render is missing";
    return check;
  }
  if (const auto bad = find_nonfinite(*reference, 3)) {
    check.detail = "not compared: " + describe_nonfinite(reference_name, *bad);
    return check;
  }
  check.metrics = compare_images(*reference, *result, tol, 3, 0, envelope);
  check.verdict = check.metrics->verdict;
  check.max = check.metrics->max_error;
  check.detail = check.metrics->summary();
  return check;
}

// docs/stress.md, "Predicted error": the predicted colour bound widens both
// thresholds; the predicted position shift widens the tier-2 search.
Tolerances exact_tolerances(const Tolerances& scene, const PredictedError& predicted) {
  Tolerances t = scene;
  t.threshold += predicted.colour;
  t.warn_threshold += predicted.colour;
  t.bias_threshold += predicted.colour;  // a bound on every pixel bounds their mean too
  t.position_deviation_px = std::max(t.position_deviation_px, predicted.deviation_px);
  return t;
}

SceneStress stress_scene(const std::filesystem::path& file, StressRenderers& renderers) {
  const auto start = std::chrono::steady_clock::now();
  SceneStress s;
  s.scene_file = file.string();
  s.name = file.stem().string();
  try {
    const Scene scene = load_scene(file);
    s.name = scene.name;
    s.predicted = predict_raster_error(scene);
    std::string exact_error;
    render_all(scene, renderers, s, exact_error);
    run_checks(scene, s, exact_error);
  } catch (const Error& e) {
    if (e.code() == ExitCode::no_context) throw;
    s.status = e.what();
  }
  s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace sheen
