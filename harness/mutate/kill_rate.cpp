#include "mutate/kill_rate.h"

#include <algorithm>

#include "bench/median.h"

namespace sheen {

namespace {

double ratio(int part, int whole) { return whole > 0 ? static_cast<double>(part) / whole : 0.0; }

template <class Key>
std::vector<KillRate> grouped(const std::vector<MutantOutcome>& mutants, Key key) {
  std::vector<std::string> names;
  for (const MutantOutcome& m : mutants)
    if (std::find(names.begin(), names.end(), key(m)) == names.end()) names.push_back(key(m));
  std::vector<KillRate> rates;
  for (const std::string& name : names) {
    std::vector<const MutantOutcome*> group;
    for (const MutantOutcome& m : mutants)
      if (key(m) == name) group.push_back(&m);
    rates.push_back(kill_rate(name, group));
  }
  return rates;
}

}  // namespace

double KillRate::kill_rate() const { return ratio(killed, non_equivalent()); }
double KillRate::visible_kill_rate() const { return ratio(visible_killed, visible); }

KillRate kill_rate(const std::string& group, const std::vector<const MutantOutcome*>& mutants) {
  KillRate r;
  r.group = group;
  std::vector<double> fail_fractions;
  for (const MutantOutcome* m : mutants) {
    ++r.mutants;
    if (!m->compiles) {
      ++r.not_compiling;
      continue;
    }
    if (m->equivalent()) {
      ++r.equivalent;
      continue;
    }
    r.killed += m->killed();
    if (!m->visible()) continue;
    ++r.visible;
    r.visible_killed += m->killed();
    fail_fractions.push_back(ratio(m->scenes_failing_check(), static_cast<int>(m->scenes.size())));
  }
  r.median_fail_fraction = median(fail_fractions);
  return r;
}

std::vector<KillRate> kill_rates_by_operator(const std::vector<MutantOutcome>& mutants) {
  std::vector<KillRate> rates =
      grouped(mutants, [](const MutantOutcome& m) { return std::string(operator_name(m.mutation.op)); });
  // In kAllMutationOperators' order, whatever order the targets met them in.
  std::stable_sort(rates.begin(), rates.end(), [](const KillRate& a, const KillRate& b) {
    return parse_operator(a.group) < parse_operator(b.group);
  });
  return rates;
}

std::vector<KillRate> kill_rates_by_target(const std::vector<MutantOutcome>& mutants) {
  return grouped(mutants, [](const MutantOutcome& m) { return m.target; });
}

KillRate overall_kill_rate(const std::vector<MutantOutcome>& mutants) {
  std::vector<const MutantOutcome*> all;
  for (const MutantOutcome& m : mutants) all.push_back(&m);
  return kill_rate("all", all);
}

}  // namespace sheen
