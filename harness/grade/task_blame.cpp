#include "grade/task_blame.h"

#include "grade/submission_files.h"

namespace sheen {
namespace {

BlameRun blame_run(const TaskGrade& g) { return {task_status_name(g.status), scenes_passing(g), g.scenes.size()}; }

}  // namespace

bool needs_blame(const TaskGrade& grade) {
  return grade.status == TaskStatus::partial || grade.status == TaskStatus::fail;
}

std::string blame_file(bool a_passes, bool b_passes, const std::string& frag_name) {
  if (a_passes && b_passes) return "both files together";
  if (a_passes) return kVertexFileName;
  if (b_passes) return frag_name;
  return "both";
}

TaskBlame task_blame(const TaskGrade& a, const TaskGrade& b, const std::string& frag_name) {
  return {blame_file(a.status == TaskStatus::pass, b.status == TaskStatus::pass, frag_name), blame_run(a),
          blame_run(b)};
}

}  // namespace sheen
