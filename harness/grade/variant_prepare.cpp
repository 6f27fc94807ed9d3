#include "grade/variant_prepare.h"

#include <fmt/format.h>

#include "cpu/twins/variant_space.h"
#include "grade/grade_task.h"
#include "grade/submission_files.h"
#include "grade/variant_cache.h"
#include "scene/scene_file.h"

namespace sheen {

PreparedVariants prepare_variant_goldens(const GoldenRoots& roots, const std::filesystem::path& cache_dir,
                                         std::ostream& progress) {
  AssetLibrary assets(grading_asset_options(cache_dir));
  VariantCache cache(cache_dir, assets);
  PreparedVariants prepared;
  for (int task = 0; task < kTaskCount; ++task) {
    const std::vector<cpu::TwinVariant> variants = cpu::task_variants(task);
    if (variants.size() <= 1) continue;  // nothing to search: no variant golden is read
    const std::vector<std::filesystem::path> scenes = grading_scenes(roots, task);
    if (scenes.empty()) continue;
    // The reference too: the search measures how far a picture is from it.
    for (const auto& file : scenes) {
      const VariantScene scene{file, load_scene(file), task};
      for (const cpu::TwinVariant& variant : variants) cache.image(scene, variant);
      prepared.goldens += static_cast<int>(variants.size());
    }
    progress << fmt::format("task {}: {} variants x {} scenes\n", task, variants.size(), scenes.size())
             << std::flush;
  }
  prepared.renders = cache.renders();
  return prepared;
}

}  // namespace sheen
