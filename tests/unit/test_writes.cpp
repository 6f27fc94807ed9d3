// What sheen writes and where: scene names that would leave the output
// folder, writes through symlinks, FIFOs and devices, the output lock, the
// pictures a new grading removes, CSV injection and Gradescope's text
// (docs/reliability.md, promises 5 and 8).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "golden_test_util.h"
#include "grade/csv_cell.h"
#include "grade/grade_batch.h"
#include "grade/grade_task.h"
#include "grade/gradescope.h"
#include "grade/output_lock.h"
#include "util/plain_text.h"
#include "scene/scene_file.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "test_paths.h"

namespace sheen {
namespace {
namespace fs = std::filesystem;
using golden_test::read_file;

fs::path fresh_dir(const std::string& name) { return test::fresh_test_dir("writes/" + name); }

ino_t inode_of(const fs::path& file) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0) << file;
  return st.st_ino;
}

// The Error a call throws; fails the test if it throws none.
Error error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no Error thrown";
  return Error(ExitCode::ok, "");
}

Scene scene_named(const std::string& name) {
  return scene_from_json(nlohmann::json{{"name", name}}, "scenes/hostile.json");
}

TEST(Writes, SceneNamesThatLeaveTheFolderAreRefused) {
  const std::vector<std::string> names = {"../../../x", "/abs/x", "a/b", ".", "..", "", "a\nb",
                                          std::string("a\0b", 3), "\x1b[2J", std::string(201, 'n')};
  for (const std::string& name : names) {
    const Error e = error_of([&] { scene_named(name); });
    EXPECT_EQ(e.code(), ExitCode::input) << name;
    const std::string what = e.what();
    EXPECT_TRUE(what.starts_with("scenes/hostile.json: name")) << what;
    EXPECT_EQ(what.find_first_of("\n\x1b"), std::string::npos) << what;
    EXPECT_LT(what.size(), 160u) << what;
  }
  EXPECT_EQ(scene_named("my scene-1.v2 (é)").name, "my scene-1.v2 (é)");
  EXPECT_EQ(scene_named(std::string(200, 'n')).name.size(), 200u);
  // --set reaches the name too.
  EXPECT_EQ(error_of([] { default_scene({parse_override("name=../x")}); }).code(), ExitCode::input);
}

