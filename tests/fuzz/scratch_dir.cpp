#include "scratch_dir.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace sheen::fuzz {
namespace {

std::filesystem::path make_scratch_dir() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/sheen-fuzz-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) {
    std::perror("sheen fuzz: mkdtemp");
    std::abort();
  }
  std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(scratch_dir(), ec);
  });
  return pattern;
}

}  // namespace

// Never destroyed: the atexit handler above runs after static destructors
// registered later would have run.
const std::filesystem::path& scratch_dir() {
  static const auto* dir = new std::filesystem::path(make_scratch_dir());
  return *dir;
}

std::filesystem::path write_scratch_file(std::string_view name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = scratch_dir() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out.flush()) {
    std::fprintf(stderr, "sheen fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
  return file;
}

void clear_scratch_dir() {
  for (const auto& entry : std::filesystem::directory_iterator(scratch_dir())) {
    std::filesystem::remove_all(entry.path());
  }
}

}  // namespace sheen::fuzz
