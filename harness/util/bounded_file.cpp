#include "util/bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "util/data_dir.h"
#include "util/error.h"

namespace sheen {
namespace {

// Closes the descriptor on every path out of read_bounded_file.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string system_reason(int error) { return error == ENOENT ? "no such file" : std::strerror(error); }

}  // namespace

std::string byte_count_text(std::uintmax_t bytes) {
  constexpr std::uintmax_t kMiB = std::uintmax_t{1} << 20;
  if (bytes >= kMiB && bytes % kMiB == 0) return fmt::format("{} MiB", bytes / kMiB);
  return fmt::format("{} bytes", bytes);
}

std::string read_bounded_file(const std::filesystem::path& file, std::uintmax_t max_bytes, std::string_view what) {
  auto refuse = [&](const std::string& reason) {
    return Error(ExitCode::input, fmt::format("{}: cannot read {}: {}", file.string(), what, reason));
  };
  require_data_found(file);  // a data default, and no data folder: say so
  // O_NONBLOCK: opening a FIFO with no writer returns at once instead of
  // waiting for one (POSIX open(2)); the descriptor is refused just below.
  const FileDescriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) throw refuse(system_reason(errno));
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) throw refuse(system_reason(errno));
  if (!S_ISREG(info.st_mode)) throw refuse(S_ISDIR(info.st_mode) ? "is a directory" : "not a regular file");
  const auto too_large = [&](std::uintmax_t size) {
    return refuse(fmt::format("{} bytes; the limit is {}", size, byte_count_text(max_bytes)));
  };
  const auto size = static_cast<std::uintmax_t>(info.st_size);
  if (size > max_bytes) throw too_large(size);
  // Reads one byte past the cap at most: a file that grew since fstat is
  // refused rather than read without bound.
  std::string bytes(static_cast<std::size_t>(size) + 1, '\0');
  std::size_t used = 0;
  while (true) {
    if (used == bytes.size()) {
      if (used > max_bytes) throw too_large(used);
      bytes.resize(std::min<std::uintmax_t>(bytes.size() * 2, max_bytes + 1));
    }
    const ssize_t n = ::read(fd.get(), bytes.data() + used, bytes.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw refuse(system_reason(errno));
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  bytes.resize(used);
  return bytes;
}

}  // namespace sheen
