#include "golden/golden_command.h"

#include <fmt/format.h>

#include "assets/asset_library.h"
#include "cpu/cpu_renderer.h"
#include "cpu/tolerance_envelope.h"
#include "golden/golden_change.h"
#include "golden/golden_hash.h"
#include "golden/golden_sidecar.h"
#include "golden/golden_store.h"
#include "golden/golden_verify.h"
#include "scene/scene_file.h"

namespace sheen {
namespace {

struct Fresh {
  Scene scene;
  GoldenPaths paths;
  ImageF image;     // stored form
  ImageF envelope;  // stored form (golden_store.h's stored_envelope)
  nlohmann::json sidecar;
};

Fresh render_fresh(const std::filesystem::path& file, const GoldenRoots& roots, AssetLibrary& assets,
                   WorkerPool& pool) {
  Fresh f;
  f.scene = load_scene(file);
  f.paths = golden_paths(file, f.scene.format, roots);
  CpuRenderOptions options;
  options.pool = &pool;
  const ImageF exact = render_cpu(f.scene, assets, options);
  f.image = stored_form(exact, f.scene.format);
  f.envelope = stored_envelope(render_tolerance_envelope(f.scene, assets, exact, options));
  f.sidecar = make_sidecar(f.paths, f.scene, f.image, assets_hash(f.scene, assets), &f.envelope);
  return f;
}

void print_line(std::ostream& out, const std::string& relative, const std::string& what) {
  out << fmt::format("{:<44} {}\n", relative, what);
}

// Returns false when the scene's golden does not verify.
bool verify_one(const Fresh& f, std::ostream& out) {
  const auto problems = verify_golden(f.paths, f.image, f.sidecar, &f.envelope);
  print_line(out, f.paths.relative, problems.empty() ? "ok" : "MISMATCH");
  for (const auto& p : problems) out << "    " << p << "\n";
  return problems.empty();
}

// Returns false when the golden would change and --update is off.
bool store_one(const Fresh& f, bool update, std::ostream& out) {
  const StoredGolden old = read_golden(f.paths);
  const std::string text = sidecar_text(f.sidecar);
  if (!old.image) {
    write_golden(f.paths, f.image, text, &f.envelope);
    print_line(out, f.paths.relative, "new -> " + f.paths.image.string());
    return true;
  }
  const bool same_envelope = old.envelope && same_pixels(*old.envelope, f.envelope);
  if (same_pixels(*old.image, f.image) && old.sidecar_text == text && same_envelope) {
    print_line(out, f.paths.relative, "unchanged");
    return true;
  }
  const nlohmann::json old_sidecar =
      old.sidecar_text ? nlohmann::json::parse(*old.sidecar_text, nullptr, false) : nlohmann::json();
  const std::string summary = change_summary(*old.image, f.image, f.scene.tolerances, old_sidecar, f.sidecar) +
                              "; " + envelope_summary(old.envelope ? &*old.envelope : nullptr, f.envelope);
  if (update) write_golden(f.paths, f.image, text, &f.envelope);
  print_line(out, f.paths.relative, (update ? "updated: " : "changed (not written): ") + summary);
  return update;
}

}  // namespace

int run_golden(const GoldenOptions& options, std::ostream& out) {
  AssetLibrary assets;
  WorkerPool pool(hardware_threads() - 1);  // four renders a scene
  int failed = 0;
  for (const auto& file : collect_golden_scene_files(options.scenes, options.roots)) {
    const Fresh f = render_fresh(file, options.roots, assets, pool);
    const bool ok = options.verify ? verify_one(f, out) : store_one(f, options.update, out);
    failed += ok ? 0 : 1;
  }
  if (failed == 0) return 0;
  if (options.verify)
    out << fmt::format("{} golden(s) do not match a fresh render; regenerate with `sheen golden --update`\n", failed);
  else
    out << fmt::format("{} golden(s) would change; rerun with --update to replace them\n", failed);
  return 1;
}

}  // namespace sheen
