#include "mutate/mutate_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "grade/csv_cell.h"
#include "util/atomic_file.h"

namespace sheen {

namespace {

const char* yes_no(bool b) { return b ? "yes" : "no"; }

std::string mutant_columns(const MutantOutcome& m) {
  return fmt::format("{},{},{},{},{},{},{}", csv_cell(m.id), csv_cell(m.target), csv_cell(m.task),
                     operator_name(m.mutation.op), m.mutation.line, csv_cell(m.description), yes_no(m.compiles));
}

std::string scene_line(const MutantOutcome& m, const SceneOutcome& s) {
  return fmt::format("{},{},{},{:.1f},{:.6f},{},{},{:.6f},{},{}\n", mutant_columns(m), csv_cell(s.scene),
                     verdict_name(s.verdict), s.effect.max * 255.0, s.effect.mean, s.effect.changed, s.effect.visible,
                     s.max_error, s.pixels_failing, csv_cell(s.status));
}

std::string summary_line(const MutantOutcome& m) {
  double mean = 0.0;
  std::int64_t visible = 0, changed = 0;
  for (const SceneOutcome& s : m.scenes) {
    mean = std::max(mean, s.effect.mean);
    visible = std::max(visible, s.effect.visible);
    changed = std::max(changed, s.effect.changed);
  }
  const int scenes = static_cast<int>(m.scenes.size()), fails = m.scenes_with(Verdict::fail);
  return fmt::format("{},{},{},{},{},{},{},{:.1f},{:.6f},{},{},{:.3f},{}\n", mutant_columns(m),
                     yes_no(m.equivalent()), yes_no(m.visible()), scenes, fails, m.scenes_with(Verdict::warn),
                     yes_no(m.killed()), m.max_effect() * 255.0, mean, visible, changed,
                     scenes > 0 ? static_cast<double>(m.scenes_failing_check()) / scenes : 0.0, csv_cell(m.compile_error));
}

std::string rate_line(const std::string& kind, const KillRate& r) {
  return fmt::format("{},{},{},{},{},{},{},{:.4f},{},{},{:.4f},{:.3f}\n", kind, csv_cell(r.group), r.mutants,
                     r.not_compiling, r.equivalent, r.non_equivalent(), r.killed, r.kill_rate(), r.visible,
                     r.visible_killed, r.visible_kill_rate(), r.median_fail_fraction);
}

constexpr const char* kMutantHeader = "mutant,target,task,operator,line,mutation,compiles";

}  // namespace

void write_mutants_csv(const std::filesystem::path& file, const std::vector<MutantOutcome>& mutants) {
  std::ostringstream s;
  s << kMutantHeader << ",scene,verdict,effect_max_255,effect_mean,pixels_changed,pixels_visible,"
                        "golden_max_error,golden_pixels_failing,status\n";
  for (const MutantOutcome& m : mutants)
    for (const SceneOutcome& scene : m.scenes) s << scene_line(m, scene);
  write_text_file(file, s.str());
}

void write_mutant_summary_csv(const std::filesystem::path& file, const std::vector<MutantOutcome>& mutants) {
  std::ostringstream s;
  s << kMutantHeader << ",equivalent,visible,scenes,scenes_fail,scenes_warn,killed,effect_max_255,"
                        "effect_mean_max,pixels_visible_max,pixels_changed_max,fail_fraction,compile_error\n";
  for (const MutantOutcome& m : mutants) s << summary_line(m);
  write_text_file(file, s.str());
}

void write_kill_rates_csv(const std::filesystem::path& file, const std::vector<MutantOutcome>& mutants) {
  std::ostringstream s;
  s << "by,group,mutants,not_compiling,equivalent,non_equivalent,killed,kill_rate,visible,visible_killed,"
       "visible_kill_rate,median_fail_fraction\n";
  for (const KillRate& r : kill_rates_by_operator(mutants)) s << rate_line("operator", r);
  for (const KillRate& r : kill_rates_by_target(mutants)) s << rate_line("target", r);
  s << rate_line("all", overall_kill_rate(mutants));
  write_text_file(file, s.str());
}

}  // namespace sheen
