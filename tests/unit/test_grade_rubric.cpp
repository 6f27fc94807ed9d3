// Partial credit under the rubric (docs/grading.md, "Score rule",
// "Severity", "One fault, charged once"): submissions written as a student
// would, each graded once by the built binary, each task's score checked
// against the band its fault's class gets from rubric/cs354.json (not
// against what the grader happened to output), and fixing a fault never
// lowering a task's score.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "grade/fault_space.h"
#include "grade/rubric.h"
#include "grade_test_util.h"

namespace sheen {
namespace {
using namespace grade_test;

// One grading per submission for the whole run, shared with the other
// suites' tests (grade_test_util.h); --timeout is CPU time, so the machine's
// load cannot make one.
const Graded& grading(const std::string& name) { return graded(name); }

const Rubric& rubric() {
  static const Rubric r = load_rubric(default_rubric_file());
  return r;
}

// The scores a task may get for its outcome, from the rubric.
struct Band {
  double low;
  double high;
  const char* what;
};
Band accepted() { return {10.0, 10.0, "accepted"}; }
Band minor() { return {10.0 - rubric().deductions.minor, 10.0 - rubric().deductions.minor, "minor"}; }
// A fault in torus.vert alone: its minor or major deduction, never 0.
Band vert_fault() { return {10.0 - rubric().torus_vert.major, 10.0 - rubric().torus_vert.minor, "torus.vert"}; }

// A fragment shader's named fault: exactly its rubric deduction.
Band named(const std::string& key) {
  const double points = rubric().named_faults.at(key);
  return {10.0 - points, 10.0 - points, "named fault"};
}

using Bands = std::array<Band, kTaskCount>;

void expect_bands(const Graded& g, const Bands& bands) {
  ASSERT_TRUE(g.doc.is_object()) << g.output;
  double low = 0.0, high = 0.0;
  for (int t = 0; t < kTaskCount; ++t) {
    const Band& b = bands[static_cast<std::size_t>(t)];
    const double score = task_of(g, t)["score"].get<double>();
    EXPECT_GE(score, b.low) << "task " << t << " (" << b.what << ")\n" << task_of(g, t).dump(1);
    EXPECT_LE(score, b.high) << "task " << t << " (" << b.what << ")\n" << task_of(g, t).dump(1);
    low += b.low;
    high += b.high;
  }
  EXPECT_GE(g.doc["score"].get<double>(), low);
  EXPECT_LE(g.doc["score"].get<double>(), high);
}

// Tasks `tasks` lost a deduction of this severity, for a fault of `file`.
void expect_deduction(const Graded& g, std::initializer_list<int> tasks, const std::string& severity,
                      const std::string& fault) {
  for (int t : tasks) {
    const nlohmann::json& d = task_of(g, t)["deduction"];
    ASSERT_TRUE(d.is_object()) << "task " << t << "\n" << task_of(g, t).dump(1);
    EXPECT_EQ(d["severity"], severity) << "task " << t << ": " << d;
    EXPECT_EQ(d["fault"], fault) << "task " << t << ": " << d;
    EXPECT_NE(d["reason"].get<std::string>().find("% of the torus off"), std::string::npos) << d;
  }
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The surface point taken as M * position in torus.vert: the lit side
// shifts in every lit and reflecting task, whose fragment shaders are
// right. Each of 2-9 costs the rubric's torus.vert deduction, not the task,
// and the fault is named once for the submission.
TEST(GradeRubric, ATorusVertFaultIsChargedOnceAndNeverZeroesATask) {
  const Graded& g = grading("surface_point_m_position");
  const Band v = vert_fault();
  expect_bands(g, {accepted(), accepted(), v, v, v, v, v, v, v, v});
  for (int t = 2; t < kTaskCount; ++t) {
    EXPECT_EQ(task_of(g, t).value("/blame/file"_json_pointer, ""), "torus.vert") << t;
    EXPECT_EQ(task_of(g, t)["deduction"]["fault"], "torus.vert") << t;
  }
  ASSERT_EQ(g.doc["faults"].size(), 1u) << g.doc["faults"];
  EXPECT_EQ(g.doc["faults"][0]["file"], "torus.vert");
  EXPECT_EQ(g.doc["faults"][0]["tasks"], nlohmann::json({2, 3, 4, 5, 6, 7, 8, 9}));
  // Named once (the score rule's own wording aside); each task refers to it.
  EXPECT_EQ(count_of(g.output, "major fault in torus.vert") + count_of(g.output, "minor fault in torus.vert"), 1u)
      << g.output;
  EXPECT_EQ(count_of(g.output, "of the submission's torus.vert fault"), 8u) << g.output;
}

// "force the specular coefficient to zero if the diffuse contribution is
// zero" written as `if (dot(N, L) == 0.0)`, which almost never holds: the
// highlight shows past the terminator in the light-behind scenes only. A
// small visible fault: minor in each specular task.
TEST(GradeRubric, SpecularGuardWrittenAsEqualsZeroIsMinor) {
  const Graded& g = grading("specular_guard_equals_zero");
  const Band m = minor(), a = accepted();
  expect_bands(g, {a, a, a, a, m, m, m, a, a, m});
  expect_deduction(g, {4, 5, 6, 9}, "minor", "");
  EXPECT_TRUE(g.doc["faults"].empty());
}

// Nearly right: vectors normalised in torus.vert only (short after
// interpolation on the coarse scenes) and specular without the N.L guard.
// Two minor faults, charged once per task.
TEST(GradeRubric, NearlyRightWithTwoMinorFaultsLosesOneMinorDeductionPerTask) {
  const Graded& g = grading("nearly_right_vertex_normalised_no_guard");
  const Band m = minor(), a = accepted();
  expect_bands(g, {a, a, m, m, m, m, m, a, a, m});
  expect_deduction(g, {2, 3, 4, 5, 6, 9}, "minor", "");
  EXPECT_NE(g.output.find("score rule: "), std::string::npos) << g.output;
  EXPECT_EQ(g.doc["score_rule"].get<std::string>().rfind("each task 10 points", 0), 0u);
}

// Nearly right: the unpacked normal-map normal not renormalised (03, 06,
// 08, 09) and the reflection weighted 0.5 instead of 0.6 in 09.
TEST(GradeRubric, NearlyRightBumpUnnormalisedAndWeakReflectionIsMinor) {
  const Graded& g = grading("nearly_right_bump_unnormalised_weak_reflection");
  const Band m = minor(), a = accepted();
  expect_bands(g, {a, a, a, a, a, a, m, a, a, m});
  expect_deduction(g, {6, 9}, "minor", "");
}

// Monotone: a submission with one of its two faults fixed, or with both
// (the reference), never scores lower on any task. The one-fault fixes are
// the classic bugs per_vertex_normalisation_only (the guard fixed) and
// specular_behind_surface (the normalisation fixed).
TEST(GradeRubric, FixingAFaultNeverLowersATaskScore) {
  const Graded& faulty = grading("nearly_right_vertex_normalised_no_guard");
  ASSERT_TRUE(faulty.doc.is_object()) << faulty.output;
  for (const char* fixed : {"per_vertex_normalisation_only", "specular_behind_surface", "reference"}) {
    const Graded& f = grading(fixed);
    ASSERT_TRUE(f.doc.is_object()) << f.output;
    for (int t = 0; t < kTaskCount; ++t)
      EXPECT_GE(task_of(f, t)["score"].get<double>(), task_of(faulty, t)["score"].get<double>())
          << fixed << ", task " << t;
  }
}


// Named faults (docs/grading.md, "Named faults"): each listed task's
// deduction names what the student did, in the fault model's words, and a
// failing scene of it carries the fault's key; a fragment shader's fault
// costs exactly its rubric deduction.
void expect_named_fault(const Graded& g, const std::vector<int>& tasks, const std::string& key) {
  ASSERT_TRUE(g.doc.is_object()) << g.output;
  const FaultModel* f = fault_model(key);
  ASSERT_NE(f, nullptr) << key;
  for (int t : tasks) {
    const nlohmann::json& task = task_of(g, t);
    ASSERT_TRUE(task["deduction"].is_object()) << "task " << t << "\n" << task.dump(1);
    EXPECT_NE(task["deduction"]["reason"].get<std::string>().find(f->name), std::string::npos)
        << "task " << t << ": " << task["deduction"];
    bool matched = false;
    for (const auto& scene : task["scenes"]) matched = matched || scene.value("fault", "") == key;
    EXPECT_TRUE(matched) << "task " << t << " names no scene " << key << "\n" << task.dump(1);
    if (!f->in_torus_vert) {
      EXPECT_EQ(task["score"].get<double>(), named(key).low) << "task " << t;
      EXPECT_EQ(task["deduction"]["fault"], "") << "task " << t;
    }
  }
}

struct FaultCase {
  const char* submission;
  std::vector<int> tasks;
  const char* fault;
};

// Every single-fault submission, the tasks whose picture shows its fault.
const std::vector<FaultCase>& fault_cases() {
  static const std::vector<FaultCase> cases = {
      {"specular_behind_surface", {4, 5, 6, 9}, "no_specular_guard"},
      {"specular_guard_equals_zero", {4, 5, 6, 9}, "no_specular_guard"},
      {"no_ambient", {2}, "no_ambient"},
      {"unnormalised_light", {2, 3, 5, 6, 9}, "light_unnormalised"},
      {"fault_normal_map_not_unpacked", {3, 6, 8, 9}, "normal_map_not_unpacked"},
      {"fault_decal_added_unlit", {6}, "decal_added_unlit"},
      {"reflection_wrong_sign", {7, 8, 9}, "reflection_mirrored"},
      {"fault_reflection_along_normal", {7, 8, 9}, "reflection_along_normal"},
      {"no_object_to_world", {7, 8, 9}, "no_object_to_world"},
      {"inward_normals", {2, 3, 4, 5, 6, 9}, "inward_normals"},
      {"decal_1x1", {1, 3, 6, 8, 9}, "decal_1x1"},
      {"surface_point_m_position", {2, 3, 4, 5, 6, 7, 8, 9}, "surface_point_m_position"},
      {"fault_hard_coded_radii", {1, 2, 3, 4, 5, 6, 7, 8, 9}, "hard_coded_radii"},
  };
  return cases;
}

TEST(GradeNamedFaults, EachFaultSubmissionIsNamedAndChargedItsRubricDeduction) {
  for (const FaultCase& c : fault_cases()) {
    SCOPED_TRACE(c.submission);
    const Graded& g = grading(c.submission);
    expect_named_fault(g, c.tasks, c.fault);
    // A fragment shader's fault leaves every other task alone (torus.vert's
    // show, by severity, in more tasks than they are named in: 8 of
    // inward_normals is only partly off).
    if (fault_model(c.fault)->in_torus_vert) continue;
    for (int t = 0; t < kTaskCount; ++t) {
      if (std::find(c.tasks.begin(), c.tasks.end(), t) != c.tasks.end()) continue;
      EXPECT_EQ(task_of(g, t)["score"].get<double>(), 10.0) << "task " << t;
    }
  }
}

// A torus.vert fault is named once, for the submission, in its words.
TEST(GradeNamedFaults, TorusVertFaultsAreNamedOnceForTheSubmission) {
  for (const char* key : {"inward_normals", "decal_1x1", "surface_point_m_position", "hard_coded_radii"}) {
    const std::string submission = std::string(key) == "hard_coded_radii" ? "fault_hard_coded_radii" : key;
    const Graded& g = grading(submission);
    ASSERT_EQ(g.doc["faults"].size(), 1u) << submission << ": " << g.doc["faults"];
    EXPECT_EQ(g.doc["faults"][0]["name"], key) << submission;
    EXPECT_NE(g.output.find(fault_model(key)->name), std::string::npos) << g.output;
  }
}

// The radii hard-coded to the course's own 1.5 and 0.5: every task's other
// torus shape fails (task 0 too, scored by its picture: some scenes pass,
// major at most); 1-9 are torus.vert's fault.
TEST(GradeNamedFaults, HardCodedRadiiCostTheTorusVertDeduction) {
  const Graded& g = grading("fault_hard_coded_radii");
  const Band v = vert_fault();
  const Band zero_task{10.0 - rubric().deductions.major, 10.0 - rubric().deductions.minor, "task 0 picture"};
  expect_bands(g, {zero_task, v, v, v, v, v, v, v, v, v});
}

// Nearly right: specular without the N.L guard in 04, 05 and 09, and 09's
// reflection weighted 0.5 instead of 0.6. Two minor faults, one minor
// deduction a task.
TEST(GradeNamedFaults, NearlyRightNoGuardAndWeakReflectionIsMinor) {
  const Graded& g = grading("nearly_right_no_guard_weak_reflection");
  const Band m = minor(), a = accepted();
  expect_bands(g, {a, a, a, a, m, m, a, a, a, m});
  expect_named_fault(g, {4, 5}, "no_specular_guard");
}

// Monotone: every fault submission with its fault fixed (the reference)
// scores at least as much on every task; and the nearly-right submission
// with only its guard fixed (a folder made here) at least as much as with
// both faults.
TEST(GradeNamedFaults, FixingAFaultNeverLowersATaskScore) {
  const Graded& fixed = grading("reference");
  ASSERT_TRUE(fixed.doc.is_object()) << fixed.output;
  for (const FaultCase& c : fault_cases()) {
    const Graded& g = grading(c.submission);
    ASSERT_TRUE(g.doc.is_object()) << c.submission << "\n" << g.output;
    for (int t = 0; t < kTaskCount; ++t)
      EXPECT_GE(task_of(fixed, t)["score"].get<double>(), task_of(g, t)["score"].get<double>())
          << c.submission << ", task " << t;
  }
  const fs::path dir = tmp_dir("GradeNamedFaults/guard_fixed");
  fs::copy(submissions() / "nearly_right_no_guard_weak_reflection", dir,
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  for (const char* file : {"04_specular.frag", "05_diffspec.frag"})
    fs::copy_file(submissions() / "reference" / file, dir / file, fs::copy_options::overwrite_existing);
  std::string combo = golden_test::read_file(dir / "09_combo.frag");
  const std::string unguarded = "return pow(max(NdotH, 0.0), shininess);";
  ASSERT_NE(combo.find(unguarded), std::string::npos);
  combo.replace(combo.find(unguarded), unguarded.size(), "return (NdotL > 0.0 && NdotH > 0.0) ? pow(NdotH, shininess) : 0.0;");
  std::ofstream(dir / "09_combo.frag") << combo;
  const Graded& both = grading("nearly_right_no_guard_weak_reflection");
  const Graded& one = graded("guard_fixed", "", dir);
  ASSERT_TRUE(one.doc.is_object()) << one.output;
  for (int t = 0; t < kTaskCount; ++t)
    EXPECT_GE(task_of(one, t)["score"].get<double>(), task_of(both, t)["score"].get<double>()) << "task " << t;
}

}  // namespace
}  // namespace sheen
