// What sheen writes and where: scene names that would leave the output
// folder, writes through symlinks, FIFOs and devices, the output lock, the
// pictures a new grading removes (docs/reliability.md, promise 5).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <thread>

#include "golden_test_util.h"
#include "grade/grade_task.h"
#include "grade/output_lock.h"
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
  std::string received;
  std::thread reader([&] { received = read_file(dir / "fifo.json"); });
  write_text_file(dir / "fifo.json", "through the fifo");
  reader.join();
  EXPECT_EQ(received, "through the fifo");
  EXPECT_EQ(fs::status(dir / "fifo.json").type(), fs::file_type::fifo);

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

}  // namespace
}  // namespace sheen
