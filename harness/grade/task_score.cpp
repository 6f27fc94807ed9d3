#include "grade/task_score.h"

#include <algorithm>

#include <fmt/format.h>

#include "grade/fault_space.h"
#include "grade/submission_files.h"

namespace sheen {
namespace {

bool rendered(TaskStatus status) {
  return status == TaskStatus::pass || status == TaskStatus::partial || status == TaskStatus::fail;
}

bool has_nan_output(const TaskGrade& grade) {
  return std::any_of(grade.scenes.begin(), grade.scenes.end(), [](const SceneGrade& s) { return s.nonfinite > 0; });
}

// The fragment shader's named fault a scene matched, if the rubric prices
// it (torus.vert's are charged as that file's fault, by severity).
const FaultModel* named_fragment_fault(const SceneGrade& scene, const Rubric& rubric) {
  const FaultModel* f = scene.fault.empty() ? nullptr : fault_model(scene.fault);
  return f && !f->in_torus_vert && rubric.named_faults.contains(scene.fault) ? f : nullptr;
}

// A failing scene without a measure (no golden, an unreadable scene) is
// judged wrong: nothing shows that it is right. A named fault's class is
// that of its rubric deduction.
Severity scene_severity(const SceneGrade& scene, const Rubric& rubric) {
  if (named_fragment_fault(scene, rubric)) return named_fault_severity(rubric.named_faults.at(scene.fault));
  return scene.deviation ? classify_deviation(*scene.deviation, rubric) : Severity::wrong;
}

// What a failing scene costs the task: its named fault's deduction, or its
// severity's (wrong counted as major: some other scene is not wrong).
double scene_points(const SceneGrade& scene, const Rubric& rubric) {
  if (named_fragment_fault(scene, rubric)) return rubric.named_faults.at(scene.fault);
  return rubric.deductions.of(std::min(scene_severity(scene, rubric), Severity::major));
}

// The failing scene that decides the task's deduction: the costliest, then
// the worst class, then the larger torus error.
const SceneGrade* worst_scene(const TaskGrade& grade, const Rubric& rubric) {
  const SceneGrade* worst = nullptr;
  auto key = [&](const SceneGrade& s) {
    return std::tuple(scene_points(s, rubric), static_cast<int>(scene_severity(s, rubric)),
                      s.deviation ? torus_error(*s.deviation) : 1.0);
  };
  for (const auto& s : grade.scenes)
    if (!scene_passes(s) && (worst == nullptr || key(s) > key(*worst))) worst = &s;
  return worst;
}

bool wrong_everywhere(const TaskGrade& grade, const Rubric& rubric) {
  return std::all_of(grade.scenes.begin(), grade.scenes.end(), [&](const SceneGrade& s) {
    return !scene_passes(s) && scene_severity(s, rubric) == Severity::wrong;
  });
}

std::string measured_text(const SceneGrade& scene) {
  if (!scene.deviation) return fmt::format("{}: {}", scene.scene, scene.reason.empty() ? "not judged" : scene.reason);
  return fmt::format("{} in {}", deviation_text(*scene.deviation), scene.scene);
}

// The fault's name first (what the student did), then how it looks.
std::string worst_scene_text(const SceneGrade& scene) {
  const FaultModel* f = scene.fault.empty() ? nullptr : fault_model(scene.fault);
  return f ? fmt::format("{}: {}", f->name, measured_text(scene)) : measured_text(scene);
}

Deduction zero(const std::string& why) { return {kTaskPoints, severity_name(Severity::wrong), "", why}; }

// The fault is the fragment shader's, or both files', or unknown: its class
// is how the worst scene looks. Wrong where some scene passes is major:
// something of the task is right.
Deduction picture_deduction(const TaskGrade& grade, const Rubric& rubric, const SceneGrade& worst) {
  if (wrong_everywhere(grade, rubric))
    return zero(fmt::format("wrong in every scene (worst: {})", worst_scene_text(worst)));
  const Severity severity = std::min(scene_severity(worst, rubric), Severity::major);
  const double points = scene_points(worst, rubric);
  return {points, severity_name(severity), "",
          fmt::format("{} fault, {} off: {}", severity_name(severity), points, worst_scene_text(worst))};
}

// torus.vert alone (blame A passes): its rubric deduction, never the task.
// Not task 0: rolling up the torus is torus.vert's own task, scored by its
// picture like any other.
Deduction torus_vert_deduction(const Rubric& rubric, const SceneGrade& worst) {
  const Severity severity = std::min(scene_severity(worst, rubric), Severity::major);
  const double points = rubric.torus_vert.of(severity);
  return {points, severity_name(severity), kVertexFileName,
          // The fault itself is named once, for the submission (grade_report.h).
          fmt::format("{} here, {} off, of the submission's {} fault: {}", severity_name(severity), points,
                      kVertexFileName, worst_scene_text(worst))};
}

}  // namespace

std::string score_rule_text(const Rubric& rubric) {
  return fmt::format(
      "each task 10 points: 10 if every scene passes (reference or an accepted variant); 0 if it did not "
      "render, had NaN output or is wrong in every scene; else 10 minus one deduction for the task's fault, "
      "of its costliest failing scene: the rubric's deduction for the named fault its picture matches, else by "
      "its severity: minor {} off, major {} off (a fault in torus.vert alone: {} / {} "
      "off, tasks 1-9); severity of a scene by its torus error (the fraction of the torus failing x their "
      "mean error) and structure (how well it follows the expected shading): wrong from torus error {} or "
      "structure under {}, else minor up to torus error {}, else major (rubric {})",
      rubric.deductions.minor, rubric.deductions.major, rubric.torus_vert.minor, rubric.torus_vert.major,
      rubric.wrong_min_torus_error, rubric.wrong_max_structure, rubric.minor_max_torus_error,
      rubric.file.filename().string());
}

std::string deviation_text(const SceneDeviation& d) {
  std::string text = fmt::format("{:.0f}% of the torus off, by {:.2f} on average, up to {:.2f}",
                                 100.0 * d.failing_fraction(), d.mean_error, d.max_error);
  if (d.structure) text += fmt::format(", structure {:.2f}", *d.structure);
  return text;
}

void score_task(TaskGrade& grade, const Rubric& rubric) {
  grade.deduction.reset();
  if (grade.status == TaskStatus::pass) {
    grade.score = kTaskPoints;
    return;
  }
  if (!rendered(grade.status)) grade.deduction = zero(std::string("no output: ") + task_status_name(grade.status));
  else if (has_nan_output(grade)) grade.deduction = zero(grade.reason);
  else if (const SceneGrade* worst = worst_scene(grade, rubric); worst == nullptr)
    grade.deduction = zero(grade.reason);
  else if (grade.task != 0 && grade.blame && grade.blame->file == kVertexFileName)
    grade.deduction = torus_vert_deduction(rubric, *worst);
  else
    grade.deduction = picture_deduction(grade, rubric, *worst);
  grade.score = std::max(0.0, kTaskPoints - grade.deduction->points);
}

}  // namespace sheen
