#pragma once
// `sheen autograder --out DIR`: the autograder bundle Gradescope takes
// (docs/deploy.md, "Gradescope"): DIR/setup.sh and DIR/run_autograder (from
// the source tree's examples/gradescope/) and DIR/sheen/, the source tree sheen
// is built from on Gradescope's image (CMakeLists.txt, harness/, and the data
// the grader reads: glsl/, scenes/, golden/, rubric/). Zipped with the two
// scripts at the top, it is what Gradescope's "Upload autograder" wants.
#include <filesystem>

namespace sheen {

// Writes the bundle into `out`, which must not exist or be empty, from the
// source tree `source`: built beside it under a temporary name and renamed
// into place, so a failure leaves nothing half-written. Error(output) naming
// the path otherwise; Error(input) if `source` lacks a part.
void write_autograder_bundle(const std::filesystem::path& out, const std::filesystem::path& source);

}  // namespace sheen
