// `sheen grade` reports and many submissions: CSV order and determinism
// under --jobs, --shard + --merge, Gradescope JSON, and the HTML report in
// a real headless browser. Three small submissions (a few tasks each, the
// others missing, so each grading is quick) are graded once per run mode.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <map>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "golden_test_util.h"
#include "grade/grade_batch.h"
#include "grade/grade_html.h"
#include "grade/png_data_uri.h"
#include "image/image_io.h"
#include "util/error.h"
#include "test_paths.h"

namespace sheen {
namespace {
using golden_test::read_file;
using golden_test::write_file;
namespace fs = std::filesystem;

// One folder per test: ctest runs each test in its own process, two at a time.
fs::path work() {
  return fs::path(SHEEN_TEST_TMP) / "grade_reports" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
}
fs::path submissions() { return fs::path(SHEEN_SOURCE_DIR) / "tests/submissions"; }

void copy_files(const fs::path& to, const std::vector<std::pair<std::string, std::string>>& from) {
  fs::create_directories(to);
  fs::copy_file(submissions() / "reference/torus.vert", to / "torus.vert");
  for (const auto& [sub, file] : from) fs::copy_file(submissions() / sub / file, to / file);
}

// a/sub: tasks 0-2 pass. b/sub (same name): 0 pass, 2 compile error, 3 the
// starter's (fails). c/plain: 2 without ambient (fails), 3 passes.
const std::vector<std::string>& dirs() {
  static const std::vector<std::string> made = [] {
    fs::remove_all(work());
    copy_files(work() / "in/a/sub", {{"reference", "00_red.frag"}, {"reference", "01_decal.frag"},
                                     {"reference", "02_diffuse.frag"}});
    copy_files(work() / "in/b/sub", {{"reference", "00_red.frag"}, {"compile_error", "02_diffuse.frag"},
                                     {"starter", "03_bump_diffuse.frag"}});
    copy_files(work() / "in/c/plain", {{"no_ambient", "02_diffuse.frag"}, {"reference", "03_bump_diffuse.frag"}});
    return std::vector<std::string>{(work() / "in/a/sub").string(), (work() / "in/b/sub").string(),
                                    (work() / "in/c/plain").string()};
  }();
  return made;
}

// `sheen grade ARGS` once per args; its exit code and output.
const golden_test::RunResult& sheen_grade(const std::string& args) {
  static std::map<std::string, golden_test::RunResult> cache;
  if (auto it = cache.find(args); it != cache.end()) return it->second;
  dirs();
  const fs::path log = work() / ("log" + std::to_string(cache.size()) + ".txt");
  const int status = std::system((std::string(SHEEN_BINARY) + " grade " + args + " >" + log.string() + " 2>&1").c_str());
  return cache[args] = {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(log)};
}

std::string all_dirs() { return dirs()[0] + " " + dirs()[1] + " " + dirs()[2]; }

std::string batch_csv(const std::string& name, const std::string& args) {
  const auto& r = sheen_grade(all_dirs() + " --out " + (work() / name).string() + " " + args);
  EXPECT_EQ(r.code, 0) << r.output;
  return read_file(work() / name / "grades.csv");
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(GradeReports, CsvRowsInOrderAndTheSameWhateverJobs) {
  const std::string one = batch_csv("jobs1", "--jobs 1");
  const std::string two = batch_csv("jobs2", "--jobs 2");
  EXPECT_EQ(one, two);
  const auto rows = lines(one);
  ASSERT_EQ(rows.size(), 4u) << one;
  EXPECT_TRUE(rows[0].starts_with("dir,score,task0,")) << rows[0];
  EXPECT_NE(rows[0].find(",status9,variant0,"), std::string::npos) << rows[0];
  EXPECT_TRUE(rows[0].ends_with(",blame8,blame9")) << rows[0];
  EXPECT_EQ(rows[1], dirs()[0] + ",30.00,10.00,10.00,10.00,0.00,0.00,0.00,0.00,0.00,0.00,0.00,"
                     "pass,pass,pass,missing-file,missing-file,missing-file,missing-file,missing-file,missing-file,"
                     "missing-file,reference,reference,reference,none,none,none,none,none,none,none,,,,,,,,,,");
  // c/plain: task 2 (no ambient) fails, blamed on its fragment shader.
  EXPECT_NE(rows[3].find(",none,reference,none,"), std::string::npos) << rows[3];
  EXPECT_TRUE(rows[3].ends_with(",,,02_diffuse.frag,,,,,,,")) << rows[3];
  // b/sub's task 3 (the starter's red) searched the variants: one cache for the batch.
  EXPECT_TRUE(fs::is_directory(work() / "jobs2/variant-cache/03_bump_diffuse_brick_light_behind"));
  EXPECT_TRUE(rows[2].starts_with(dirs()[1] + ",10.00,10.00,0.00,0.00,0.00,")) << rows[2];
  EXPECT_NE(rows[2].find(",pass,missing-file,compile-error,fail,"), std::string::npos) << rows[2];
  // Without ambient task 2 loses the major deduction: 4 of 10.
  EXPECT_TRUE(rows[3].starts_with(dirs()[2] + ",14.00,")) << rows[3];
  // The two folders named "sub" get distinct, deterministic result folders.
  EXPECT_TRUE(fs::exists(work() / "jobs2/sub/grade.json"));
  EXPECT_TRUE(fs::exists(work() / "jobs2/sub-2/grade.json"));
  EXPECT_EQ(read_file(work() / "jobs1/sub-2/grade.json"), read_file(work() / "jobs2/sub-2/grade.json"));
}

TEST(GradeReports, ShardsMergedEqualTheUnshardedCsv) {
  batch_csv("shard1", "--shard 1/2 --jobs 2");
  batch_csv("shard2", "--shard 2/2");
  const nlohmann::json first = nlohmann::json::parse(read_file(work() / "shard1/grades.json"));
  ASSERT_EQ(first["submissions"].size(), 2u);  // positions 1 and 3
  EXPECT_EQ(first["submissions"][1]["position"], 3);
  const auto& merged = sheen_grade("--merge " + (work() / "shard2").string() + " " + (work() / "shard1").string() +
                                   " --out " + (work() / "merged").string());
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_EQ(read_file(work() / "merged/grades.csv"), batch_csv("jobs2", "--jobs 2"));
  const auto& partial = sheen_grade("--merge " + (work() / "shard1").string() + " --out " + (work() / "bad").string());
  EXPECT_EQ(partial.code, 3) << partial.output;
  EXPECT_NE(partial.output.find("submission 2 of 3 missing"), std::string::npos) << partial.output;
  EXPECT_THROW(parse_shard("3/2"), Error);
  EXPECT_EQ(submission_names({"x/a", "y/a", "a-2", "z/a"}), (std::vector<std::string>{"a", "a-2", "a-2-2", "a-3"}));
}

// b/sub alone, with --gradescope and the default HTML report.
const golden_test::RunResult& single() {
  return sheen_grade(dirs()[1] + " --out " + (work() / "single").string() + " --gradescope " +
                     (work() / "single/results.json").string());
}

TEST(GradeReports, GradescopeJsonHasEveryTaskAndTheTotal) {
  ASSERT_EQ(single().code, 1) << single().output;
  const nlohmann::json doc = nlohmann::json::parse(read_file(work() / "single/results.json"));
  ASSERT_EQ(doc["tests"].size(), 10u);
  double sum = 0.0;
  for (const auto& t : doc["tests"]) {
    EXPECT_EQ(t["max_score"], 10.0);
    EXPECT_EQ(t["output_format"], "text");
    sum += t["score"].get<double>();
  }
  EXPECT_EQ(doc["score"].get<double>(), sum);
  EXPECT_EQ(doc["score"].get<double>(), 10.0);
  EXPECT_EQ(doc["tests"][2]["name"], "Task 2: 02_diffuse.frag");
  const std::string out2 = doc["tests"][2]["output"];
  EXPECT_NE(out2.find("status: compile-error"), std::string::npos) << out2;
  EXPECT_NE(out2.find("compile log:"), std::string::npos) << out2;
  const std::string out3 = doc["tests"][3]["output"];
  EXPECT_NE(out3.find("failing scene 03_"), std::string::npos) << out3;
  EXPECT_NE(out3.find("pixels failing"), std::string::npos) << out3;
  // The starter's red 03: wrong in every scene, and the output says why.
  EXPECT_NE(out3.find("deduction 10 (wrong): wrong in every scene"), std::string::npos) << out3;
  EXPECT_NE(out3.find("% of the torus off"), std::string::npos) << out3;
  EXPECT_EQ(doc["output"].get<std::string>().rfind("score rule: each task 10 points", 0), 0u) << doc["output"];
  EXPECT_NE(std::string(doc["tests"][0]["output"]).find("leniency: none\nvariant: reference\n"), std::string::npos);
}

TEST(GradeReports, HtmlEscapingAndBase64) {
  EXPECT_EQ(html_escape("<a href=\"x\">&'</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(base64_encode("Man"), "TWFu");
  EXPECT_EQ(base64_encode("Ma"), "TWE=");
  EXPECT_EQ(base64_encode("M"), "TQ==");
  EXPECT_EQ(png_bytes(Image8(2, 2, 3)).substr(1, 3), "PNG");
}

std::string chromium(const fs::path& dir, const std::string& args, const fs::path& report) {
  const fs::path profile = dir / "profile";
  fs::create_directories(profile);
  const std::string line = "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                           "--disable-background-networking --disable-component-update --disable-sync "
                           "--user-data-dir=" + profile.string() + " --window-size=1200,2000 " + args +
                           " file://" + report.string() + " >" + (dir / "stdout.txt").string() + " 2>" +
                           (dir / "stderr.txt").string();
  EXPECT_EQ(std::system(line.c_str()), 0) << read_file(dir / "stderr.txt");
  return read_file(dir / "stdout.txt");
}

TEST(GradeReports, HtmlReportOpensInHeadlessChromium) {
  ASSERT_EQ(single().code, 1) << single().output;
  const fs::path report = fs::canonical(work() / "single/report.html");
  const std::string html = read_file(report);
  // No external resources: every src is a data URI, no links or url().
  const std::regex src("src=\"");
  const std::regex data_src("src=\"data:image/png;base64,");
  const auto count = [&](const std::regex& r) {
    return std::distance(std::sregex_iterator(html.begin(), html.end(), r), std::sregex_iterator());
  };
  EXPECT_EQ(count(src), count(data_src));
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  EXPECT_LT(html.find("Task 2: 02_diffuse.frag"), html.find("Task 0: 00_red.frag"));  // failures first
  EXPECT_NE(html.find("<pre>"), std::string::npos);  // the compile log
  EXPECT_NE(html.find("<p>leniency: none; variant: reference</p>"), std::string::npos);
  EXPECT_NE(html.find("<p>Score rule: each task 10 points"), std::string::npos);
  EXPECT_NE(html.find("<p>deduction 10 (wrong): "), std::string::npos);
  const std::string dom = chromium(work() / "browser_dom", "--virtual-time-budget=10000 --dump-dom", report);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("data-images=\"(\\d+)/(\\d+)\""))) << dom.substr(0, 400);
  EXPECT_EQ(m[1].str(), m[2].str());
  EXPECT_GE(std::stoi(m[2].str()), 6);  // task 0's pass, task 3's failures, task 2's expected picture
  EXPECT_NE(dom.find("data-errors=\"0\""), std::string::npos);
  const fs::path shot = work() / "browser_shot" / "report.png";
  chromium(shot.parent_path(), "--screenshot=" + shot.string(), report);
  const Image8 image = read_image8(shot, 3);
  double sum = 0.0;
  double sum2 = 0.0;
  for (const auto v : image.pixels) {
    sum += v;
    sum2 += double(v) * v;
  }
  const double n = static_cast<double>(image.pixels.size());
  EXPECT_GT(sum2 / n - (sum / n) * (sum / n), 100.0);  // not blank
}

}  // namespace
}  // namespace sheen
