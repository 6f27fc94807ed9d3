// The rubric as data and the score rule on made-up task results
// (docs/grading.md, "Rubric", "Severity", "Score rule"): no GL, no children.
#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <optional>
#include <random>

#include "grade/rubric.h"
#include "grade/task_score.h"
#include "test_paths.h"
#include "util/error.h"

namespace sheen {
namespace {
namespace fs = std::filesystem;

const Rubric& course_rubric() {
  static const Rubric rubric = load_rubric(default_rubric_file());
  return rubric;
}

// A deviation whose torus error (fraction x mean) is `e`: the whole torus
// failing by e on average, following the expected shading (structure 0.9).
SceneDeviation deviation_of(double e, std::optional<double> structure = 0.9) {
  return {1000, 1000, e, e, structure};
}

SceneGrade failing_scene(const std::string& name, double torus_error_value) {
  SceneGrade s;
  s.scene = name;
  s.deviation = deviation_of(torus_error_value);
  return s;
}

SceneGrade passing_scene(const std::string& name) {
  SceneGrade s;
  s.scene = name;
  s.verdict = "PASS";
  s.variant = "reference";
  return s;
}

TaskGrade task_with(std::vector<SceneGrade> scenes, TaskStatus status = TaskStatus::partial) {
  TaskGrade g;
  g.task = 4;
  g.status = status;
  g.scenes = std::move(scenes);
  return g;
}

double scored(TaskGrade g) {
  score_task(g, course_rubric());
  return g.score;
}

TEST(Rubric, TheCourseFileLoadsWithinTheIssuesRanges) {
  const Rubric& r = course_rubric();
  EXPECT_GE(r.deductions.minor, 1.0);
  EXPECT_LE(r.deductions.minor, 4.0);
  EXPECT_GE(r.deductions.major, 5.0);
  EXPECT_LE(r.deductions.major, 9.0);
  EXPECT_LT(r.minor_max_torus_error, r.wrong_min_torus_error);
  EXPECT_GT(r.wrong_max_structure, 0.0);
  EXPECT_LE(r.torus_vert.major, 9.0);
  EXPECT_EQ(r.deductions.of(Severity::wrong), 10.0);
}

TEST(Rubric, AnInvalidFileNamesTheFileAndTheKey) {
  const fs::path file = fs::path(SHEEN_TEST_TMP) / "rubric" / "bad.json";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << R"({"deductions": {"minor": 2, "major": 10},
    "severity": {"minor_max_torus_error": 0.1, "wrong_min_torus_error": 0.45, "wrong_max_structure": 0.65},
    "faults": {"torus.vert": {"minor": 2, "major": 5}}})";
  try {
    load_rubric(file);
    FAIL() << "accepted a major deduction of 10";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_EQ(std::string(e.what()), file.string() + ": rubric: deductions.major: 10 is outside 5 to 9");
  }
}

TEST(Rubric, SeverityFollowsTheCutPoints) {
  const Rubric& r = course_rubric();
  EXPECT_EQ(classify_deviation(deviation_of(r.minor_max_torus_error), r), Severity::minor);
  EXPECT_EQ(classify_deviation(deviation_of(r.minor_max_torus_error + 1e-3), r), Severity::major);
  EXPECT_EQ(classify_deviation(deviation_of(r.wrong_min_torus_error), r), Severity::wrong);
  // A small error that does not follow the expected shading is wrong; a
  // uniform golden (no structure) leaves it to the torus error.
  EXPECT_EQ(classify_deviation(deviation_of(0.01, r.wrong_max_structure - 0.01), r), Severity::wrong);
  EXPECT_EQ(classify_deviation(deviation_of(0.01, std::nullopt), r), Severity::minor);
  // 3% of the torus off by 0.5: a local fault, minor.
  EXPECT_EQ(classify_deviation({1000, 30, 0.5, 0.5, 0.9}, r), Severity::minor);
  // No torus pixels at all: the fraction counts as 1.
  EXPECT_EQ(SceneDeviation({0, 5, 0.5, 0.5, std::nullopt}).failing_fraction(), 1.0);
}

TEST(ScoreRule, PassIsTenAndWhatNeverRenderedIsZero) {
  EXPECT_EQ(scored(task_with({passing_scene("a")}, TaskStatus::pass)), 10.0);
  for (TaskStatus s : {TaskStatus::compile_error, TaskStatus::link_error, TaskStatus::missing_file,
                       TaskStatus::timeout, TaskStatus::crash})
    EXPECT_EQ(scored(task_with({SceneGrade{}}, s)), 0.0) << task_status_name(s);
  TaskGrade nan = task_with({passing_scene("a"), SceneGrade{}}, TaskStatus::fail);
  nan.scenes[1].nonfinite = 3;
  EXPECT_EQ(scored(nan), 0.0);
}

