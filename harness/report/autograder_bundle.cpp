#include "report/autograder_bundle.h"

#include <unistd.h>

#include <array>
#include <string>

#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

// What a build of the grader needs from the source tree (no tests, docs or
// benchmarks: setup.sh builds with BUILD_TESTING=OFF, SHEEN_BENCHMARKS=OFF).
constexpr std::array<const char*, 7> kTreeParts = {"CMakeLists.txt", "harness", "glsl", "scenes",
                                                   "golden", "rubric", "examples/gradescope"};
constexpr std::array<const char*, 2> kScripts = {"setup.sh", "run_autograder"};

void require_empty_or_absent(const fs::path& out) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec) || !fs::is_empty(out, ec))
    throw Error(ExitCode::output, out.string() + ": exists and is not an empty folder: give a new one");
}

void build_bundle(const fs::path& tmp, const fs::path& source) {
  for (const char* part : kTreeParts) {
    const fs::path from = source / part;
    if (!fs::exists(from)) throw Error(ExitCode::input, from.string() + ": missing from the source tree");
    fs::create_directories((tmp / "sheen" / part).parent_path());
    fs::copy(from, tmp / "sheen" / part, fs::copy_options::recursive);
  }
  for (const char* script : kScripts) {
    fs::copy_file(source / "examples/gradescope" / script, tmp / script);
    fs::permissions(tmp / script, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                      fs::perms::others_read | fs::perms::others_exec);
  }
}

}  // namespace

void write_autograder_bundle(const fs::path& out, const fs::path& source) {
  require_empty_or_absent(out);
  const fs::path target = fs::absolute(out).lexically_normal();
  const fs::path parent = target.parent_path();
  const fs::path tmp = parent / ("." + target.filename().string() + ".tmp-" + std::to_string(getpid()));
  try {
    fs::create_directories(parent);
    fs::remove_all(tmp);
    fs::create_directory(tmp);
    build_bundle(tmp, source);
    std::error_code ignored;
    fs::remove(target, ignored);  // only an empty folder is there, if anything
    fs::rename(tmp, target);
  } catch (const fs::filesystem_error& e) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw Error(ExitCode::output, e.path1().string() + ": " + e.code().message());
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
}

}  // namespace sheen
