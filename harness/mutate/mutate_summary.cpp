#include "mutate/mutate_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "bench/machine_info.h"
#include "mutate/kill_rate.h"

namespace sheen {

namespace {

std::string percent(int part, int whole) {
  return whole > 0 ? fmt::format("{} / {} ({:.1f}%)", part, whole, 100.0 * part / whole) : "0 / 0";
}

std::string rate_row(const KillRate& r) {
  return fmt::format("| {} | {} | {} | {} | {} | {} | {:.2f} |\n", r.group, r.mutants, r.not_compiling, r.equivalent,
                     percent(r.killed, r.non_equivalent()), percent(r.visible_killed, r.visible),
                     r.median_fail_fraction);
}

std::string rate_table(const std::string& title, const std::vector<KillRate>& rates, const KillRate& all) {
  std::string s = fmt::format("#### Per {}\n\n| {} | mutants | not compiling | equivalent | killed / non-equivalent "
                              "| killed / visible | median fraction of scenes failing check (visible) |\n|---|---|---|---|---|---|---|\n",
                              title, title);
  for (const KillRate& r : rates) s += rate_row(r);
  return s + rate_row(all) + "\n";
}

std::string goal_table(const KillRate& all) {
  const bool kill_met = all.visible > 0 && all.visible_kill_rate() >= kGoalVisibleKillRate;
  const bool spread_met = all.visible > 0 && all.median_fail_fraction >= kGoalMedianFailFraction;
  return fmt::format(
      "#### Goal (issue 17, point 4)\n\n| measure | measured | goal | met |\n|---|---|---|---|\n"
      "| visible non-equivalent mutants (max >= 8/255 on >= 100 pixels of a scene) that fail check in at least one scene "
      "| {} | >= {:.0f}% | {} |\n"
      "| median fraction of its task's scenes in which a visible mutant fails check | {:.2f} | >= {:.2f} | {} |\n\n",
      percent(all.visible_killed, all.visible), 100.0 * kGoalVisibleKillRate, kill_met ? "yes" : "no",
      all.median_fail_fraction, kGoalMedianFailFraction, spread_met ? "yes" : "no");
}

std::int64_t most_visible_pixels(const MutantOutcome& m) {
  std::int64_t n = 0;
  for (const SceneOutcome& s : m.scenes) n = std::max(n, s.effect.visible);
  return n;
}

std::string survivors_table(const std::vector<MutantOutcome>& mutants) {
  std::vector<const MutantOutcome*> survivors;
  for (const MutantOutcome& m : mutants)
    if (m.compiles && m.visible() && !m.killed()) survivors.push_back(&m);
  std::stable_sort(survivors.begin(), survivors.end(), [](const MutantOutcome* a, const MutantOutcome* b) {
    return most_visible_pixels(*a) > most_visible_pixels(*b);
  });
  std::string s = fmt::format("#### Visible mutants that pass check in every scene ({}; the {} most visible)\n\n", survivors.size(),
                              std::min(survivors.size(), kListedSurvivors));
  if (survivors.empty()) return s + "None.\n\n";
  s += "| mutant | operator | line | mutation | largest change (1/255) | visible pixels | PASS / WARN |\n"
       "|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < std::min(survivors.size(), kListedSurvivors); ++i) {
    const MutantOutcome& m = *survivors[i];
    std::string mutation = m.description;
    std::replace(mutation.begin(), mutation.end(), '|', '/');
    s += fmt::format("| {} | {} | {} | `{}` | {:.0f} | {} | {} / {} |\n", m.id, operator_name(m.mutation.op),
                     m.mutation.line, mutation, m.max_effect() * 255.0, most_visible_pixels(m),
                     m.scenes_with(Verdict::pass), m.scenes_with(Verdict::warn));
  }
  return s + "\n";
}

std::string reference_line(const MutateRun& run) {
  std::string s;
  int passed = 0;
  for (const SceneOutcome& r : run.references) {
    if (r.verdict == Verdict::pass) ++passed;
    else s += fmt::format("; {} {}{}", r.scene, verdict_name(r.verdict), r.status.empty() ? "" : ": " + r.status);
  }
  return fmt::format("The unmodified shaders: {} of {} scenes PASS{}.\n\n", passed, run.references.size(), s);
}

}  // namespace

std::string mutate_summary(const MutateRun& run, const std::string& command) {
  const KillRate all = overall_kill_rate(run.mutants);
  std::ostringstream s;
  s << "### Mutation benchmark\n\n";
  s << fmt::format("`{}`: {} mutants of {} targets in {:.0f} s; {}.\n\n", command, run.mutants.size(), run.targets,
                   run.seconds, machine_line(run.driver));
  s << reference_line(run) << goal_table(all);
  s << rate_table("operator", kill_rates_by_operator(run.mutants), all);
  s << rate_table("target", kill_rates_by_target(run.mutants), all);
  s << survivors_table(run.mutants);
  return s.str();
}

}  // namespace sheen
