#include "grade/grade_junit.h"

#include <fmt/format.h>

#include "grade/grade_task.h"
#include "grade/gradescope.h"
#include "grade/submission_files.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

std::vector<fs::path> saved_pictures(const fs::path& images_dir, const std::string& scene) {
  std::vector<fs::path> found;
  for (const char* kind : {"render", "mask"}) {
    const fs::path file = saved_picture(images_dir, scene, kind);
    std::error_code ignored;
    if (fs::is_regular_file(file, ignored)) found.push_back(file);
  }
  return found;
}

// The task as a whole: what a TA reads first (status, score, the reason).
JunitCase task_case(const std::string& classname, const TaskGrade& t) {
  JunitCase k;
  k.classname = classname;
  k.name = fmt::format("task {}: {}", t.task, fragment_file_names()[static_cast<std::size_t>(t.task)]);
  k.output = fmt::format("score {:.2f} / 10\n", t.score);
  if (t.status != TaskStatus::pass) {
    const std::string message = t.reason.empty() ? task_status_name(t.status) : t.reason;
    k.failure = JunitFailure{task_status_name(t.status), fmt::format("{:.2f} / 10: {}", t.score, message),
                             gradescope_output(t)};
  }
  return k;
}

JunitCase scene_case(const std::string& classname, const SceneGrade& s, const fs::path& images_dir) {
  JunitCase k;
  k.classname = classname;
  k.name = s.scene;
  if (!scene_passes(s)) {
    k.failure = JunitFailure{s.verdict, scene_failure_text(s), scene_failure_text(s) + "\nvariant: " + s.variant};
    k.attachments = saved_pictures(images_dir, s.scene);
  } else if (s.variant != "reference") {
    k.output = "passes as the accepted variant " + s.variant + "\n";
  }
  return k;
}

}  // namespace

JunitSuite grade_junit_suite(const std::string& name, const GradeReport& report, const fs::path& images_dir) {
  JunitSuite suite{name, {}};
  for (const auto& t : report.tasks) {
    const std::string classname = fmt::format("grade.{}.task{}", name, t.task);
    suite.cases.push_back(task_case(classname, t));
    for (const auto& s : t.scenes) suite.cases.push_back(scene_case(classname, s, images_dir));
  }
  return suite;
}

}  // namespace sheen
