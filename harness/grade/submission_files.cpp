#include "grade/submission_files.h"

#include <fmt/format.h>

#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

FileCheck refused(TaskStatus status, const std::string& name, const std::string& why) {
  FileCheck check;
  check.status = status;
  check.reason = name + ": " + why;
  return check;
}

bool is_inside(const fs::path& file, const fs::path& dir) {
  const auto rel = file.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

const std::array<std::string, kTaskCount>& fragment_file_names() {
  static const std::array<std::string, kTaskCount> names{
      "00_red.frag",      "01_decal.frag",    "02_diffuse.frag",       "03_bump_diffuse.frag",
      "04_specular.frag", "05_diffspec.frag", "06_bump_lit.frag",      "07_reflection.frag",
      "08_bump_reflection.frag", "09_combo.frag"};
  return names;
}

void require_submission_dir(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(ExitCode::input, dir.string() + ": no such directory (expected a student's glsl/ folder)");
  if (fs::is_empty(dir, ec) || ec)
    throw Error(ExitCode::input, dir.string() + ": empty directory (expected torus.vert and ten fragment shaders)");
}

FileCheck check_submission_file(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  const fs::path file = dir / name;
  if (!fs::exists(fs::symlink_status(file, ec))) return refused(TaskStatus::missing_file, name, "missing");
  const fs::path real = fs::canonical(file, ec);
  if (ec) return refused(TaskStatus::missing_file, name, "a symlink that leads nowhere");
  if (!is_inside(real, fs::canonical(dir, ec)))
    return refused(TaskStatus::missing_file, name, "refused: a symlink leading outside the submission");
  if (!fs::is_regular_file(real, ec)) return refused(TaskStatus::missing_file, name, "not a regular file");
  const std::uintmax_t size = fs::file_size(real, ec);
  if (ec) return refused(TaskStatus::missing_file, name, "unreadable");
  if (size > kMaxShaderBytes)
    return refused(TaskStatus::compile_error, name, fmt::format("file too large ({} bytes; the limit is 1 MiB)", size));
  FileCheck check;
  check.ok = true;
  check.path = real;
  return check;
}

}  // namespace sheen
