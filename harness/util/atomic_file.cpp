#include "util/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kTemporaryMark = ".tmp-";

bool all_digits(std::string_view text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

void write_via_temporary(const fs::path& target, const std::function<void(const fs::path& tmp)>& write) {
  static std::atomic<unsigned> counter{0};
  fs::path dir = target.parent_path();
  std::error_code ec;  // a name too long to look up (ENAMETOOLONG) is an output error too
  if (!dir.empty() && !fs::is_directory(dir, ec)) {
    throw Error(ExitCode::output, target.string() + ": directory " + dir.string() +
                                      (ec ? " cannot be used: " + ec.message() : " does not exist"));
  }
  // A hidden name beside the target (same file system, so rename is atomic);
  // the writers (stb, OpenEXR) do not go by the extension.
  fs::path tmp = dir / fmt::format(".{}{}{}-{}", target.filename().string(), kTemporaryMark, ::getpid(), counter++);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(ExitCode::output, target.string() + ": cannot write: " + ec.message());
  }
}

[[noreturn]] void throw_write_error(const fs::path& target, const char* what, int error) {
  throw Error(ExitCode::output, fmt::format("{}: {}: {}", target.string(), what, std::strerror(error)));
}

}  // namespace

std::optional<std::string> temporary_file_target(const std::string& file_name) {
  const std::size_t mark = file_name.rfind(kTemporaryMark);
  if (file_name.size() < 2 || file_name[0] != '.' || mark == std::string::npos || mark < 2) return std::nullopt;
  const std::string_view numbers = std::string_view(file_name).substr(mark + kTemporaryMark.size());
  const std::size_t dash = numbers.find('-');
  if (dash == std::string_view::npos || !all_digits(numbers.substr(0, dash)) || !all_digits(numbers.substr(dash + 1)))
    return std::nullopt;
  return file_name.substr(1, mark - 1);
}

bool is_replaced_atomically(const fs::path& target) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  return status.type() == fs::file_type::not_found || fs::is_regular_file(status);
}

void write_file_atomic(const fs::path& target, const std::function<void(const fs::path& tmp)>& write) {
  if (is_replaced_atomically(target)) return write_via_temporary(target, write);
  // Text already printed comes first where the target is what stdout is
  // (`--json /dev/stdout`).
  std::cout.flush();
  std::fflush(stdout);
  write(target);
}

void write_bytes_file(const fs::path& target, const void* data, std::size_t size, const char* what) {
  write_file_atomic(target, [&](const fs::path& file) {
    std::FILE* out = std::fopen(file.c_str(), "wb");
    if (out == nullptr) throw_write_error(target, what, errno);
    const bool written = std::fwrite(data, 1, size, out) == size;
    const int write_errno = errno;
    // fclose flushes: a full device (/dev/full) reports ENOSPC here.
    if (std::fclose(out) != 0 || !written) throw_write_error(target, what, written ? errno : write_errno);
  });
}

void write_text_file(const fs::path& target, const std::string& text) {
  write_bytes_file(target, text.data(), text.size());
}

}  // namespace sheen
