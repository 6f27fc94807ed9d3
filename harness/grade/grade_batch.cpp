#include "util/atomic_file.h"
#include "grade/grade_batch.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "util/output_dir.h"
#include "grade/csv_cell.h"
#include "grade/interrupt.h"
#include "grade/output_lock.h"
#include "grade/submission_files.h"
#include "grade/grade_junit.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

struct Submission {
  std::size_t position = 0;  // 1-based, in the full list
  GradeOptions options;      // dir and out set
  GradeReport report;
  std::atomic<int> tasks_done{0};
};

// "graded K/N submissions" on one line, rewritten in place.
class Progress {
 public:
  Progress(bool on, std::size_t total) : on_(on), total_(total) { show(); }
  // Ends the progress line if the run stopped before every submission.
  void end_line() {
    if (on_ && done_ != total_) std::cerr << "\n";
  }
  void submission_done() {
    if (!on_) return;
    std::lock_guard lock(mutex_);
    ++done_;
    show();
    if (done_ == total_) std::cerr << "\n";
  }

 private:
  void show() {
    if (on_) std::cerr << fmt::format("\rgraded {}/{} submissions", done_, total_) << std::flush;
  }
  bool on_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::mutex mutex_;
};

nlohmann::json grades_doc(const Shard& shard, std::size_t total, nlohmann::json entries) {
  return {{"shard", {{"index", shard.index}, {"count", shard.count}}}, {"total", total}, {"submissions", entries}};
}

// The CSV is made from the JSON as written (invalid UTF-8 in a folder name
// replaced by U+FFFD, as json_text does), which is what --merge reads back:
// an unsharded run and a merge of its shards write the same bytes.
void write_grades(const fs::path& out_dir, const std::string& csv, const std::string& json_file,
                  const nlohmann::json& doc, ScoreFiles& files) {
  make_output_dir(out_dir);
  const nlohmann::json written = nlohmann::json::parse(json_text(doc));
  files.write(json_file.empty() ? out_dir / "grades.json" : fs::path(json_file), grade_json_text(written));
  files.write(csv.empty() ? out_dir / "grades.csv" : fs::path(csv), grades_csv(written));
}

// Every task of every submission, submission-major, on `jobs` threads; each
// result lands in its own slot, so the outcome does not depend on jobs. A
// failure of the grader stops every task (no new one starts, the running
// children are killed) and is rethrown; an interrupt stops them too, and a
// submission is graded only if all its tasks finished (tasks_done).
void grade_all(std::vector<Submission>& subs, int jobs, Progress& progress) {
  const std::size_t count = subs.size() * kTaskCount;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<bool> stop{false};
  auto worker = [&] {
    for (std::size_t i = next++; i < count && !stop && interrupt_signal() == 0; i = next++) {
      Submission& sub = subs[i / kTaskCount];
      const int task = static_cast<int>(i % kTaskCount);
      try {
        sub.report.tasks[static_cast<std::size_t>(task)] = grade_submission_task(sub.options, task);
      } catch (const Interrupted&) {
        return;
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
        kill_running_children();
        return;
      }
      if (++sub.tasks_done == kTaskCount) progress.submission_done();
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::max(jobs, 1); ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  progress.end_line();
  if (failure) std::rethrow_exception(failure);
}

bool finished(const Submission& s) { return s.tasks_done == kTaskCount; }

// An interrupted run's grades.json says so and lists the positions not
// graded; its stderr note names how many.
void note_interruption(nlohmann::json& doc, const std::vector<Submission>& subs, const fs::path& grades_file) {
  nlohmann::json not_graded = nlohmann::json::array();
  for (const auto& s : subs)
    if (!finished(s)) not_graded.push_back(s.position);
  const int signal = interrupt_signal();
  doc["interrupted"] = true;
  doc["signal"] = signal_name(signal);
  doc["not_graded"] = not_graded;
  std::cerr << fmt::format("sheen: grade: interrupted by {}: {} of {} submissions graded, {} not (their positions "
                           "are listed in {}); grade those again\n",
                           signal_name(signal), subs.size() - not_graded.size(), subs.size(), not_graded.size(),
                           grades_file.string());
}

fs::path batch_root(const GradeOptions& base) { return base.out.empty() ? fs::path("out/grade") : fs::path(base.out); }

}  // namespace

Shard parse_shard(const std::string& text) {
  static const std::regex form("([0-9]{1,6})/([0-9]{1,6})");
  std::smatch m;
  if (std::regex_match(text, m, form)) {
    const Shard s{std::stoi(m[1].str()), std::stoi(m[2].str())};
    if (s.index >= 1 && s.index <= s.count) return s;
  }
  throw Error(ExitCode::usage, "--shard: '" + text + "': expected i/n with 1 <= i <= n");
}

std::vector<std::string> submission_names(const std::vector<fs::path>& dirs) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const auto& dir : dirs) {
    const std::string base = fs::weakly_canonical(dir).filename().string();
    std::string name = base;
    for (int k = 2; used.count(name) > 0; ++k) name = fmt::format("{}-{}", base, k);
    used.insert(name);
    names.push_back(name);
  }
  return names;
}

