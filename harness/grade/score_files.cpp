#include "grade/score_files.h"

#include "util/atomic_file.h"

namespace sheen {
namespace fs = std::filesystem;

ScoreFiles::~ScoreFiles() {
  // Only regular files are this run's own: a write through a symlink or a
  // device (/dev/stdout) cannot be taken back, and removing it would delete
  // something the run did not create.
  for (const auto& file : written_) {
    std::error_code ec;
    if (fs::symlink_status(file, ec).type() == fs::file_type::regular) fs::remove(file, ec);
  }
}

void ScoreFiles::write(const fs::path& file, const std::string& text) {
  write_text_file(file, text);
  written_.push_back(file);
}

}  // namespace sheen
