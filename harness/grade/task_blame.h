#pragma once
// Blame (docs/grading.md, "Blame"): which of a failing task's two files is
// at fault, from two more gradings, A (the student's fragment shader with
// the reference torus.vert) and B (the reference fragment shader with the
// student's torus.vert).
#include <string>

#include "grade/grade_result.h"

namespace sheen {

// Partial and failing tasks are blamed; compile errors, timeouts, ... not.
bool needs_blame(const TaskGrade& grade);

// The blame rule: A passes and B not: torus.vert; B and not A: the fragment
// shader; both: "both files together"; neither: "both".
std::string blame_file(bool a_passes, bool b_passes, const std::string& frag_name);

// The task's blame from its two gradings.
TaskBlame task_blame(const TaskGrade& a, const TaskGrade& b, const std::string& frag_name);

}  // namespace sheen
