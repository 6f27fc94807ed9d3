#pragma once
// `sheen grade --prepare`: every accepted variant's golden of every grading
// scene rendered once into a variant cache folder (grade/variant_cache.h),
// so that the submissions graded with that cache only read them
// (docs/grading.md, "Accepted variants").
#include <filesystem>
#include <ostream>

#include "golden/golden_paths.h"

namespace sheen {

struct PreparedVariants {
  int goldens = 0;  // variant goldens (scene x variant) the cache now holds
  int renders = 0;  // CPU renders made (0: all were there already)
};

// Progress, one line per task, on `progress`. Error(output) if the folder
// cannot be written.
PreparedVariants prepare_variant_goldens(const GoldenRoots& roots, const std::filesystem::path& cache_dir,
                                         std::ostream& progress);

}  // namespace sheen
