#pragma once
// The course's rubric, as data (rubric/cs354.json; docs/grading.md,
// "Rubric"): what each outcome of a task costs, out of 10 points a task.
// A course changes the numbers without touching code.
#include <filesystem>
#include <map>
#include <string>

#include "grade/scene_deviation.h"

namespace sheen {

inline constexpr double kTaskPoints = 10.0;

// How bad a failing scene looks (docs/grading.md, "Severity").
enum class Severity { minor, major, wrong };
const char* severity_name(Severity severity);  // "minor", "major", "wrong"

// Deductions by severity, in points off the task's 10.
struct SeverityDeductions {
  double minor = 0.0;  // 1..4: right shading model, a small or local deviation
  double major = 0.0;  // 5..9: a term missing or wrong, much of the torus off
  double of(Severity severity) const;  // wrong: all 10
};

// Its numbers come from a file (load_rubric); a default-constructed one
// deducts nothing short of all 10 points.
struct Rubric {
  std::filesystem::path file;  // where it was read from, for messages
  SeverityDeductions deductions;
  // Severity cut points (docs/grading.md, "Severity"): wrong if the torus
  // error (SceneDeviation: failing fraction x mean error of the failing
  // pixels) is at least wrong_min_torus_error or the structure is below
  // wrong_max_structure; else minor up to minor_max_torus_error; else major.
  double minor_max_torus_error = 0.0;
  double wrong_min_torus_error = 0.0;
  double wrong_max_structure = 0.0;
  // A fault blame finds in torus.vert alone: what it costs each affected
  // task 1-9, never all 10 (docs/grading.md, "One fault, charged once").
  SeverityDeductions torus_vert;
  // Named faults of a fragment shader (grade/fault_space.h), by rubric key:
  // the points a task loses when its worst failing scene is that fault.
  // 1-4 is a minor fault, 5-9 a major one. torus.vert's named faults cost
  // torus_vert by severity (they show in many tasks).
  std::map<std::string, double> named_faults;
};

// The class of a named fault's deduction: minor up to 4 points, else major.
Severity named_fault_severity(double points);

// rubric/cs354.json of the data folder (util/data_dir.h).
std::filesystem::path default_rubric_file();

// Reads and validates a rubric (JSON, // and /* */ comments allowed).
// Error(input), one line naming the file and the key, for an unreadable
// file, invalid JSON, a missing or unknown key, a non-number, a deduction
// outside its range or cut points out of order.
Rubric load_rubric(const std::filesystem::path& file);

// fraction x mean error: the mean error over the torus, pixels within
// tolerance counted as 0.
double torus_error(const SceneDeviation& deviation);
Severity classify_deviation(const SceneDeviation& deviation, const Rubric& rubric);

}  // namespace sheen
