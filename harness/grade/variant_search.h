#pragma once
// Which accepted variant a student's picture of one scene matches
// (docs/grading.md, "Accepted variants"). Only asked for a scene that failed
// its committed golden: the reference submission pays nothing.
#include <optional>
#include <string>

#include "compare/compare.h"
#include "cpu/twins/twin.h"
#include "grade/variant_cache.h"

namespace sheen {

struct VariantMatch {
  cpu::TwinVariant variant;
  std::string name;      // cpu::variant_name for the task
  CompareResult result;  // the full comparator against the variant's golden and envelope
  const ImageF* golden = nullptr;    // both owned by the VariantCache
  const ImageF* envelope = nullptr;  // null: it passed without one
};

// One per task and process: the variant matched on one scene is the first
// guess for the task's next scenes.
class VariantSearch {
 public:
  VariantSearch(int task, VariantCache& cache);

  // The first guess if it passes; else coordinate descent over the task's
  // axes (cpu::kVariantAxes order: for each axis every value with the other
  // axes at their best so far, keeping the lowest RMSE against `render`
  // (a new value must lower it by 2%);
  // it stops after an axis whose new best already PASSes without envelope,
  // and sweeps again, up to 3 times, while a sweep changes the best; then
  // each moved axis goes back to the reference if that is no worse),
  // then the best candidate judged by compare_images with its envelope
  // (computed only if the candidate does not PASS without it).
  // nullopt: no variant passes (or the task has no axes). After one descent
  // finds nothing, later scenes judge only its best candidate: a bug costs
  // one descent, not one per scene.
  std::optional<VariantMatch> match(const VariantScene& scene, const ImageF& render);

  // A scene no accepted variant explains: the first named fault of the
  // task (grade/fault_space.h) whose golden, on the reference or on the
  // variant matched so far, passes; its rubric key (cpu::twin_fault_key),
  // or nullopt. Of the faults, only the closest (lowest RMSE without the
  // envelope) is judged with its envelope.
  std::optional<std::string> match_fault(const VariantScene& scene, const ImageF& render);

  int descents() const { return descents_; }

 private:
  std::optional<VariantMatch> judge(const VariantScene& scene, const ImageF& render, const cpu::TwinVariant& v);
  // compare_images against v's golden without envelope.
  CompareResult plain(const VariantScene& scene, const ImageF& render, const cpu::TwinVariant& v);
  bool sweep(const VariantScene& scene, const ImageF& render, cpu::TwinVariant& best, CompareResult& best_result);
  void prune(const VariantScene& scene, const ImageF& render, cpu::TwinVariant& best, double& best_rmse);
  cpu::TwinVariant descend(const VariantScene& scene, const ImageF& render, cpu::TwinVariant best);

  int task_;
  VariantCache& cache_;
  std::optional<cpu::TwinVariant> guess_;
  bool failed_descent_ = false;
  int descents_ = 0;
};

}  // namespace sheen
