#pragma once
// summary.md of `sheen mutate`: the tables docs/sensitivity.md pastes in
// (the goal of issue 17 point 4, kill rates per operator and per target,
// the visible mutants that survive), generated so a rerun replaces them.
#include <string>

#include "mutate/mutant_run.h"

namespace sheen {

// How many surviving visible mutants the summary lists (most visible first).
inline constexpr std::size_t kListedSurvivors = 40;

// command: the command line that made the run, quoted in the text.
std::string mutate_summary(const MutateRun& run, const std::string& command);

}  // namespace sheen
