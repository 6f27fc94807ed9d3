// util/bounded_file.h and the shader reads built on it: a size cap, and
// FIFOs, devices and folders refused at once, before any read.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <functional>
#include <string>

#include "gl/gl_renderer.h"
#include "util/bounded_file.h"
#include "util/error.h"
#include "util/input_limits.h"
#include "test_files.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;

using test::write_text;

fs::path fresh_dir(const std::string& name) { return test::fresh_test_dir("bounded_file", name); }

// The Error's whole message, which must be `expected`.
void expect_refused(const std::function<void()>& call, const std::string& expected) {
  try {
    call();
    ADD_FAILURE() << "not refused: " << expected;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_EQ(std::string(e.what()), expected);
  }
}

TEST(BoundedFile, ReadsUpToTheCapAndRefusesOneByteMore) {
  const fs::path dir = fresh_dir("cap");
  const fs::path at_cap = write_text(dir / "ten", "0123456789");
  EXPECT_EQ(read_bounded_file(at_cap, 10, "test file"), "0123456789");
  EXPECT_EQ(read_bounded_file(write_text(dir / "empty", ""), 10, "test file"), "");
  expect_refused([&] { read_bounded_file(at_cap, 9, "test file"); },
                 at_cap.string() + ": cannot read test file: 10 bytes; the limit is 9 bytes");
}

TEST(BoundedFile, FifosDevicesFoldersAndMissingFilesAreRefused) {
  const fs::path dir = fresh_dir("kinds");
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No writer: a blocking open(2) would wait here for ever.
  expect_refused([&] { read_bounded_file(fifo, 100, "test file"); },
                 fifo.string() + ": cannot read test file: not a regular file");
  expect_refused([&] { read_bounded_file("/dev/zero", 100, "test file"); },
                 "/dev/zero: cannot read test file: not a regular file");
  expect_refused([&] { read_bounded_file(dir, 100, "test file"); },
                 dir.string() + ": cannot read test file: is a directory");
  expect_refused([&] { read_bounded_file(dir / "missing", 100, "test file"); },
                 (dir / "missing").string() + ": cannot read test file: no such file");
  const fs::path long_name = dir / std::string(300, 'n');
  expect_refused([&] { read_bounded_file(long_name, 100, "test file"); },
                 long_name.string() + ": cannot read test file: File name too long");
}

TEST(BoundedFile, LimitsReadAsTheDocsGiveThem) {
  EXPECT_EQ(byte_count_text(std::uintmax_t{1} << 20), "1 MiB");
  EXPECT_EQ(byte_count_text(kMaxImageFileBytes), "513 MiB");
  EXPECT_EQ(byte_count_text(1000), "1000 bytes");
}

// render and check read shaders as the grader does (docs/grading.md).
TEST(ShaderFile, ReadsAreCappedAndOnlyOfRegularFiles) {
  const fs::path dir = fresh_dir("shader");
  const fs::path big = write_text(dir / "big.frag", std::string(kMaxShaderBytes + 1, ' '));
  expect_refused([&] { read_shader_file(big); },
                 big.string() + ": cannot read shader file: 1048577 bytes; the limit is 1 MiB");
  const fs::path fifo = dir / "fifo.frag";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused([&] { read_shader_file(fifo); }, fifo.string() + ": cannot read shader file: not a regular file");
  expect_refused([&] { read_shader_file("/dev/zero"); }, "/dev/zero: cannot read shader file: not a regular file");
  const fs::path ok = write_text(dir / "ok.frag", "void main() {}\n");
  EXPECT_EQ(read_shader_file(ok).text, "void main() {}\n");
}

}  // namespace
}  // namespace sheen
