#pragma once
// The self-contained HTML report of one graded submission (docs/grading.md,
// "HTML report"): per task the golden, the student's picture and the error
// mask of every scene the child kept pictures of, the metrics, leniency and
// logs; failing tasks first; pictures as PNG data URIs, no external
// resources. A small inline script records in <body data-images="D/T"
// data-errors="N"> how many pictures decoded and how many script errors
// happened (for the headless-browser test).
#include <filesystem>
#include <string>

#include "golden/golden_paths.h"
#include "grade/grade_report.h"
#include "util/markup_escape.h"  // html_escape, which the report uses throughout

namespace sheen {

struct HtmlSources {
  std::filesystem::path images;  // the children's SCENE.render.png / SCENE.mask.png
  GoldenRoots roots;             // the goldens (expected pictures)
};

std::string grade_html(const GradeReport& report, const HtmlSources& sources);

// One scene's pictures as the report shows them (expected, the student's,
// the error mask; data URIs), "" if the child saved none of that scene.
std::string scene_pictures_html(const HtmlSources& sources, int task, const std::string& scene);

}  // namespace sheen
