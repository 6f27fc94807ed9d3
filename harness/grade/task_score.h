#pragma once
// A task's score under the rubric (docs/grading.md, "Score rule"): 10 if
// every scene passes, 0 if it never rendered, had NaN output or is wrong in
// every scene, otherwise 10 minus one deduction for the task's fault: its
// costliest failing scene's, a named fault's rubric deduction (grade/
// fault_space.h) or else its severity's (charged once per task, not once
// per scene). A fault blame puts in torus.vert alone costs the rubric's
// torus.vert deduction, never the whole task.
#include <string>

#include "grade/grade_result.h"
#include "grade/rubric.h"

namespace sheen {

// The one-line rule, for the reports.
std::string score_rule_text(const Rubric& rubric);

// "3% of the torus off, by 0.12 on average, up to 0.31": what a TA sees.
std::string deviation_text(const SceneDeviation& deviation);

// Sets grade.score and grade.deduction from its status, scenes and blame.
void score_task(TaskGrade& grade, const Rubric& rubric);

}  // namespace sheen
