#pragma once
// The files of a grading run that claim scores (grade.json, --json,
// Gradescope's results.json, report.html, grades.json, the CSV): all of them
// or none. Each is written atomically (util/atomic_file.h) and recorded; if
// the run fails before keep(), the destructor removes every recorded file, so
// that a failure of the grader never leaves a score behind
// (docs/reliability.md, "No wrong grade").
#include <filesystem>
#include <string>
#include <vector>

namespace sheen {

class ScoreFiles {
 public:
  ScoreFiles() = default;
  ScoreFiles(const ScoreFiles&) = delete;
  ScoreFiles& operator=(const ScoreFiles&) = delete;
  // Removes the recorded files unless keep() was called.
  ~ScoreFiles();

  // write_text_file, then recorded; Error(output) naming the file.
  void write(const std::filesystem::path& file, const std::string& text);
  // The run wrote everything: the files stay.
  void keep() { written_.clear(); }

 private:
  std::vector<std::filesystem::path> written_;
};

}  // namespace sheen