TEST(ScoreRule, OneDeductionPerTaskOfTheWorstScene) {
  const Rubric& r = course_rubric();
  const double minor = r.minor_max_torus_error / 2;
  const double major = (r.minor_max_torus_error + r.wrong_min_torus_error) / 2;
  // Three minor scenes: charged once, not three times.
  EXPECT_EQ(scored(task_with({failing_scene("a", minor), failing_scene("b", minor), failing_scene("c", minor),
                              passing_scene("d")})),
            10.0 - r.deductions.minor);
  EXPECT_EQ(scored(task_with({failing_scene("a", minor), failing_scene("b", major), passing_scene("c")})),
            10.0 - r.deductions.major);
  // Wrong where another scene passes: something is right, major.
  EXPECT_EQ(scored(task_with({failing_scene("a", 0.9), passing_scene("b")})), 10.0 - r.deductions.major);
  EXPECT_EQ(scored(task_with({failing_scene("a", 0.9), failing_scene("b", major)}, TaskStatus::fail)),
            10.0 - r.deductions.major);
  // Wrong in every scene: nothing right.
  EXPECT_EQ(scored(task_with({failing_scene("a", 0.9), failing_scene("b", 0.5)}, TaskStatus::fail)), 0.0);
}

TEST(ScoreRule, ATorusVertFaultCostsItsDeductionNeverTheTask) {
  const Rubric& r = course_rubric();
  TaskGrade g = task_with({failing_scene("a", 0.9), failing_scene("b", 0.9)}, TaskStatus::fail);
  g.blame = TaskBlame{"torus.vert", {"pass", 2, 2}, {"fail", 0, 2}};
  score_task(g, r);
  EXPECT_EQ(g.score, 10.0 - r.torus_vert.major);
  ASSERT_TRUE(g.deduction);
  EXPECT_EQ(g.deduction->fault, "torus.vert");
  g.scenes = {failing_scene("a", r.minor_max_torus_error / 2), passing_scene("b")};
  score_task(g, r);
  EXPECT_EQ(g.score, 10.0 - r.torus_vert.minor);
  // Blamed on the fragment shader: the picture's own class.
  g.blame->file = "04_specular.frag";
  g.scenes = {failing_scene("a", 0.9), failing_scene("b", 0.9)};
  score_task(g, r);
  EXPECT_EQ(g.score, 0.0);
}

TEST(ScoreRule, TheReasonSaysWhatATaSees) {
  TaskGrade g = task_with({SceneGrade{}, passing_scene("b")});
  g.scenes[0].scene = "04_specular_light_behind";
  g.scenes[0].deviation = SceneDeviation{2000, 60, 0.12, 0.31, 0.78};
  score_task(g, course_rubric());
  ASSERT_TRUE(g.deduction);
  EXPECT_EQ(g.deduction->severity, "minor");
  EXPECT_NE(g.deduction->reason.find("3% of the torus off, by 0.12 on average, up to 0.31, structure 0.78 in 04_specular_light_behind"),
            std::string::npos)
      << g.deduction->reason;
}

// Property: over many made-up tasks, fixing one failing scene (it passes) or
// shrinking its deviation, or blame moving from "both" to torus.vert alone,
// never lowers the score.
TEST(ScoreRule, FixingNeverLowersTheScore) {
  std::mt19937 random(354);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto random_task = [&] {
    TaskGrade g = task_with({});
    for (int i = 0; i < 4; ++i) {
      if (unit(random) < 0.3) g.scenes.push_back(passing_scene("s"));
      else g.scenes.push_back(failing_scene("s", unit(random) * 0.7));
      if (!scene_passes(g.scenes.back())) g.scenes.back().deviation->structure = 2.0 * unit(random) - 1.0;
    }
    g.status = TaskStatus::partial;
    return g;
  };
  for (int round = 0; round < 2000; ++round) {
    TaskGrade g = random_task();
    const double before = scored(g);
    const std::size_t i = static_cast<std::size_t>(round % 4);
    if (scene_passes(g.scenes[i])) continue;
    TaskGrade fixed = g, better = g, vert = g;
    fixed.scenes[i] = passing_scene("s");
    if (scenes_passing(fixed) == fixed.scenes.size()) fixed.status = TaskStatus::pass;
    better.scenes[i].deviation->mean_error *= unit(random);
    better.scenes[i].deviation->structure = std::min(1.0, *better.scenes[i].deviation->structure + unit(random));
    g.blame = TaskBlame{"both", {}, {}};
    vert.blame = TaskBlame{"torus.vert", {}, {}};
    EXPECT_GE(scored(fixed), before) << round;
    EXPECT_GE(scored(better), before) << round;
    EXPECT_GE(scored(vert), scored(g)) << round;
  }
}

}  // namespace
}  // namespace sheen
