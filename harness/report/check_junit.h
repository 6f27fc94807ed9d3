#pragma once
// `sheen check --junit FILE`: one JUnit testcase per scene (report/junit.h).
#include <filesystem>
#include <vector>

#include "golden/check_report.h"
#include "report/junit.h"

namespace sheen {

// classname "check.<folder>" (the scene's folder under the scenes root,
// "check.tasks"), name the scene; a FAIL is a <failure> with the metrics (or
// why it could not be compared), so is a WARN when it fails the run
// (warn_fails: check without --allow-warn), else it passes with its metrics in
// <system-out>; the artefacts `sheen check` wrote under out_dir for it
// (gpu, golden, mask, diff) are attachments.
JunitSuite check_junit_suite(const std::vector<SceneCheck>& checks, const std::filesystem::path& out_dir,
                             bool warn_fails);

}  // namespace sheen
