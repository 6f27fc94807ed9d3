#pragma once
// What `sheen golden` does (harness/cli/cmd_golden.cpp parses the options).
#include <ostream>
#include <string>
#include <vector>

#include "golden/golden_paths.h"

namespace sheen {

struct GoldenOptions {
  std::vector<std::string> scenes;  // files or folders; none: every scene under roots.scenes
  GoldenRoots roots;
  bool update = false;  // replace goldens that would change
  bool verify = false;  // write nothing; require bit-identical goldens
};

// Renders every scene with the CPU reference and prints one line per scene
// (new / unchanged / changed / updated, or ok / MISMATCH with --verify).
// Returns 1 if a golden would change without --update or failed to verify,
// else 0. Errors (unreadable scene, write failure) throw sheen::Error.
int run_golden(const GoldenOptions& options, std::ostream& out);

}  // namespace sheen