int run_grade_batch(const BatchOptions& o, std::ostream& out) {
  for (const auto& dir : o.dirs) require_submission_dir(dir);
  const std::vector<std::string> names = submission_names(o.dirs);
  const fs::path root = batch_root(o.base);
  make_output_dir(root);  // an unwritable ROOT fails now, not after the grading
  const OutputLock lock(root);
  std::vector<std::size_t> positions;  // round-robin: 0-based p with p mod n = i - 1
  for (std::size_t p = static_cast<std::size_t>(o.shard.index - 1); p < o.dirs.size();
       p += static_cast<std::size_t>(o.shard.count))
    positions.push_back(p);
  std::vector<Submission> subs(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const std::size_t p = positions[k];
    Submission& s = subs[k];
    s.position = p + 1;
    s.options = o.base;
    s.options.dir = o.dirs[p];
    s.options.out = (root / names[p]).string();
    // One cache for the whole batch: every submission's variants reuse it.
    if (o.base.variant_cache.empty()) s.options.variant_cache = root / "variant-cache";
    s.report = new_grade_report(s.options);
    s.report.tasks.resize(kTaskCount);
    clear_grade_images(s.options);
  }
  Progress progress(o.progress, subs.size());
  grade_all(subs, o.jobs, progress);
  const bool interrupted = !std::all_of(subs.begin(), subs.end(), finished);
  nlohmann::json entries = nlohmann::json::array();
  std::vector<JunitSuite> suites;
  ScoreFiles files;
  for (const auto& s : subs) {
    if (!finished(s)) continue;
    write_grade_outputs(s.options, s.report, files);
    suites.push_back(grade_junit_suite(names[s.position - 1], s.report, grade_images_folder(s.options)));
    entries.push_back({{"position", s.position}, {"dir", s.options.dir.string()},
                       {"name", names[s.position - 1]}, {"grade", grade_json(s.report)}});
    out << fmt::format("{:>6.1f}  {}\n", total_score(s.report), s.options.dir.string());
  }
  nlohmann::json doc = grades_doc(o.shard, o.dirs.size(), entries);
  if (interrupted) note_interruption(doc, subs, root / "grades.json");
  write_grades(root, o.csv, "", doc, files);
  if (!o.junit.empty()) files.write(o.junit, junit_xml("sheen grade", suites));
  files.keep();
  out << fmt::format("graded {} of {} submissions (shard {}/{}); results in {}\n", entries.size(), o.dirs.size(),
                     o.shard.index, o.shard.count, (root / "grades.json").string());
  return interrupted ? 128 + interrupt_signal() : 0;
}

int run_grade_merge(const std::vector<fs::path>& shard_dirs, const std::string& out_dir, const std::string& csv,
                    const std::string& json_file, std::ostream& out) {
  std::vector<nlohmann::json> entries;
  std::optional<std::size_t> total;
  for (const auto& dir : shard_dirs) {
    const fs::path file = dir / "grades.json";
    std::ifstream in(file);
    nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
    if (!in || doc.is_discarded() || !doc.contains("total") || !doc.contains("submissions"))
      throw Error(ExitCode::input, file.string() + ": not a sheen grades.json");
    if (doc.value("interrupted", false))
      throw Error(ExitCode::input, file.string() + ": an interrupted run (\"not_graded\" lists the submissions "
                                   "it did not grade): grade that shard again");
    if (total && *total != doc["total"].get<std::size_t>())
      throw Error(ExitCode::input, file.string() + ": total: shards of different runs");
    total = doc["total"].get<std::size_t>();
    for (auto& e : doc["submissions"]) entries.push_back(std::move(e));
  }
  auto position = [](const nlohmann::json& e) { return e.at("position").get<std::size_t>(); };
  std::sort(entries.begin(), entries.end(), [&](const auto& a, const auto& b) { return position(a) < position(b); });
  for (std::size_t i = 0; i < *total; ++i) {  // entry i must be position i + 1
    if (i >= entries.size() || position(entries[i]) != i + 1)
      throw Error(ExitCode::input, fmt::format("--merge: submission {} of {} missing", i + 1, *total));
    if (i + 1 < entries.size() && position(entries[i + 1]) == i + 1)
      throw Error(ExitCode::input, fmt::format("--merge: submission {} of {} repeated", i + 1, *total));
  }
  if (entries.size() != *total)
    throw Error(ExitCode::input, fmt::format("--merge: {} results for {} submissions", entries.size(), *total));
  const fs::path root = out_dir.empty() ? fs::path("out/grade") : fs::path(out_dir);
  const OutputLock lock(root);
  ScoreFiles files;
  write_grades(root, csv, json_file, grades_doc({1, 1}, *total, entries), files);
  files.keep();
  out << fmt::format("merged {} submissions from {} shards into {}\n", entries.size(), shard_dirs.size(),
                     (csv.empty() ? root / "grades.csv" : fs::path(csv)).string());
  return 0;
}

std::string grades_csv(const nlohmann::json& grades) {
  std::string text = "dir,score";
  for (int t = 0; t < kTaskCount; ++t) text += fmt::format(",task{}", t);
  for (const char* column : {"status", "variant", "blame"})
    for (int t = 0; t < kTaskCount; ++t) text += fmt::format(",{}{}", column, t);
  text += "\n";
  for (const auto& e : grades.at("submissions")) {
    const nlohmann::json& g = e.at("grade");
    text += csv_cell(e.at("dir").get<std::string>()) + fmt::format(",{:.2f}", g.at("score").get<double>());
    for (const auto& t : g.at("tasks")) text += fmt::format(",{:.2f}", t.at("score").get<double>());
    for (const auto& t : g.at("tasks")) text += "," + t.at("status").get<std::string>();
    for (const auto& t : g.at("tasks")) text += "," + csv_cell(t.value("variant", std::string("none")));
    for (const auto& t : g.at("tasks")) text += "," + csv_cell(t.value("/blame/file"_json_pointer, std::string()));
    text += "\n";
  }
  return text;
}

}  // namespace sheen
