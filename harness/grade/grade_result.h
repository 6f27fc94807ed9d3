#pragma once
// What `sheen grade` finds for one task and one scene (docs/grading.md). The
// child process (`sheen grade-task`) prints a TaskGrade as JSON; the parent
// reads it back, or makes one itself for a timeout, crash or missing file.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grade/scene_deviation.h"
#include "util/json_text.h"

namespace sheen {

enum class TaskStatus { pass, partial, fail, compile_error, link_error, missing_file, timeout, crash };

// "pass", "partial", "fail", "compile-error", "link-error", "missing-file",
// "timeout", "crash".
const char* task_status_name(TaskStatus status);
// Error(input) for an unknown name.
TaskStatus task_status_from_name(const std::string& name);

struct SceneGrade {
  std::string scene;            // scene name, e.g. "02_diffuse_light_behind"
  std::string verdict = "FAIL";  // PASS, WARN or FAIL
  double max_error = 0.0;
  long long failing = 0;        // pixels failing after tier 2
  long long nonfinite = 0;      // NaN/Inf pixels of the float render
  std::string reason;           // why it failed without a comparison; "" otherwise
  // The accepted variant it matched (docs/grading.md, "Accepted variants"):
  // "reference" when the committed golden passed, a variant's name, or
  // "none" when nothing passed.
  std::string variant = "none";
  // A FAIL that a named fault's golden explains (grade/fault_space.h): its
  // rubric key, e.g. "no_specular_guard"; "" otherwise.
  std::string fault;
  // A FAIL that no accepted variant explains: how its picture deviates from
  // the committed golden (docs/grading.md, "Severity"); unset otherwise.
  std::optional<SceneDeviation> deviation;
};

// One of blame's two extra gradings (docs/grading.md, "Blame").
struct BlameRun {
  std::string status = "fail";  // task_status_name of that grading
  std::size_t passing = 0;      // scenes PASS or WARN
  std::size_t scenes = 0;
};

// Which file a partial or failing task's trouble is in: "torus.vert", the
// fragment shader's name, "both files together" or "both".
struct TaskBlame {
  std::string file;
  BlameRun with_reference_vert;  // A: the student's fragment shader, the reference torus.vert
  BlameRun with_reference_frag;  // B: the reference fragment shader, the student's torus.vert
};

// What a task that did not pass lost, and why (docs/grading.md, "Score
// rule"): set by the parent from the rubric.
struct Deduction {
  double points = 0.0;     // off the task's 10
  std::string severity;    // "minor", "major", "wrong"
  std::string fault;       // "torus.vert" for blame's vertex-shader fault, else ""
  std::string reason;      // one line, in a TA's words
};

struct TaskGrade {
  int task = 0;
  TaskStatus status = TaskStatus::fail;
  double score = 0.0;              // 0..10
  std::vector<SceneGrade> scenes;
  std::string leniency = "none";   // which rewrite compiled (docs/grading.md, "Leniency")
  // "reference" when every passing scene passed its committed golden, else the
  // variants the passing scenes matched (distinct, " + "); "none" if no scene passed.
  std::string variant = "none";
  std::string reason;              // one line: why the status is what it is ("" for pass)
  std::string log;                 // the driver's original compile/link log, if any
  std::string file;                // the file the reason is about, if one
  std::optional<int> line;         // the first line the log names, if any
  nlohmann::json driver;           // GL_VENDOR etc. of the child, null if unknown
  std::optional<TaskBlame> blame;  // set by the parent for partial and fail only
  std::optional<Deduction> deduction;  // set by the parent for a task that did not pass
};

bool scene_passes(const SceneGrade& scene);  // PASS or WARN
std::size_t scenes_passing(const TaskGrade& grade);

// Sets status and variant from the scenes: pass if all pass, fail if none,
// partial otherwise. Only for tasks whose shaders ran. The score is the
// parent's (grade/task_score.h: it needs blame and the rubric).
void status_from_scenes(TaskGrade& grade);

// A task that never rendered (missing file, compile error, timeout, crash).
TaskGrade failed_task(int task, TaskStatus status, std::string reason);

nlohmann::json task_json(const TaskGrade& grade);
// Error(input) naming the key if the document is not a task result.
TaskGrade task_from_json(const nlohmann::json& doc);

}  // namespace sheen
