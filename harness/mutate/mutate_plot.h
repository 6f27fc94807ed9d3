#pragma once
// The plot of `sheen mutate`: each compiling, non-equivalent mutant's
// largest effect (in 1/255, log scale) against the fraction of its target's
// scenes that FAIL, one colour per operator, with the visibility bound
// (8/255) as a dashed line. The points are inline data blocks, so the
// script needs no CSV parser for the mutants' quoted descriptions.
#include <filesystem>
#include <string>
#include <vector>

#include "mutate/mutant_run.h"

namespace sheen {

std::string mutate_plot_script(const std::vector<MutantOutcome>& mutants, const std::string& png,
                               const std::string& terminal);

// Writes mutate.gp in out_dir and, where gnuplot is found, mutate.png; the
// returned line says which (a missing gnuplot is not an error).
std::string write_mutate_plot(const std::vector<MutantOutcome>& mutants, const std::filesystem::path& out_dir,
                              const std::string& gnuplot = "gnuplot");

}  // namespace sheen
