// `sheen grade`: leniency rewrites, submission file checks, the child process
// runner, and whole submissions under tests/submissions/ graded by the built
// binary (each graded once; the results are shared by the tests).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "golden_test_util.h"
#include "grade_test_util.h"
#include "grade/child_process.h"
#include "grade/grade_result.h"
#include "grade/grade_run.h"
#include "grade/leniency.h"
#include "grade/submission_files.h"
#include "test_paths.h"

namespace sheen {
namespace {
using golden_test::read_file;
using golden_test::write_file;
namespace fs = std::filesystem;

using namespace grade_test;

// ---- leniency ----

TEST(GradeLeniency, VersionIsPrependedOnlyToUnversionedSources) {
  EXPECT_EQ(with_version("void main() {}\n", "120"), "#version 120\nvoid main() {}\n");
  const std::string versioned = "// a comment\n  #version 130\nvoid main() {}\n";
  EXPECT_TRUE(has_version_directive(versioned));
  EXPECT_EQ(with_version(versioned, "120"), versioned);
  EXPECT_FALSE(has_version_directive("// #version 130 in a comment\nvoid main() {}\n"));
}

TEST(GradeLeniency, WrittenVaryingGetsAPrivateCopy) {
  const std::string src =
      "varying vec3 a, b;  // a is written\nvoid main()\n{\n  a = normalize(a);\n  a.x += b.y;\n"
      "  gl_FragColor = vec4(a + b, 1.0);\n}\n";
  const std::string out = copy_written_varyings(src);
  EXPECT_NE(out.find("varying vec3 a, b; vec3 sheen_a;"), std::string::npos) << out;
  EXPECT_NE(out.find("{ sheen_a = a;"), std::string::npos) << out;
  EXPECT_NE(out.find("sheen_a = normalize(sheen_a);"), std::string::npos) << out;
  EXPECT_NE(out.find("sheen_a.x += b.y;"), std::string::npos) << out;
  EXPECT_NE(out.find("vec4(sheen_a + b, 1.0)"), std::string::npos) << out;
  EXPECT_EQ(out.find("sheen_b"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), std::count(src.begin(), src.end(), '\n'));
}

TEST(GradeLeniency, ReadOnlyUseAndComparisonsAreLeftAlone) {
  const std::string src = "varying vec3 a;\nvoid main() { if (a.x == 0.0 || a.y >= 1.0) discard; }\n";
  EXPECT_EQ(copy_written_varyings(src), src);
  const std::string in_comment = "varying vec3 a;\n// a = vec3(0);\nvoid main() { gl_FragColor = vec4(a, 1); }\n";
  EXPECT_EQ(copy_written_varyings(in_comment), in_comment);
}

TEST(GradeLeniency, VariantsComeInTheDocumentedOrder) {
  ShaderPair pair;
  pair.vertex.text = "void main() {}\n";
  pair.fragment.text = "varying vec3 a;\nvoid main() { a = vec3(1.0); }\n";
  std::vector<std::string> names;
  for (const auto& v : shader_variants(pair, false)) names.push_back(v.leniency);
  EXPECT_EQ(names, (std::vector<std::string>{"none", "version 120", "version 150 compatibility", "varying copy",
                                             "varying copy + version 120",
                                             "varying copy + version 150 compatibility"}));
  ASSERT_EQ(shader_variants(pair, true).size(), 1u);
  pair.fragment.text = "void main() {}\n";  // nothing to copy: those variants are duplicates
  EXPECT_EQ(shader_variants(pair, false).size(), 3u);
}

// ---- submission files ----

TEST(GradeFiles, MissingSymlinkOutsideAndTooLargeAreRefused) {
  const fs::path dir = tmp_dir("files");
  const fs::path outside = tmp_dir("files_outside") / "secret.frag";
  write_file(outside, "void main() {}\n");
  write_file(dir / "ok.frag", "void main() {}\n");
  fs::create_symlink(outside, dir / "link.frag");
  fs::create_symlink("ok.frag", dir / "inside.frag");
  write_file(dir / "big.frag", std::string(kMaxShaderBytes + 1, ' '));
  EXPECT_TRUE(check_submission_file(dir, "ok.frag").ok);
  EXPECT_TRUE(check_submission_file(dir, "inside.frag").ok);
  const FileCheck missing = check_submission_file(dir, "none.frag");
  EXPECT_EQ(missing.status, TaskStatus::missing_file);
  EXPECT_EQ(missing.reason, "none.frag: missing");
  const FileCheck link = check_submission_file(dir, "link.frag");
  EXPECT_EQ(link.status, TaskStatus::missing_file);
  EXPECT_NE(link.reason.find("outside the submission"), std::string::npos) << link.reason;
  const FileCheck big = check_submission_file(dir, "big.frag");
  EXPECT_EQ(big.status, TaskStatus::compile_error);
  EXPECT_NE(big.reason.find("file too large"), std::string::npos) << big.reason;
}

TEST(GradeResult, TaskJsonRoundTripsAndSurvivesInvalidUtf8) {
  TaskGrade g = failed_task(3, TaskStatus::compile_error, "x.frag: compile error");
  g.log = "0:4(2): error: \xff\xfe bad bytes";
  g.line = 4;
  const std::string text = json_text(task_json(g));
  const TaskGrade back = task_from_json(nlohmann::json::parse(text));
  EXPECT_EQ(back.task, 3);
  EXPECT_EQ(back.status, TaskStatus::compile_error);
  EXPECT_EQ(back.line, 4);
  EXPECT_NE(back.log.find("bad bytes"), std::string::npos);
  EXPECT_THROW(task_from_json(nlohmann::json::parse(R"({"task": 1})")), Error);
  EXPECT_FALSE(back.blame);
  g.blame = TaskBlame{"torus.vert", {"pass", 4, 4}, {"fail", 1, 4}};
  const TaskGrade blamed = task_from_json(task_json(g));
  ASSERT_TRUE(blamed.blame);
  EXPECT_EQ(blamed.blame->file, "torus.vert");
  EXPECT_EQ(blamed.blame->with_reference_vert.passing, 4u);
  EXPECT_EQ(blamed.blame->with_reference_frag.status, "fail");
  EXPECT_EQ(blamed.blame->with_reference_frag.passing, 1u);
}

TEST(GradeResult, BlameRuleNamesTheFileThatFailsWithTheReference) {
  EXPECT_EQ(blame_file(true, false, "02_diffuse.frag"), "torus.vert");
  EXPECT_EQ(blame_file(false, true, "02_diffuse.frag"), "02_diffuse.frag");
  EXPECT_EQ(blame_file(true, true, "02_diffuse.frag"), "both files together");
  EXPECT_EQ(blame_file(false, false, "02_diffuse.frag"), "both");
}

// ---- the child process runner ----

ChildOutcome sh(const std::string& script, double wall_s = 10.0) {
  ChildLimits limits;
  limits.wall_s = wall_s;
  return run_child({"/bin/sh", "-c", script}, limits);
}

TEST(GradeChild, CapturesOutputAndExitCode) {
  const ChildOutcome o = sh("echo out; echo err >&2; exit 3");
  EXPECT_EQ(o.out, "out\n");
  EXPECT_EQ(o.err, "err\n");
  EXPECT_EQ(o.exit_code, 3);
  EXPECT_FALSE(o.wall_exceeded || o.cpu_exceeded);
}

TEST(GradeChild, NamesTheSignalThatKilledIt) {
  const ChildOutcome o = sh("kill -SEGV $$");
  EXPECT_EQ(o.signal, SIGSEGV);
  EXPECT_EQ(signal_name(o.signal), "SIGSEGV");
}

TEST(GradeChild, TimeoutKillsTheWholeProcessGroup) {
  // The grandchild holds the pipes open: only a group kill ends this early.
  const ChildOutcome o = sh("sleep 30 & sleep 30", 0.3);
  EXPECT_TRUE(o.wall_exceeded);
  EXPECT_LT(o.seconds, 10.0);
}

TEST(GradeChild, MemoryCpuAndCoreLimitsApply) {
  ChildLimits limits;
  limits.memory_bytes = 64ull << 20;
  limits.cpu_s = 2.5;  // RLIMIT_CPU counts whole seconds: 3
  const ChildOutcome o = run_child({"/bin/sh", "-c", "ulimit -v; ulimit -t; ulimit -c"}, limits);
  EXPECT_EQ(o.out, std::to_string(64 * 1024) + "\n3\n0\n");
}

// A fake `sheen grade-task` that misbehaves: the parent maps it to crash.
nlohmann::json grade_with_fake_child(const std::string& name, const std::string& script) {
  const fs::path dir = tmp_dir(name);
  const GradeOptions o = fake_child_options(dir, script);
  std::ostringstream out;
  EXPECT_EQ(run_grade(o, out), 1);
  return nlohmann::json::parse(read_file(dir / "out/grade.json"));
}

TEST(GradeChild, GarbageOutputIsACrash) {
  const nlohmann::json doc = grade_with_fake_child("garbage", "echo 'not json'");
  EXPECT_EQ(doc["score"], 0.0);
  EXPECT_EQ(doc["tasks"][4]["status"], "crash");
  EXPECT_NE(doc["tasks"][4]["reason"].get<std::string>().find("no result"), std::string::npos);
  EXPECT_EQ(doc["tasks"][4]["scenes"].size(), 4u);  // listed, not judged
}

TEST(GradeChild, ASignalIsACrashNamingIt) {
  const nlohmann::json doc = grade_with_fake_child("abort", "kill -ABRT $$");
  EXPECT_EQ(doc["tasks"][0]["status"], "crash");
  EXPECT_EQ(doc["tasks"][0]["reason"], "killed by SIGABRT");
}

// A task child stopped during its own blame (here SIGKILL right after the
// line it prints before blame) keeps that grade; the parent blames the task
// with two more children (which here pass, without --reference-vert).
TEST(GradeChild, AChildStoppedDuringBlameKeepsItsGradeAndIsBlamedInChildren) {
  const nlohmann::json doc = grade_with_fake_child("blame_stopped", R"(t=$3
line() { printf '{"task":%s,"status":"%s","score":0,"scenes":[],"leniency":"none","reason":"%s","log":"","file":"","line":null,"driver":null}\n' "$t" "$1" "$2"; }
case " $* " in *" --reference-vert "*) line fail "graded before blame"; kill -KILL $$ ;; esac
line pass "a blame grading")");
  for (const auto& t : doc["tasks"]) {
    EXPECT_EQ(t["status"], "fail") << t;
    EXPECT_EQ(t["reason"], "graded before blame") << t;
    EXPECT_EQ(t.value("/blame/file"_json_pointer, ""), "both files together") << t;
    EXPECT_EQ(t.value("/blame/with_reference_vert/status"_json_pointer, ""), "pass") << t;
  }
}

// ---- whole submissions through the sheen binary ----

TEST(GradeSubmission, ReferenceScores100) {
  const Graded& g = graded("reference");
  expect_grades(g, {P, P, P, P, P, P, P, P, P, P}, 100.0);
  for (const auto& t : g.doc["tasks"]) {
    EXPECT_EQ(t["leniency"], "none");
    EXPECT_GE(t["scenes"].size(), 4u);
    for (const auto& s : t["scenes"]) EXPECT_NE(s["verdict"], "FAIL") << s;
  }
  EXPECT_FALSE(g.doc["driver"]["renderer"].get<std::string>().empty());
  EXPECT_NE(g.output.find("score 100.0 / 100"), std::string::npos) << g.output;
}

// Starter: its red 00_red.frag is right, so task 0 passes with the reference
// torus.vert (A) and blames torus.vert; every other red shader fails with the
// reference torus.vert too, and the flat, zero-varying torus.vert fails every
// reference shader (B): "both".
TEST(GradeSubmission, StarterFailsEveryTask) {
  const char* F = "fail";
  const char* V = "torus.vert";
  const char* B = "both";
  const Graded& g = graded("starter");
  expect_grades(g, {F, F, F, F, F, F, F, F, F, F}, 0.0, {V, B, B, B, B, B, B, B, B, B});
  expect_blame_counts(g, 0, 4, 0);
  for (int t = 1; t < kTaskCount; ++t) expect_blame_counts(g, t, 0, 0);
}

// llvmpipe ends the loop after 65 535 iterations; the counted render tells
// (grade/loop_counter.h), well within the default --timeout.
TEST(GradeSubmission, InfiniteLoopTimesOutAndOnlyThatTask) {
  const Graded& g = graded("infinite_loop");
  expect_grades(g, {P, P, P, P, "timeout", P, P, P, P, P}, 90.0);
  EXPECT_EQ(task_of(g, 4)["score"], 0.0);
  EXPECT_EQ(task_of(g, 4)["reason"], "loop does not end (reached 65535 iterations)");
}

TEST(GradeSubmission, CompileErrorNamesFileLineAndLog) {
  const Graded& g = graded("compile_error");
  expect_grades(g, {P, P, "compile-error", P, P, P, P, P, P, P}, 90.0);
  const auto& t = task_of(g, 2);
  EXPECT_EQ(t["file"], "02_diffuse.frag");
  EXPECT_TRUE(t["line"].is_number_integer()) << t;
  EXPECT_FALSE(t["log"].get<std::string>().empty());
  EXPECT_NE(t["reason"].get<std::string>().find("compile error"), std::string::npos) << t;
}

TEST(GradeSubmission, NanOutputFailsItsTask) {
  const Graded& g = graded("nan_output");
  expect_grades(g, {P, P, P, P, P, "fail", P, P, P, P}, 90.0,
                {nullptr, nullptr, nullptr, nullptr, nullptr, "05_diffspec.frag"});
  EXPECT_NE(task_of(g, 5)["reason"].get<std::string>().find("NaN output"), std::string::npos);
  EXPECT_GT(task_of(g, 5)["scenes"][0]["nonfinite"].get<int>(), 0);
}

TEST(GradeSubmission, SwappedRadiiFailEverythingAndBlameTorusVert) {
  const char* F = "fail";
  const char* V = "torus.vert";
  const Graded& g = graded("swapped_radii");
  // Tasks 1-9: the torus.vert fault's major deduction (5), not 0; task 0
  // (torus.vert's own task) a major fault of its picture (6 off).
  expect_grades(g, {F, F, F, F, F, F, F, F, F, F}, 49.0, {V, V, V, V, V, V, V, V, V, V});
  for (int t = 0; t < kTaskCount; ++t) expect_blame_counts(g, t, 4, 0);
  EXPECT_EQ(g.doc["faults"][0]["tasks"].size(), 9u) << g.doc["faults"];
  EXPECT_NE(g.output.find("task 3: 4 of 4 scenes fail; blame torus.vert"), std::string::npos) << g.output;
}

TEST(GradeSubmission, MissingAmbientFailsTask2AndBlamesItsShader) {
  const Graded& g = graded("no_ambient");
  // A term missing: the major deduction (6 off).
  expect_grades(g, {P, P, "fail", P, P, P, P, P, P, P}, 94.0, {nullptr, nullptr, "02_diffuse.frag"});
  expect_blame_counts(g, 2, 0, 4);
  EXPECT_EQ(task_of(g, 2)["deduction"]["severity"], "major");
}

TEST(GradeSubmission, MissingFileScoresZeroForItsTaskOnly) {
  const Graded& g = graded("missing_file");
  expect_grades(g, {P, P, P, P, P, P, P, P, P, "missing-file"}, 90.0);
  EXPECT_EQ(task_of(g, 9)["reason"], "09_combo.frag: missing");
}

TEST(GradeSubmission, TextureInUnversionedShaderNeedsLeniency) {
  const Graded& g = graded("needs_version");
  expect_grades(g, {P, P, P, P, P, P, P, P, P, P}, 100.0);
  EXPECT_EQ(task_of(g, 1)["leniency"], "version 150 compatibility");
  EXPECT_FALSE(task_of(g, 1)["log"].get<std::string>().empty());  // the original's log is kept
  expect_grades(graded("needs_version", "--strict"), {P, "compile-error", P, P, P, P, P, P, P, P}, 90.0);
}

TEST(GradeSubmission, VaryingWriteNeedsLeniency) {
  const Graded& g = graded("varying_write");
  expect_grades(g, {P, P, P, P, P, P, P, P, P, P}, 100.0);
  EXPECT_EQ(task_of(g, 2)["leniency"], "varying copy");
  expect_grades(graded("varying_write", "--strict"), {P, P, "compile-error", P, P, P, P, P, P, P}, 90.0);
}

TEST(GradeSubmission, HostileAndBrokenFilesCostTheirTaskOnly) {
  const fs::path dir = tmp_dir("hostile");
  fs::copy(submissions() / "reference", dir, fs::copy_options::recursive);
  fs::remove(dir / "00_red.frag");
  fs::create_symlink("/etc/hostname", dir / "00_red.frag");
  write_file(dir / "01_decal.frag", read_file(dir / "01_decal.frag") + std::string(kMaxShaderBytes, '/'));
  std::string diffuse = read_file(dir / "02_diffuse.frag");
  diffuse.replace(diffuse.find("float diffuse"), 13, "float diff\xff\xfeuse");  // Mesa: input ends there
  write_file(dir / "02_diffuse.frag", diffuse);
  write_file(dir / "03_bump_diffuse.frag", "// caf\xe9 \xff\n" + read_file(dir / "03_bump_diffuse.frag"));
  write_file(dir / "04_specular.frag", "uniform vec4 LMs;\nvoid shade() { gl_FragColor = LMs; }\n");  // no main
  write_file(dir / "05_diffspec.frag", "\xEF\xBB\xBF" + read_file(dir / "05_diffspec.frag"));  // a UTF-8 BOM
  write_file(dir / "06_bump_lit.frag", std::string("// \0\n", 5) + read_file(dir / "06_bump_lit.frag"));
  write_file(dir / "07_reflection.frag", "uniform vec4 LMa;\n\nvoid main() { vec4 c = LMa; }\n" + std::string(1, '\0'));
  write_file(dir / "08_bump_reflection.frag", "uniform vec4 LMa;\nvoid main() { vec4 c = LMa; }\n");
  const Graded& g = graded("hostile", "", dir);
  expect_grades(g, {"missing-file", "compile-error", "compile-error", P, "link-error", P, P, "compile-error", "fail", P},
                40.0, {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, "08_bump_reflection.frag"});
  EXPECT_EQ(task_of(g, 7)["reason"], "07_reflection.frag:4: NUL byte outside a comment");
  EXPECT_EQ(task_of(g, 7)["line"], 4);
  EXPECT_EQ(task_of(g, 8)["reason"], "08_bump_reflection.frag never writes gl_FragColor (nor gl_FragData)");
  EXPECT_FALSE(task_of(g, 4)["log"].get<std::string>().empty());
  EXPECT_NE(task_of(g, 0)["reason"].get<std::string>().find("outside"), std::string::npos);
  EXPECT_NE(task_of(g, 1)["reason"].get<std::string>().find("file too large"), std::string::npos);
  EXPECT_EQ(task_of(g, 2)["file"], "02_diffuse.frag");
}

TEST(GradeSubmission, MissingOrEmptyDirectoryIsExit3) {
  const Graded& missing = graded("no_such_submission");
  EXPECT_EQ(missing.code, 3) << missing.output;
  EXPECT_NE(missing.output.find("no such directory"), std::string::npos) << missing.output;
  EXPECT_EQ(std::count(missing.output.begin(), missing.output.end(), '\n'), 1) << missing.output;
  const Graded& empty = graded("empty", "", tmp_dir("empty_submission"));
  EXPECT_EQ(empty.code, 3) << empty.output;
  EXPECT_NE(empty.output.find("empty directory"), std::string::npos) << empty.output;
}

}  // namespace
}  // namespace sheen
