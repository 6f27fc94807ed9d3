#include "grade/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "util/output_dir.h"
#include "util/error.h"

namespace sheen {
namespace {

// The pid the holder wrote, "" if none is readable yet.
std::string holder_pid(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid(text, n > 0 ? static_cast<std::size_t>(n) : 0);
  return pid.find_first_not_of("0123456789") == std::string::npos ? pid : "";
}

// Best effort: only the message of a refused second run reads it.
void record_pid(int fd) {
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd, 0) != 0) return;
  const ssize_t written = ::pwrite(fd, pid.data(), pid.size(), 0);
  static_cast<void>(written);
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& dir) {
  make_output_dir(dir);
  const std::filesystem::path file = dir / kOutputLockName;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0)
    throw Error(ExitCode::output, fmt::format("{}: cannot create the lock file: {}", file.string(), std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) {
    record_pid(fd_);
    return;
  }
  const int error = errno;
  const std::string pid = holder_pid(fd_);
  ::close(fd_);
  if (error != EWOULDBLOCK)
    throw Error(ExitCode::output, fmt::format("{}: cannot lock: {}", file.string(), std::strerror(error)));
  throw Error(ExitCode::output,
              fmt::format("{}: another sheen grade{} is writing here; wait for it to finish or give another --out",
                          dir.string(), pid.empty() ? "" : " (pid " + pid + ")"));
}

OutputLock::~OutputLock() { ::close(fd_); }

}  // namespace sheen