TEST(Writes, RegularFilesAreReplacedAtomicallyOthersWrittenThrough) {
  const fs::path dir = fresh_dir("through");
  write_text_file(dir / "plain.json", "old");
  const ino_t old_inode = inode_of(dir / "plain.json");
  write_text_file(dir / "plain.json", "new");
  EXPECT_NE(inode_of(dir / "plain.json"), old_inode) << "a regular file is replaced by rename";
  EXPECT_EQ(read_file(dir / "plain.json"), "new");

  fs::create_directories(dir / "real");
  fs::create_symlink("real/target.json", dir / "link.json");
  write_text_file(dir / "link.json", "through the link");
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(read_file(dir / "real/target.json"), "through the link");

  ASSERT_EQ(::mkfifo((dir / "fifo.json").c_str(), 0600), 0);
  // The reading end is open first (non-blocking), so the write finds a reader
  // and the text fits the pipe's buffer: no thread, and a regression that
  // renames over the FIFO fails instead of hanging.
  const int reader = ::open((dir / "fifo.json").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  write_text_file(dir / "fifo.json", "through the fifo");
  char received[64] = {};
  const ssize_t n = ::read(reader, received, sizeof received);
  ::close(reader);
  EXPECT_EQ(std::string(received, n > 0 ? static_cast<std::size_t>(n) : 0), "through the fifo");
  EXPECT_EQ(fs::status(dir / "fifo.json").type(), fs::file_type::fifo);

  EXPECT_TRUE(is_replaced_atomically(dir / "missing.json"));
  EXPECT_FALSE(is_replaced_atomically("/dev/null"));
  // Through a link first, and only then the device itself: run as root, a
  // regression replaces the test's link, never the machine's /dev/full.
  fs::create_symlink("/dev/full", dir / "full");
  EXPECT_EQ(error_of([&] { write_text_file(dir / "full", "x"); }).code(), ExitCode::output);
  ASSERT_TRUE(fs::is_symlink(dir / "full"));
  ASSERT_FALSE(is_replaced_atomically("/dev/full"));
  const Error full = error_of([] { write_text_file("/dev/full", "x"); });
  EXPECT_EQ(full.code(), ExitCode::output);
  EXPECT_NE(std::string(full.what()).find("/dev/full: cannot write: No space left on device"), std::string::npos)
      << full.what();
  EXPECT_EQ(fs::status("/dev/full").type(), fs::file_type::character);
}

TEST(Writes, TemporaryFileNamesAndSavedPictures) {
  EXPECT_EQ(temporary_file_target(".a.png.tmp-12-3"), "a.png");
  EXPECT_EQ(temporary_file_target("a.png.tmp-12-3"), std::nullopt);
  EXPECT_EQ(temporary_file_target(".a.png.tmp-x-3"), std::nullopt);
  EXPECT_EQ(temporary_file_target(".a.png.tmp-12"), std::nullopt);
  EXPECT_TRUE(is_saved_picture_name("02_diffuse_light_behind.render.png"));
  EXPECT_TRUE(is_saved_picture_name("02_diffuse_light_behind.mask.png"));
  EXPECT_TRUE(is_saved_picture_name(".02_diffuse_light_behind.mask.png.tmp-4711-0"));
  EXPECT_FALSE(is_saved_picture_name("photo.png"));
  EXPECT_FALSE(is_saved_picture_name(".render.png"));
  EXPECT_FALSE(is_saved_picture_name("x.render.png.bak"));
  EXPECT_FALSE(is_saved_picture_name("notes.txt"));
}

TEST(Writes, OutputLockRefusesASecondHolder) {
  const fs::path dir = fresh_dir("lock") / "out";
  {
    const OutputLock first(dir);
    const Error e = error_of([&] { OutputLock second(dir); });
    EXPECT_EQ(e.code(), ExitCode::output);
    const std::string what = e.what();
    EXPECT_NE(what.find(dir.string() + ": another sheen grade (pid " + std::to_string(::getpid()) + ")"),
              std::string::npos)
        << what;
  }
  const OutputLock again(dir);  // released with the first
  EXPECT_TRUE(fs::is_regular_file(dir / kOutputLockName));
}

TEST(Writes, CsvCellsCannotStartAFormula) {
  EXPECT_EQ(csv_cell("tests/a/sub"), "tests/a/sub");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("a=b+c"), "a=b+c");
  EXPECT_EQ(csv_cell("=HYPERLINK(\"http://x\",\"y\")"), "\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\"");
  for (const std::string lead : {"+", "-", "@", "\t", "\r"}) EXPECT_EQ(csv_cell(lead + "1"), "\"'" + lead + "1\"");
  nlohmann::json grades = {{"submissions", nlohmann::json::array()}};
  nlohmann::json tasks = nlohmann::json::array();
  for (int t = 0; t < 10; ++t) tasks.push_back({{"score", 0.0}, {"status", "missing-file"}});
  grades["submissions"].push_back({{"dir", "=cmd|' /C calc'!A0"}, {"grade", {{"score", 0.0}, {"tasks", tasks}}}});
  const std::string csv = grades_csv(grades);
  EXPECT_NE(csv.find("\n\"'=cmd|' /C calc'!A0\",0.00,"), std::string::npos) << csv;
}

TEST(Writes, GradescopeOutputIsPlainText) {
  EXPECT_EQ(plain_text("a\x1b[31mb\r\nc\tdé’"), "a[31mb\nc\tdé’");
  EXPECT_EQ(plain_text(std::string("n\0u\x7fl\x01l", 7)), "null");
  EXPECT_EQ(plain_text("c1 \xc2\x9b here"), "c1  here");
  EXPECT_EQ(plain_text("bidi \xe2\x80\xae" "evil\xe2\x81\xa6 end"), "bidi evil end");
  GradeReport report;
  TaskGrade task = failed_task(2, TaskStatus::compile_error, "02_diffuse.frag: compile error");
  task.log = "0:3(1): error: #error \x1b]0;owned\x07\x1b[2J\n";
  report.tasks.push_back(task);
  const nlohmann::json doc = gradescope_json(report);
  const nlohmann::json& test = doc["tests"][0];
  EXPECT_EQ(test["output_format"], "text");
  const std::string output = test["output"];
  EXPECT_EQ(output.find('\x1b'), std::string::npos) << output;
  EXPECT_EQ(output.find('\x07'), std::string::npos) << output;
  EXPECT_NE(output.find("#error ]0;owned[2J\n"), std::string::npos) << output;
}

}  // namespace
}  // namespace sheen
