#pragma once
// Kill rates of a mutation run, per operator, per target and overall, and
// issue 17 point 4's goal measured on them (docs/sensitivity.md).
#include <string>
#include <vector>

#include "mutate/mutant_run.h"

namespace sheen {

struct KillRate {
  std::string group;            // an operator's name, a target's name, or "all"
  int mutants = 0;
  int not_compiling = 0;        // left out of every rate
  int equivalent = 0;           // no pixel changed in any scene: left out too
  int killed = 0;               // of the non-equivalent: FAIL in at least one scene
  int visible = 0;              // of the non-equivalent: visible in some scene
  int visible_killed = 0;
  double median_fail_fraction = 0.0;  // of the visible: FAILed scenes / the target's scenes

  int non_equivalent() const { return mutants - not_compiling - equivalent; }
  double kill_rate() const;          // killed / non_equivalent, 0 for none
  double visible_kill_rate() const;  // visible_killed / visible, 0 for none
};

// issue 17, point 4.
inline constexpr double kGoalVisibleKillRate = 0.95;
inline constexpr double kGoalMedianFailFraction = 0.5;

KillRate kill_rate(const std::string& group, const std::vector<const MutantOutcome*>& mutants);
std::vector<KillRate> kill_rates_by_operator(const std::vector<MutantOutcome>& mutants);
std::vector<KillRate> kill_rates_by_target(const std::vector<MutantOutcome>& mutants);
KillRate overall_kill_rate(const std::vector<MutantOutcome>& mutants);

}  // namespace sheen
