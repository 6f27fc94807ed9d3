#pragma once
// The files of a student's submission (original-harness.md, "Files a student
// submits") and the checks made before any of them reaches a compiler.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "util/input_limits.h"
#include "grade/grade_result.h"

namespace sheen {

inline constexpr int kTaskCount = 10;

inline constexpr const char* kVertexFileName = "torus.vert";
// Task N's fragment shader: "00_red.frag" ... "09_combo.frag".
const std::array<std::string, kTaskCount>& fragment_file_names();

// Error(input) if `dir` is missing, not a folder or empty.
void require_submission_dir(const std::filesystem::path& dir);

struct FileCheck {
  bool ok = false;
  TaskStatus status = TaskStatus::missing_file;  // when !ok
  std::string reason;                            // when !ok: "02_diffuse.frag: missing"
  std::filesystem::path path;                    // when ok: the canonical file
};

// dir/name must exist, resolve (through symlinks) to a regular file inside
// dir, and be at most kMaxShaderBytes; a larger file is a compile error
// ("file too large"), anything else missing-file with the reason.
FileCheck check_submission_file(const std::filesystem::path& dir, const std::string& name);

}  // namespace sheen
