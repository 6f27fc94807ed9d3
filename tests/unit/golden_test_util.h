#pragma once
// Shared by test_golden.cpp and test_check.cpp: a scratch project (scenes/,
// golden/, out/) under SHEEN_TEST_TMP and a way to run the sheen binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include "test_paths.h"

namespace sheen::golden_test {
namespace fs = std::filesystem;

inline std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void write_file(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// A 64 x 48 scene; `fragment` picks the task, `light` the light colour.
inline std::string tiny_scene(const std::string& fragment = "02_diffuse.frag",
                              const std::string& light = "White") {
  return R"({"shaders": {"fragment": ")" + fragment + R"("}, "image": {"width": 64, "height": 48},
            "camera": {"eye": [0, 2, 4]}, "light": {"color": ")" + light + R"("},
            "background": [0.1, 0.1, 0.2]})";
}

struct RunResult {
  int code = -1;
  std::string output;  // stdout and stderr
};

class Workspace {
 public:
  // A fresh folder named after the running test.
  Workspace() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(SHEEN_TEST_TMP) / "golden" / (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenes");
  }
  const fs::path& root() const { return root_; }
  fs::path scenes() const { return root_ / "scenes"; }
  fs::path golden() const { return root_ / "golden"; }
  fs::path out() const { return root_ / "out"; }

  fs::path add_scene(const std::string& relative, const std::string& text) const {
    const fs::path file = scenes() / relative;
    write_file(file, text);
    return file;
  }

  // `sheen COMMAND --golden G --scenes-root S ARGS`.
  RunResult sheen(const std::string& command, const std::string& args) const {
    const fs::path log = root_ / "run.txt";
    const std::string line = std::string(SHEEN_BINARY) + " " + command + " --golden " + golden().string() +
                             " --scenes-root " + scenes().string() + " " + args + " >" + log.string() + " 2>&1";
    const int status = std::system(line.c_str());
    RunResult result;
    result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.output = read_file(log);
    return result;
  }

 private:
  fs::path root_;
};

// Files whose names start with '.' (write_file_atomic's temporaries) below dir.
inline int hidden_files(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.path().filename().string()[0] == '.' ? 1 : 0;
  return n;
}

}  // namespace sheen::golden_test
