#include "grade/variant_search.h"

#include "cpu/twins/variant_space.h"
#include "grade/fault_space.h"

namespace sheen {

VariantSearch::VariantSearch(int task, VariantCache& cache) : task_(task), cache_(cache) {}

std::optional<VariantMatch> VariantSearch::judge(const VariantScene& s, const ImageF& render,
                                                 const cpu::TwinVariant& v) {
  const ImageF& golden = cache_.image(s, v);
  // A PASS without the envelope is the verdict with it too (the envelope
  // only raises thresholds): its three renders are spent only when needed.
  CompareResult r = compare_images(golden, render, s.scene.tolerances, 3);
  if (r.verdict == Verdict::pass) return VariantMatch{v, cpu::variant_name(v, task_), r, &golden, nullptr};
  const ImageF& envelope = cache_.envelope(s, v);
  r = compare_images(golden, render, s.scene.tolerances, 3, 0, &envelope);
  if (r.verdict == Verdict::fail) return std::nullopt;
  return VariantMatch{v, cpu::variant_name(v, task_), r, &golden, &envelope};
}

CompareResult VariantSearch::plain(const VariantScene& s, const ImageF& render, const cpu::TwinVariant& v) {
  return compare_images(cache_.image(s, v), render, s.scene.tolerances, 3);
}

namespace {
constexpr double kMinGain = 0.02;
}  // namespace

// One sweep over the task's axes; true if it stopped early on a PASS.
bool VariantSearch::sweep(const VariantScene& s, const ImageF& render, cpu::TwinVariant& best,
                          CompareResult& best_result) {
  for (const cpu::VariantAxis axis : cpu::variant_axes(task_)) {
    const int kept = cpu::axis_value(best, axis);
    for (int value = 0; value < cpu::axis_value_count(axis); ++value) {
      if (value == kept) continue;
      cpu::TwinVariant candidate = best;
      cpu::set_axis_value(candidate, axis, value);
      // A value must lower the RMSE by kMinGain: choices the pictures
      // barely tell apart (half-angle A or B) stay at the simpler one.
      CompareResult r = plain(s, render, candidate);
      if (r.rmse < best_result.rmse * (1.0 - kMinGain)) {
        best_result = std::move(r);
        best = candidate;
      }
    }
    // Early out: a candidate that already PASSes needs no further axis.
    if (cpu::axis_value(best, axis) != kept && best_result.verdict == Verdict::pass) return true;
  }
  return false;
}

// Sweeps again while a sweep improves and finds no PASS (coupled axes: a
// value that only helps once another axis has moved), at most kMaxSweeps.
cpu::TwinVariant VariantSearch::descend(const VariantScene& s, const ImageF& render, cpu::TwinVariant best) {
  constexpr int kMaxSweeps = 3;
  ++descents_;
  CompareResult best_result = plain(s, render, best);
  for (int k = 0; k < kMaxSweeps; ++k) {
    const cpu::TwinVariant before = best;
    if (sweep(s, render, best, best_result) || best == before) break;
  }
  prune(s, render, best, best_result.rmse);
  return best;
}

// An axis moved early to make up for a later one (the half-angle for the
// specular's modulation) goes back to the reference if that is no worse.
void VariantSearch::prune(const VariantScene& s, const ImageF& render, cpu::TwinVariant& best, double& best_rmse) {
  for (const cpu::VariantAxis axis : cpu::variant_axes(task_)) {
    if (cpu::axis_value(best, axis) == 0) continue;
    cpu::TwinVariant candidate = best;
    cpu::set_axis_value(candidate, axis, 0);
    const double e = plain(s, render, candidate).rmse;
    if (e <= best_rmse) {
      best_rmse = e;
      best = candidate;
    }
  }
}

std::optional<VariantMatch> VariantSearch::match(const VariantScene& s, const ImageF& render) {
  if (cpu::variant_axes(task_).empty()) return std::nullopt;
  const cpu::TwinVariant reference{};
  if (guess_ && !(*guess_ == reference))
    if (auto m = judge(s, render, *guess_)) return m;
  if (failed_descent_) return std::nullopt;
  guess_ = descend(s, render, guess_.value_or(reference));
  std::optional<VariantMatch> m;
  if (!(*guess_ == reference)) m = judge(s, render, *guess_);
  failed_descent_ = !m;
  return m;
}

std::optional<std::string> VariantSearch::match_fault(const VariantScene& s, const ImageF& render) {
  std::vector<cpu::TwinVariant> bases{cpu::TwinVariant{}};
  if (guess_ && !(*guess_ == bases.front())) bases.push_back(*guess_);
  std::optional<cpu::TwinVariant> closest;
  VariantScene closest_scene = s;
  double closest_rmse = 0.0;
  for (const cpu::TwinVariant& base : bases)
    for (const FaultModel* f : task_faults(task_)) {
      cpu::TwinVariant v = base;
      v.fault = f->fault;
      const VariantScene faulted{s.file, faulted_scene(s.scene, f->fault), s.task};
      const CompareResult r = plain(faulted, render, v);
      if (r.verdict == Verdict::pass) return cpu::twin_fault_key(f->fault);
      if (!closest || r.rmse < closest_rmse) {
        closest = v;
        closest_scene = faulted;
        closest_rmse = r.rmse;
      }
    }
  if (closest && judge(closest_scene, render, *closest)) return cpu::twin_fault_key(closest->fault);
  return std::nullopt;
}

}  // namespace sheen
