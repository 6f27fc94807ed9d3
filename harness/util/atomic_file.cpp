#include "util/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "util/error.h"

namespace sheen {

void write_file_atomic(const std::filesystem::path& target,
                       const std::function<void(const std::filesystem::path& tmp)>& write) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  fs::path dir = target.parent_path();
  if (!dir.empty() && !fs::is_directory(dir)) {
    throw Error(ExitCode::output, target.string() + ": directory " + dir.string() + " does not exist");
  }
  // A hidden name beside the target (same file system, so rename is atomic);
  // the writers (stb, OpenEXR) do not go by the extension.
  fs::path tmp = dir / fmt::format(".{}.tmp-{}-{}", target.filename().string(), ::getpid(), counter++);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(ExitCode::output, target.string() + ": cannot write: " + ec.message());
  }
}

void write_text_file(const std::filesystem::path& target, const std::string& text) {
  write_file_atomic(target, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw Error(ExitCode::output, target.string() + ": cannot write");
  });
}

}  // namespace sheen
