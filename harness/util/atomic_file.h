#pragma once
// Outputs are never half-written: write to a temporary file beside the target,
// then rename(2) over it, which POSIX makes atomic within one file system.
#include <filesystem>
#include <functional>

namespace sheen {

// Calls write(tmp_path) and renames tmp_path to target on success. On any
// exception the temporary file is removed and the exception propagates;
// target is untouched. Throws Error(ExitCode::output) if the rename fails.
void write_file_atomic(const std::filesystem::path& target,
                       const std::function<void(const std::filesystem::path& tmp)>& write);

}  // namespace sheen
