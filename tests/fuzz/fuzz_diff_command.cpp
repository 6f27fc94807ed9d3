// libFuzzer harness: `sheen diff`'s command line and the compare of two small
// images (cli/cmd_diff.cpp, compare/). The input is newline-separated:
//   line 1, line 2: pictures Q and R: bytes width, height, channels (each
//     taken modulo 8, 8, 4, plus 1), then one byte per value (0..247 is
//     k/247; 248..255 are NaN, +inf, -inf, -1, 2, 1e30, -0, a denormal)
//   line 3: the text of s.json (a scene file, for --scene)
//   further lines: the arguments after `sheen diff`
// Before each run the scratch folder (the working directory) holds q.png,
// q.exr, r.png, r.exr (write_image of Q and R) and s.json; arguments with a
// '/' are refused, so the command writes nowhere else. A finding: a crash, a
// sanitizer report, a slow input (-timeout), an exception but CLI11's parse
// errors and sheen::Error escaping the command (exit 70 in sheen), an exit
// code outside diff's 0..4, or a compare whose result depends on the
// thread count.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <sanitizer/common_interface_defs.h>

#include "cli/commands.h"
#include "compare/compare.h"
#include "image/image_io.h"
#include "finding.h"
#include "scratch_dir.h"
#include "split_input.h"
#include "util/error.h"

namespace {

using sheen::fuzz::finding;

float value_of(unsigned char byte) {
  constexpr float kSpecial[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                -std::numeric_limits<float>::infinity(), -1.0f, 2.0f, 1e30f, -0.0f,
                                std::numeric_limits<float>::denorm_min()};
  return byte < 248 ? static_cast<float>(byte) / 247.0f : kSpecial[byte - 248];
}

sheen::ImageF picture(const std::string& spec) {
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(i < spec.size() ? spec[i] : '\0'); };
  sheen::ImageF image(1 + byte(0) % 8, 1 + byte(1) % 8, 1 + byte(2) % 4);
  const std::size_t given = spec.size() > 3 ? spec.size() - 3 : 0;
  for (std::size_t i = 0; i < image.pixels.size() && given > 0; ++i) image.pixels[i] = value_of(byte(3 + i % given));
  return image;
}

// The files the arguments may name, written afresh for each input.
void prepare_files(const sheen::ImageF& q, const sheen::ImageF& r, const std::string& scene) {
  sheen::fuzz::clear_scratch_dir();
  const auto& dir = sheen::fuzz::scratch_dir();
  sheen::write_image(dir / "q.png", q);
  sheen::write_image(dir / "q.exr", q);
  sheen::write_image(dir / "r.png", r);
  sheen::write_image(dir / "r.exr", r);
  sheen::fuzz::write_scratch_file("s.json", reinterpret_cast<const std::uint8_t*>(scene.data()), scene.size());
}

// stderr while the command runs: /dev/null (diff prints a line per refused
// input); the sanitizers report on a copy of the real stderr throughout.
int quiet_stderr = -1;
int real_stderr = -1;

struct QuietStderr {
  QuietStderr() {
    std::fflush(stderr);
    dup2(quiet_stderr, 2);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    dup2(real_stderr, 2);
  }
};

int run_diff(const std::vector<std::string>& lines) {
  CLI::App app{"sheen"};
  app.require_subcommand(1);
  int exit_code = 0;
  sheen::cli::add_diff_command(app, exit_code);
  std::vector<std::string> args{"sheen", "diff"};
  args.insert(args.end(), lines.begin() + std::min<std::size_t>(3, lines.size()), lines.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  try {
    const QuietStderr quiet;
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
    return static_cast<int>(sheen::ExitCode::usage);  // main.cpp: exit 2 (or 0 for --help)
  } catch (const sheen::Error& e) {
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    finding(std::string("sheen diff threw ") + e.what() + " (exit 70 in sheen)");
  }
  if (exit_code < 0 || exit_code > 4) finding("sheen diff exited " + std::to_string(exit_code));
  return exit_code;
}

// compare_images promises bit-identical results whatever the thread count.
void compare_threads_agree(const sheen::ImageF& q, const sheen::ImageF& r) {
  sheen::Tolerances tol;
  tol.position_deviation_px = 1;
  try {
    const std::string one = sheen::compare_images(q, r, tol, 1, 1).summary();
    const std::string three = sheen::compare_images(q, r, tol, 1, 3).summary();
    if (one != three) finding("1 thread: " + one + "; 3 threads: " + three);
  } catch (const sheen::Error&) {
    // NaN in the reference, a size mismatch: refused the same way each time
  }
}

bool writes_outside_scratch(const std::vector<std::string>& lines) {
  for (std::size_t i = 3; i < lines.size(); ++i)
    if (lines[i].find('/') != std::string::npos) return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // diff prints its verdict on stdout: nowhere; its errors: see QuietStderr.
  if (std::freopen("/dev/null", "w", stdout) == nullptr) std::abort();
  quiet_stderr = open("/dev/null", O_WRONLY);
  real_stderr = dup(2);
  if (quiet_stderr < 0 || real_stderr < 0) std::abort();
  __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<std::intptr_t>(real_stderr)));
  if (chdir(sheen::fuzz::scratch_dir().c_str()) != 0) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> lines = sheen::fuzz::split_input(data, size, '\n');
  if (writes_outside_scratch(lines)) return -1;  // not added to the corpus
  const sheen::ImageF q = picture(lines.front());
  const sheen::ImageF r = picture(sheen::fuzz::field(lines, 1));
  prepare_files(q, r, sheen::fuzz::field(lines, 2));
  run_diff(lines);
  compare_threads_agree(q, r);
  return 0;
}
