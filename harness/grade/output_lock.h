#pragma once
// One `sheen grade` at a time per output folder. Two runs into one --out
// would mix their pictures and results; the second is refused at once rather
// than kept waiting, so an unattended run never hangs behind a stuck one.
#include <filesystem>

namespace sheen {

// The lock file in an output folder; left in place (removing it would let a
// third run lock a new file while the second still holds the old one).
inline constexpr const char* kOutputLockName = ".sheen-lock";

// An exclusive flock(2) on DIR/.sheen-lock (DIR is created), held while the
// object lives; the file holds the holder's pid. Error(ExitCode::output)
// "DIR: another sheen grade (pid N) is writing here; ..." if another process
// holds it. The descriptor is close-on-exec: task children do not keep it.
class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace sheen
