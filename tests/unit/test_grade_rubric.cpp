// Partial credit under the rubric (docs/grading.md, "Score rule",
// "Severity", "One fault, charged once"): submissions written as a student
// would, each graded once by the built binary, each task's score checked
// against the band its fault's class gets from rubric/cs354.json (not
// against what the grader happened to output), and fixing a fault never
// lowering a task's score.
#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace sheen
