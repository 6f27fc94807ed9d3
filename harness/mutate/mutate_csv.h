#pragma once
// The CSVs of `sheen mutate` (docs/sensitivity.md, "Output"): mutants.csv
// (one row per mutant and scene), mutant_summary.csv (one per mutant) and
// kill_rates.csv (per operator, per target, all).
#include <filesystem>
#include <vector>

#include "mutate/kill_rate.h"
#include "mutate/mutant_run.h"

namespace sheen {

// Columns of mutant_summary.csv (1-based, as gnuplot counts) for the plot.
inline constexpr int kSummaryOperatorColumn = 4;
inline constexpr int kSummaryEquivalentColumn = 8;
inline constexpr int kSummaryMaxEffectColumn = 14;  // in 1/255
inline constexpr int kSummaryFailFractionColumn = 18;

// Each through write_file_atomic.
void write_mutants_csv(const std::filesystem::path& file, const std::vector<MutantOutcome>& mutants);
void write_mutant_summary_csv(const std::filesystem::path& file, const std::vector<MutantOutcome>& mutants);
void write_kill_rates_csv(const std::filesystem::path& file, const std::vector<MutantOutcome>& mutants);

}  // namespace sheen
