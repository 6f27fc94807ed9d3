#pragma once
// `sheen grade --junit FILE`: per submission one JUnit testsuite, one
// testcase per task (its score; a <failure> unless it passes) and one per
// task and scene (report/junit.h). Made from the same GradeReport as
// grade.json and Gradescope's results.json: no second grading.
#include <filesystem>
#include <string>

#include "grade/grade_report.h"
#include "report/junit.h"

namespace sheen {

// Suite `name` (the submission's folder name); classname
// "grade.<name>.task<N>"; a failing scene's failure is its metrics and
// deviation, its attachments the pictures saved in images_dir
// (SCENE.render.png, SCENE.mask.png) where they exist.
JunitSuite grade_junit_suite(const std::string& name, const GradeReport& report, const std::filesystem::path& images_dir);

}  // namespace sheen
